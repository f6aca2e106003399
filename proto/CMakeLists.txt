# fsdyn_proto: C++ messages and gRPC stubs of every .proto under proto/.
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)
find_program(GRPC_CPP_PLUGIN grpc_cpp_plugin REQUIRED)

file(GLOB_RECURSE FSDYN_PROTOS CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*.proto)
set(FSDYN_PROTO_OUT ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${FSDYN_PROTO_OUT})
set(FSDYN_PROTO_SRCS)
foreach(proto IN LISTS FSDYN_PROTOS)
  string(REGEX REPLACE "\\.proto$" "" stem ${proto})
  set(outs ${FSDYN_PROTO_OUT}/${stem}.pb.cc ${FSDYN_PROTO_OUT}/${stem}.pb.h
           ${FSDYN_PROTO_OUT}/${stem}.grpc.pb.cc ${FSDYN_PROTO_OUT}/${stem}.grpc.pb.h)
  add_custom_command(
    OUTPUT ${outs}
    COMMAND protobuf::protoc --proto_path=${CMAKE_CURRENT_SOURCE_DIR}
            --cpp_out=${FSDYN_PROTO_OUT} --grpc_out=${FSDYN_PROTO_OUT}
            --plugin=protoc-gen-grpc=${GRPC_CPP_PLUGIN} ${proto}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${proto}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "protoc ${proto}")
  list(APPEND FSDYN_PROTO_SRCS ${outs})
endforeach()

# A descriptor set of the whole API, for the HTTP gateway's OpenAPI check and for grpcurl users.
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/fsdyn.desc
  COMMAND protobuf::protoc --proto_path=${CMAKE_CURRENT_SOURCE_DIR} --include_imports
          --descriptor_set_out=${CMAKE_CURRENT_BINARY_DIR}/fsdyn.desc ${FSDYN_PROTOS}
  DEPENDS ${FSDYN_PROTOS}
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
add_custom_target(fsdyn_proto_descriptor ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/fsdyn.desc)

add_library(fsdyn_proto STATIC ${FSDYN_PROTO_SRCS} ${CMAKE_CURRENT_SOURCE_DIR}/status_code_name.cc)
target_include_directories(fsdyn_proto PUBLIC ${FSDYN_PROTO_OUT} ${PROJECT_SOURCE_DIR})
target_link_libraries(fsdyn_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)
target_compile_options(fsdyn_proto PRIVATE -w)
