# Tests of the shared solver infrastructure (solvers/common): the run driver, the quadrature rule.
add_executable(common_unit_test run_driver_test.cc gauss_legendre_test.cc)
target_link_libraries(common_unit_test PRIVATE fsdyn_common GTest::gtest_main)
gtest_discover_tests(common_unit_test PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
