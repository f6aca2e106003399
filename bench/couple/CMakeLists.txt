# Benchmarks of the coupled solvers: each prints its figure and the ratio to its goal.
add_executable(rig_cfd_bench rig_cfd_bench.cc)
target_link_libraries(rig_cfd_bench PRIVATE fsdyn_couple)
