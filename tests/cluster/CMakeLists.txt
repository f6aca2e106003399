# Batch execution on Slurm (docs/operations.md "Cluster").
#  - cluster_unit_tests (label unit): sbatch command lines, squeue/sacct parsing and the state mapping, array
#    splitting, the store's batch operations and the worker, without a cluster.
#  - cluster_slurm_tests (label integration): fsdynd --executor slurm on a real single-node Slurm that the
#    fixture cluster.slurm starts (tests/cluster/start_slurm.sh) and stops. Without the Slurm packages
#    (Makefile DEB_PACKAGES) the fixture fails, and so do these tests: they never skip silently.
add_executable(cluster_unit_tests slurm_sbatch_test.cc slurm_status_test.cc slurm_executor_test.cc batch_worker_test.cc)
target_link_libraries(cluster_unit_tests PRIVATE fsdyn_server_core GTest::gtest_main)
gtest_discover_tests(cluster_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

if(NOT TARGET fsdyn_integration_harness)
  return()
endif()
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_executable(cluster_slurm_tests slurm_cluster_test.cc)
target_link_libraries(cluster_slurm_tests PRIVATE fsdyn_integration_harness GTest::gtest_main
  nlohmann_json::nlohmann_json SQLite::SQLite3)
add_dependencies(cluster_slurm_tests fsdyn-worker)

set(slurm_dir ${CMAKE_CURRENT_BINARY_DIR}/slurm)
add_test(NAME cluster.slurm_start COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/start_slurm.sh ${slurm_dir})
add_test(NAME cluster.slurm_stop COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stop_slurm.sh ${slurm_dir})
set_tests_properties(cluster.slurm_start PROPERTIES FIXTURES_SETUP cluster.slurm LABELS integration TIMEOUT 90
                     RESOURCE_LOCK slurm)
set_tests_properties(cluster.slurm_stop PROPERTIES FIXTURES_CLEANUP cluster.slurm LABELS integration TIMEOUT 60
                     RESOURCE_LOCK slurm)
gtest_discover_tests(cluster_slurm_tests TEST_PREFIX cluster.
  PROPERTIES LABELS integration TIMEOUT 120 FIXTURES_REQUIRED cluster.slurm RESOURCE_LOCK slurm
             ENVIRONMENT SLURM_CONF=${slurm_dir}/slurm.conf
  DISCOVERY_TIMEOUT 60)

# Slurm + PostgreSQL: fsdynd --executor slurm --store postgresql://... with workers writing to the test
# cluster of the fixture "postgres" (tests/storage/CMakeLists.txt). About 30 s. gtest_add_tests (tests listed
# at configure time) so that set_tests_properties can take the two fixtures and two environment entries.
add_executable(cluster_slurm_pg_tests slurm_postgres_test.cc)
target_link_libraries(cluster_slurm_pg_tests PRIVATE fsdyn_integration_harness fsdyn_storage GTest::gtest_main
  nlohmann_json::nlohmann_json)
add_dependencies(cluster_slurm_pg_tests fsdyn-worker)
gtest_add_tests(TARGET cluster_slurm_pg_tests TEST_PREFIX cluster. TEST_LIST slurm_pg_tests)
set_tests_properties(${slurm_pg_tests} PROPERTIES LABELS integration TIMEOUT 180
  FIXTURES_REQUIRED "cluster.slurm;postgres" RESOURCE_LOCK slurm
  ENVIRONMENT "SLURM_CONF=${slurm_dir}/slurm.conf;${FSDYN_PG_TEST_ENV}")
