# fsdyn_examples: every case file under examples/<kind>/<name>.json compiled into the binaries, so that
# `fsdyn submit --example rig/seed_nominal` and the server's ListExamples work without an install tree.
file(GLOB_RECURSE FSDYN_EXAMPLE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.json)
set(generated ${CMAKE_CURRENT_BINARY_DIR}/embedded_examples.cc)
add_custom_command(
  OUTPUT ${generated}
  COMMAND ${CMAKE_COMMAND} -DOUT=${generated} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_examples.cmake
  DEPENDS ${FSDYN_EXAMPLE_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_examples.cmake
  COMMENT "Embedding example case files")
add_library(fsdyn_examples STATIC ${generated})
target_include_directories(fsdyn_examples PUBLIC ${PROJECT_SOURCE_DIR})
