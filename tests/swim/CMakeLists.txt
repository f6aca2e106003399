# Tests of the swim solver (spec docs/reference/swimming-beam.md section 11).
add_executable(swim_unit_tests panel_test.cc lagrangian_test.cc)
target_link_libraries(swim_unit_tests PRIVATE fsdyn_swim GTest::gtest_main)
gtest_discover_tests(swim_unit_tests PROPERTIES LABELS unit)

add_executable(swim_validation_tests integrator_test.cc)
target_link_libraries(swim_validation_tests PRIVATE fsdyn_swim GTest::gtest_main)
gtest_discover_tests(swim_validation_tests PROPERTIES LABELS validation)

# Table 1 and the spatial convergence (label long): tests/validation/swim_table1_long.cc, swim_convergence_long.cc.

# The adapter test needs fsdyn_jobs, which the top level defines after the solver folders: decide at the end
# of the top-level configure.
function(swim_add_job_tests)
  if(TARGET fsdyn_jobs)
    add_executable(swim_job_tests ${PROJECT_SOURCE_DIR}/tests/swim/swim_job_test.cc)
    target_link_libraries(swim_job_tests PRIVATE fsdyn_jobs fsdyn_examples GTest::gtest_main)
    gtest_discover_tests(swim_job_tests PROPERTIES LABELS unit)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL swim_add_job_tests)
