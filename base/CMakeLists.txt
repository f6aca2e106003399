# fsdyn_base: what every layer shares and nothing else: Status, StatusOr, FieldViolation. The standard library
# only, so that solvers, storage, jobs, server and client can all depend on it (docs/design.md "Layers").
add_library(fsdyn_base STATIC status.cc)
target_include_directories(fsdyn_base PUBLIC ${PROJECT_SOURCE_DIR})
