# Writes OUT: a C++ function NAME() returning the content of IN as a string_view.
file(READ ${IN} content)
file(WRITE ${OUT}.tmp "// Generated from ${IN_NAME} by server/embed_file.cmake; do not edit.\n#include <string_view>\nnamespace fsdyn::server {\nstd::string_view ${NAME}() {\n  static constexpr std::string_view text = R\"fsdyn_embed(${content})fsdyn_embed\";\n  return text;\n}\n}  // namespace fsdyn::server\n")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different ${OUT}.tmp ${OUT})
