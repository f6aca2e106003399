add_executable(server_unit_tests run_filter_test.cc decimate_test.cc page_token_test.cc status_mapping_test.cc spec_checks_test.cc defects_test.cc
                                 run_service_test.cc)
target_link_libraries(server_unit_tests PRIVATE fsdyn_server_core GTest::gtest_main)
fsdyn_unity_build(server_unit_tests)
gtest_discover_tests(server_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
