# Security and reliability tests (issue 8; docs/operations.md).
#   security_unit_tests          label unit: token file rules, per-user isolation and limits in-process
#   security_integration_tests   label integration: a real fsdynd with tokens, TLS (throwaway CA made with the
#                                openssl CLI at test time), limits and faults
#   security_load_test           label load: 50 clients for 60 s (`make loadtest`), not in `make test`
add_executable(security_unit_tests token_file_test.cc owner_scope_test.cc solver_fault_test.cc)
target_link_libraries(security_unit_tests PRIVATE fsdyn_server_core GTest::gtest_main)
fsdyn_unity_build(security_unit_tests)
gtest_discover_tests(security_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

if(NOT TARGET fsdyn_integration_harness)
  message(STATUS "tests/security: no integration harness (fsdynd or fsdyn not built); integration tests skipped")
  return()
endif()
find_package(nlohmann_json 3 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(PkgConfig REQUIRED)
# HTTPS clients: Debian's cpp-httplib defines CPPHTTPLIB_OPENSSL_SUPPORT in its pkg-config flags.
pkg_check_modules(SEC_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

add_library(fsdyn_security_helpers STATIC secure_server.cc)
target_link_libraries(fsdyn_security_helpers PUBLIC fsdyn_integration_harness GTest::gtest PRIVATE PkgConfig::SEC_HTTPLIB)

add_executable(security_integration_tests auth_test.cc tls_test.cc limits_test.cc fault_test.cc)
target_link_libraries(security_integration_tests PRIVATE fsdyn_security_helpers GTest::gtest_main
  nlohmann_json::nlohmann_json SQLite::SQLite3 PkgConfig::SEC_HTTPLIB OpenSSL::SSL OpenSSL::Crypto)
fsdyn_unity_build(security_integration_tests)
# Each suite starts its own servers; about 40 s on one core in Release.
gtest_discover_tests(security_integration_tests PROPERTIES LABELS integration TIMEOUT 300 DISCOVERY_TIMEOUT 60)

add_executable(security_load_test load_test.cc)
target_link_libraries(security_load_test PRIVATE fsdyn_security_helpers GTest::gtest_main PkgConfig::SEC_HTTPLIB)
gtest_discover_tests(security_load_test PROPERTIES LABELS load TIMEOUT 600 DISCOVERY_TIMEOUT 60)

# The fuzzers' corpus and regressions, replayed in the normal build (fuzz/CMakeLists.txt).
add_executable(security_fuzz_regression_test fuzz_regression_test.cc ${PROJECT_SOURCE_DIR}/fuzz/fuzz_service.cc)
target_link_libraries(security_fuzz_regression_test PRIVATE fsdyn_server_core fsdyn_client GTest::gtest_main)
target_compile_definitions(security_fuzz_regression_test PRIVATE FSDYN_FUZZ_DIR="${PROJECT_SOURCE_DIR}/fuzz")
gtest_discover_tests(security_fuzz_regression_test PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
