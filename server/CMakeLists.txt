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
# The web page (issue 19, docs/web.md): server/web/dist/ (bundled by `make web`, committed) compiled in.
foreach(asset index.html app.js app.css)
  string(MAKE_C_IDENTIFIER "web_${asset}" fn)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${fn}.cc)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/web/dist/${asset} -DIN_NAME=server/web/dist/${asset}
            -DOUT=${out} -DNAME=${fn} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/dist/${asset} ${CMAKE_CURRENT_SOURCE_DIR}/embed_file.cmake)
  target_sources(fsdyn_server_core PRIVATE ${out})
endforeach()
target_sources(fsdyn_server_core PRIVATE web_routes.cc http_compression.cc)
fsdyn_unity_build(fsdyn_server_core)

add_executable(fsdynd main.cc)
target_link_libraries(fsdynd PRIVATE fsdyn_server_core CLI11::CLI11)
install(TARGETS fsdynd RUNTIME DESTINATION bin)

# Batch execution on Slurm (fsdynd --executor slurm, docs/operations.md "Cluster"): the executor, the pure
# sbatch/squeue/sacct handling, and the worker that runs one run (or one sweep point) on a node. Kept out of
# the unity batches: each file keeps its own small helpers.
set(FSDYN_SLURM_SOURCES slurm_executor.cc slurm_sbatch.cc slurm_status.cc subprocess.cc batch_worker.cc)
target_sources(fsdyn_server_core PRIVATE ${FSDYN_SLURM_SOURCES})
set_source_files_properties(${FSDYN_SLURM_SOURCES} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
add_executable(fsdyn-worker worker_main.cc)
target_link_libraries(fsdyn-worker PRIVATE fsdyn_server_core CLI11::CLI11)
install(TARGETS fsdyn-worker RUNTIME DESTINATION bin)
