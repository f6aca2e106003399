# Tests of the sloshing solver (issue 5). Labels: unit (fast checks), validation (fast physics checks
# against references), long (full-resolution validations, `make validate`).
function(fsdyn_slosh_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE fsdyn_slosh GTest::gtest_main)
  fsdyn_unity_build(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

fsdyn_slosh_test(slosh_unit_test unit plic_test.cc pressure_solver_test.cc motion_test.cc params_test.cc run_test.cc
                 thread_policy_test.cc)
# The reference cases (cavity, dam break, tank periods, hydrostatics, the long runs) are in tests/validation/.
fsdyn_slosh_test(slosh_validation_test validation surface_tension_test.cc)

# The job-adapter test needs fsdyn_jobs, which the top level adds after the solver directories: define it
# at the end of the top-level configure (deferred), and only if(TARGET fsdyn_jobs).
function(fsdyn_slosh_job_test)
  if(TARGET fsdyn_jobs)
    add_executable(slosh_job_test ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/job_test.cc)
    target_link_libraries(slosh_job_test PRIVATE fsdyn_jobs fsdyn_slosh GTest::gtest_main)
    target_compile_definitions(slosh_job_test PRIVATE
      FSDYN_EXAMPLES_DIR="${CMAKE_CURRENT_FUNCTION_LIST_DIR}/../../examples/slosh")
    gtest_discover_tests(slosh_job_test PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL fsdyn_slosh_job_test)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tank/CMakeLists.txt)
  add_subdirectory(tank)
endif()
