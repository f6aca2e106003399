# Integration tests (label `integration`): each starts a real fsdynd on ephemeral loopback ports with a
# temporary database and drives it with the real `fsdyn` binary, a C++ gRPC client, plain HTTP (cpp-httplib)
# and Python stubs generated here from proto/. The binaries are found through generator expressions.
if(NOT TARGET fsdynd OR NOT TARGET fsdyn)
  message(STATUS "tests/integration: fsdynd or fsdyn not built; integration tests skipped")
  return()
endif()
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(Protobuf REQUIRED)
find_program(FSDYN_GRPC_CPP_PLUGIN grpc_cpp_plugin REQUIRED)
find_library(FSDYN_HTTPLIB cpp-httplib)

# Server reflection client stubs (Debian ships the server side only).
set(gen ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${gen})
set(refl_out ${gen}/reflection.pb.cc ${gen}/reflection.pb.h ${gen}/reflection.grpc.pb.cc ${gen}/reflection.grpc.pb.h)
add_custom_command(
  OUTPUT ${refl_out}
  COMMAND protobuf::protoc --proto_path=${CMAKE_CURRENT_SOURCE_DIR}/proto --cpp_out=${gen} --grpc_out=${gen}
          --plugin=protoc-gen-grpc=${FSDYN_GRPC_CPP_PLUGIN} reflection.proto
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/proto/reflection.proto)

add_library(fsdyn_integration_harness STATIC process.cc harness.cc ${refl_out})
target_include_directories(fsdyn_integration_harness PUBLIC ${PROJECT_SOURCE_DIR} ${gen})
target_link_libraries(fsdyn_integration_harness PUBLIC fsdyn_client GTest::gtest)
target_compile_definitions(fsdyn_integration_harness PRIVATE
  FSDYN_TEST_FSDYND="$<TARGET_FILE:fsdynd>" FSDYN_TEST_CLI="$<TARGET_FILE:fsdyn>")
add_dependencies(fsdyn_integration_harness fsdynd fsdyn)

add_executable(fsdyn_integration_tests cli_test.cc grpc_test.cc http_test.cc crash_test.cc defects_test.cc)
target_link_libraries(fsdyn_integration_tests PRIVATE fsdyn_integration_harness GTest::gtest_main
  nlohmann_json::nlohmann_json fmt::fmt SQLite::SQLite3)
if(FSDYN_HTTPLIB)
  target_link_libraries(fsdyn_integration_tests PRIVATE ${FSDYN_HTTPLIB})
endif()
fsdyn_unity_build(fsdyn_integration_tests)
# Each test starts its own server (or its suite shares one); about a minute on one core in Release.
gtest_discover_tests(fsdyn_integration_tests PROPERTIES LABELS integration TIMEOUT 300
                     DISCOVERY_TIMEOUT 60)

# The independent client: Python stubs generated at build time from the API protos, run by a Python 3 that
# has grpcio and protobuf (python3-grpcio, python3-protobuf; /usr/bin/python3 first, since a user's
# interpreter on PATH may lack them).
find_program(FSDYN_GRPC_PYTHON_PLUGIN grpc_python_plugin)
find_program(FSDYN_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT FSDYN_PYTHON3)
  find_program(FSDYN_PYTHON3 python3)
endif()
set(py_ok FALSE)
if(FSDYN_PYTHON3 AND FSDYN_GRPC_PYTHON_PLUGIN)
  execute_process(COMMAND ${FSDYN_PYTHON3} -c "import grpc, google.protobuf" RESULT_VARIABLE py_rc
                  OUTPUT_QUIET ERROR_QUIET)
  if(py_rc EQUAL 0)
    set(py_ok TRUE)
  endif()
endif()
if(py_ok)
  set(py_gen ${CMAKE_CURRENT_BINARY_DIR}/python)
  file(GLOB py_protos RELATIVE ${PROJECT_SOURCE_DIR}/proto CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/proto/fsdyn/v1/*.proto ${PROJECT_SOURCE_DIR}/proto/google/rpc/*.proto)
  set(py_stamp ${py_gen}/stubs.stamp)
  set(py_deps)
  foreach(p IN LISTS py_protos)
    list(APPEND py_deps ${PROJECT_SOURCE_DIR}/proto/${p})
  endforeach()
  # grpc/health is left out on purpose: a generated `grpc` folder would shadow the grpcio package.
  add_custom_command(
    OUTPUT ${py_stamp}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${py_gen}
    COMMAND protobuf::protoc --proto_path=${PROJECT_SOURCE_DIR}/proto --python_out=${py_gen} --grpc_out=${py_gen}
            --plugin=protoc-gen-grpc=${FSDYN_GRPC_PYTHON_PLUGIN} ${py_protos}
    COMMAND ${CMAKE_COMMAND} -E touch ${py_stamp}
    DEPENDS ${py_deps}
    COMMENT "Python stubs of the fsdyn API")
  add_custom_target(fsdyn_python_stubs ALL DEPENDS ${py_stamp})
  add_test(NAME integration.python_client
           COMMAND ${FSDYN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/python_client_test.py $<TARGET_FILE:fsdynd> ${py_gen})
  set_tests_properties(integration.python_client PROPERTIES LABELS integration SKIP_RETURN_CODE 77 TIMEOUT 300)
else()
  message(STATUS "tests/integration: no python3 with grpcio/protobuf or no grpc_python_plugin; Python client test skipped")
endif()

# Several fsdynd front-ends on one PostgreSQL (docs/storage.md "PostgreSQL"), in the cluster of the CTest
# fixture "postgres" (tests/storage/CMakeLists.txt, tests/cluster/start_postgres.sh). About 40 s.
add_executable(fsdyn_postgres_frontends_tests postgres_frontends_test.cc)
target_link_libraries(fsdyn_postgres_frontends_tests PRIVATE fsdyn_integration_harness fsdyn_storage GTest::gtest_main)
gtest_discover_tests(fsdyn_postgres_frontends_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration TIMEOUT 300
                     FIXTURES_REQUIRED postgres ENVIRONMENT "${FSDYN_PG_TEST_ENV}")
# make install and the Debian package (tests/integration/install_test.sh): the install layout in make test
# (a few seconds); the .deb, which compresses the binaries, in `ctest -L package`.
add_test(NAME integration.make_install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(integration.make_install PROPERTIES LABELS integration TIMEOUT 120)
add_test(NAME package.debian COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR} --package)
set_tests_properties(package.debian PROPERTIES LABELS package SKIP_RETURN_CODE 77 TIMEOUT 600)
