# fsdynd: the server. fsdyn_server_core holds everything but main(), so tests can run a server in-process.
find_package(gRPC CONFIG REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian builds cpp-httplib as a shared library (split mode): link it, do not rely on the header alone.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
# OpenSSL: the subject of a verified client certificate on the HTTP side (--cert-users); cpp-httplib links it
# privately, so its symbols are not ours without this.
find_package(OpenSSL REQUIRED)

set(openapi_cc ${CMAKE_CURRENT_BINARY_DIR}/openapi_document.cc)
add_custom_command(
  OUTPUT ${openapi_cc}
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/openapi.json -DIN_NAME=server/openapi.json
          -DOUT=${openapi_cc} -DNAME=openapi_document -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/openapi.json ${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake)

add_library(fsdyn_server_core STATIC
  caller.cc cert_users.cc database_lock.cc decimate.cc executor.cc grpc_service.cc http_gateway.cc log.cc owner_scoped_store.cc
  http_task_queue.cc page_token.cc process_memory.cc status_mapping.cc run_context.cc run_convert.cc run_filter.cc run_artifacts.cc run_service.cc server_app.cc spec_checks.cc
  token_file.cc ${openapi_cc})
target_include_directories(fsdyn_server_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsdyn_server_core PUBLIC fsdyn_jobs fsdyn_storage fsdyn_examples fsdyn_proto
  PkgConfig::HTTPLIB OpenSSL::SSL OpenSSL::Crypto gRPC::grpc++ gRPC::grpc++_reflection nlohmann_json::nlohmann_json Threads::Threads)

# Plots and exports over HTTP (issue 9): server/http_results_routes.cc on results/ (fsdyn_results).
target_sources(fsdyn_server_core PRIVATE http_results_routes.cc)
target_link_libraries(fsdyn_server_core PUBLIC fsdyn_results)
fsdyn_unity_build(fsdyn_server_core)

add_executable(fsdynd main.cc)
target_link_libraries(fsdynd PRIVATE fsdyn_server_core CLI11::CLI11)
install(TARGETS fsdynd RUNTIME DESTINATION bin)
