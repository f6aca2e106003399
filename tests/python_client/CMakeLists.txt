# The Python client (clients/python, docs/python.md) installed offline into a venv and run against a real
# fsdynd, including a stream resumed across a server restart. Label integration, about 20 s.
if(NOT TARGET fsdynd)
  return()
endif()
find_program(FSDYN_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME python_client.install_and_use
         COMMAND ${FSDYN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/client_test.py $<TARGET_FILE:fsdynd>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(python_client.install_and_use PROPERTIES LABELS integration SKIP_RETURN_CODE 77 TIMEOUT 300)
