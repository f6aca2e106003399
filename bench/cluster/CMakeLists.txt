# Batch execution benchmarks (docs/operations.md "Cluster"): fsdyn_bench_cluster starts a single-node Slurm
# (tests/cluster/start_slurm.sh) and two fsdynd (local executor, Slurm executor) and prints
#   - a 1,000-point sweep: time to all done as one job array, against the local executor;
#   - submit-to-RUNNING latency of small runs under Slurm, against the local executor's.
if(NOT TARGET fsdyn_bench_server_common OR NOT TARGET fsdyn-worker)
  return()
endif()
add_executable(fsdyn_bench_cluster cluster_bench.cc)
target_link_libraries(fsdyn_bench_cluster PRIVATE fsdyn_bench_server_common)
target_compile_definitions(fsdyn_bench_cluster PRIVATE FSDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(fsdyn_bench_cluster fsdyn-worker)
