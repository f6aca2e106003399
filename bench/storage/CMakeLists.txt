# Storage benchmarks: an executable printing each figure and its ratio to the issue-2 anchor.
add_executable(fsdyn_storage_bench storage_bench.cc)
target_link_libraries(fsdyn_storage_bench PRIVATE fsdyn_storage)
