# Tests of the flexible rig solver (docs/reference/flexible-rig.md section 6).
file(GLOB FLEX_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
list(FILTER FLEX_UNIT_TESTS EXCLUDE REGEX "job_test\\.cc$")
# The beam-element and rotating-beam reference tables are in tests/validation/.
add_executable(flex_tests ${FLEX_UNIT_TESTS})
target_link_libraries(flex_tests PRIVATE fsdyn_flex GTest::gtest_main)
gtest_discover_tests(flex_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The adapter test needs fsdyn_jobs, which the top level defines after the solver folders: decide at the end of
# the top-level configure.
function(flex_add_job_tests)
  if(TARGET fsdyn_jobs)
    add_executable(flex_job_tests ${PROJECT_SOURCE_DIR}/tests/flex/flex_job_test.cc)
    target_link_libraries(flex_job_tests PRIVATE fsdyn_jobs fsdyn_examples GTest::gtest_main)
    gtest_discover_tests(flex_job_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL flex_add_job_tests)
