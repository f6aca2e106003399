# Storage benchmarks: executables printing each figure and its ratio to its anchor or goal.
add_executable(fsdyn_storage_bench storage_bench.cc)
target_link_libraries(fsdyn_storage_bench PRIVATE fsdyn_storage)
# SQLite and PostgreSQL side by side (starts its own cluster with tests/cluster/start_postgres.sh).
add_executable(fsdyn_storage_backends_bench backends_bench.cc)
target_link_libraries(fsdyn_storage_backends_bench PRIVATE fsdyn_storage)
target_compile_definitions(fsdyn_storage_backends_bench PRIVATE FSDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
