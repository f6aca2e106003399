# Tests of the sloshing tank part (issue 6): cut-cell geometry, container motions, analytic references,
# sensors and the seed's sphere cases. Added by tests/slosh/CMakeLists.txt.
#   fsdyn_slosh_tank_unit        geometry, motions, analytic references, sensors (label unit)
#   fsdyn_slosh_tank_validation  fast flow-solver checks of spec 7.2 / 7.4 (label validation)
#   fsdyn_slosh_tank_long        seed reproduction runs at validation resolution (label long)
# The sphere reference cases (analytic references, seed cases, rest, long runs) are in tests/validation/;
# the globs below pick up whatever *_validation.cc / *_long.cc files are left here.
file(GLOB FSDYN_SLOSH_TANK_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
# The cut-cell VOF conservation test is a fast physics check (label validation), not a unit test.
list(FILTER FSDYN_SLOSH_TANK_UNIT_TESTS EXCLUDE REGEX "/vof_cut_cell_conservation_test\\.cc$")
add_executable(fsdyn_slosh_tank_unit ${FSDYN_SLOSH_TANK_UNIT_TESTS})
target_link_libraries(fsdyn_slosh_tank_unit PRIVATE fsdyn_slosh GTest::gtest_main)
gtest_discover_tests(fsdyn_slosh_tank_unit PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

file(GLOB FSDYN_SLOSH_TANK_VALIDATION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_validation.cc)
list(APPEND FSDYN_SLOSH_TANK_VALIDATION_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/vof_cut_cell_conservation_test.cc)
if(FSDYN_SLOSH_TANK_VALIDATION_TESTS)
  add_executable(fsdyn_slosh_tank_validation ${FSDYN_SLOSH_TANK_VALIDATION_TESTS})
  target_link_libraries(fsdyn_slosh_tank_validation PRIVATE fsdyn_slosh GTest::gtest_main)
  gtest_discover_tests(fsdyn_slosh_tank_validation PROPERTIES LABELS validation DISCOVERY_TIMEOUT 60)
endif()

file(GLOB FSDYN_SLOSH_TANK_LONG_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_long.cc)
if(FSDYN_SLOSH_TANK_LONG_TESTS)
  add_executable(fsdyn_slosh_tank_long ${FSDYN_SLOSH_TANK_LONG_TESTS})
  target_link_libraries(fsdyn_slosh_tank_long PRIVATE fsdyn_slosh GTest::gtest_main)
  gtest_discover_tests(fsdyn_slosh_tank_long PROPERTIES LABELS long DISCOVERY_TIMEOUT 60)
endif()

# The proto converters of the tank messages (jobs/slosh/tank_convert.cc) need fsdyn_proto, which the
# top-level CMakeLists adds after the solvers: define their test at the end of the configure step.
set(FSDYN_SLOSH_TANK_TEST_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "")
function(fsdyn_slosh_tank_jobs_tests)
  if(TARGET fsdyn_proto)
    add_executable(fsdyn_slosh_tank_jobs_unit ${FSDYN_SLOSH_TANK_TEST_DIR}/tank_convert_jobs.cc
                   ${PROJECT_SOURCE_DIR}/jobs/slosh/tank_convert.cc)
    target_include_directories(fsdyn_slosh_tank_jobs_unit PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(fsdyn_slosh_tank_jobs_unit PRIVATE fsdyn_slosh fsdyn_proto GTest::gtest_main)
    target_compile_definitions(fsdyn_slosh_tank_jobs_unit PRIVATE FSDYN_SLOSH_TANK_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(fsdyn_slosh_tank_jobs_unit PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL fsdyn_slosh_tank_jobs_tests)
