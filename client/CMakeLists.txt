# fsdyn CLI (docs/cli.md) on a small client library (fsdyn_client): channel and token, CreateRun retried with
# one request_id, error decoding into field violations, strict case-file parsing, output formats.
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)
# nlohmann-json: the protobuf JSON parser stops at the first unknown field; walking the JSON ourselves names
# every unknown field and type error at once (client/case_file.h).
find_package(nlohmann_json 3 REQUIRED)

add_library(fsdyn_client STATIC
  call_error.cc connection.cc create_run.cc case_file.cc run_query.cc run_format.cc history_format.cc)
target_include_directories(fsdyn_client PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsdyn_client PUBLIC fsdyn_proto fmt::fmt PRIVATE nlohmann_json::nlohmann_json)

add_executable(fsdyn main.cc common.cc cmd_submit.cc cmd_runs.cc cmd_watch.cc cmd_history.cc cmd_examples.cc
                     cmd_rig.cc cmd_plot.cc cmd_compare.cc cmd_export.cc cmd_artifacts.cc)
# fsdyn_results: plot, compare and export (issue 9, docs/results.md).
target_link_libraries(fsdyn PRIVATE fsdyn_client fsdyn_results CLI11::CLI11)
fsdyn_unity_build(fsdyn_client fsdyn)
install(TARGETS fsdyn RUNTIME DESTINATION bin)
