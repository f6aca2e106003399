# Unit tests of the client library (client/): no fsdynd needed (an in-process fake Runs service stands in).
add_executable(fsdyn_client_tests case_file_test.cc run_query_test.cc format_test.cc create_run_test.cc)
target_link_libraries(fsdyn_client_tests PRIVATE fsdyn_client GTest::gtest_main)
fsdyn_unity_build(fsdyn_client_tests)
gtest_discover_tests(fsdyn_client_tests PROPERTIES LABELS unit)
