# Tests of the spec -> solver seam (jobs/): JobKind::prepare, bounded estimates, the defaults and constants
# it applies. Label unit: each test takes seconds.
add_executable(jobs_prepare_test prepare_test.cc bounds_test.cc defaults_test.cc)
target_link_libraries(jobs_prepare_test PRIVATE fsdyn_jobs fsdyn_examples GTest::gtest_main)
gtest_discover_tests(jobs_prepare_test PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
