# Unit tests of the SQLite store (storage/). About 10 s on one core in Release, crash test included.
add_executable(fsdyn_storage_tests
  codec_test.cc
  paths_test.cc
  reader_pool_test.cc
  store_concurrency_test.cc
  store_crash_test.cc
  store_migrations_test.cc
  store_owner_test.cc
  store_queue_test.cc
  store_results_test.cc
  store_runs_test.cc
)
target_link_libraries(fsdyn_storage_tests PRIVATE fsdyn_storage GTest::gtest_main)
fsdyn_unity_build(fsdyn_storage_tests)
gtest_discover_tests(fsdyn_storage_tests PROPERTIES LABELS unit)
