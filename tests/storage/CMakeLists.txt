# Unit tests of the stores (storage/). The store suites (store_*_test.cc) are value-parametrised over the
# backends (backend.h): each runs against SQLite and against PostgreSQL, in the throwaway cluster that the
# CTest fixture "postgres" starts (tests/cluster/start_postgres.sh) and stops (stop_postgres.sh); without
# postgresql-15 the fixture fails and so do the PostgreSQL tests. About 20 s on one core in Release.
set(FSDYN_PG_STATE ${CMAKE_BINARY_DIR}/tests/cluster/postgres)
add_test(NAME storage.postgres_start COMMAND ${PROJECT_SOURCE_DIR}/tests/cluster/start_postgres.sh ${FSDYN_PG_STATE})
add_test(NAME storage.postgres_stop COMMAND ${PROJECT_SOURCE_DIR}/tests/cluster/stop_postgres.sh ${FSDYN_PG_STATE})
set_tests_properties(storage.postgres_start PROPERTIES FIXTURES_SETUP postgres LABELS "unit;integration" TIMEOUT 120)
set_tests_properties(storage.postgres_stop PROPERTIES FIXTURES_CLEANUP postgres LABELS "unit;integration" TIMEOUT 120)
# For tests in other folders (tests/integration): FIXTURES_REQUIRED postgres and this environment.
set(FSDYN_PG_TEST_ENV FSDYN_TEST_PG_STATE=${FSDYN_PG_STATE} CACHE INTERNAL "where start_postgres.sh writes the URL")

add_executable(fsdyn_storage_tests
  codec_test.cc
  paths_test.cc
  reader_pool_test.cc
  store_crash_test.cc
  store_migrations_test.cc
)
target_link_libraries(fsdyn_storage_tests PRIVATE fsdyn_storage GTest::gtest_main)
fsdyn_unity_build(fsdyn_storage_tests)
gtest_discover_tests(fsdyn_storage_tests PROPERTIES LABELS unit)

add_executable(fsdyn_store_tests
  store_batch_test.cc
  store_concurrency_test.cc
  store_owner_test.cc
  store_postgres_test.cc
  store_queue_test.cc
  store_results_test.cc
  store_runs_test.cc
)
target_link_libraries(fsdyn_store_tests PRIVATE fsdyn_storage GTest::gtest_main)
fsdyn_unity_build(fsdyn_store_tests)
gtest_discover_tests(fsdyn_store_tests PROPERTIES LABELS unit FIXTURES_REQUIRED postgres
                     ENVIRONMENT "${FSDYN_PG_TEST_ENV}")
