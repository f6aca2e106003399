# Tests of the sloshing tank part (issue 6): cut-cell geometry, container motions, analytic references,
# sensors and the seed's sphere cases. Added by tests/slosh/CMakeLists.txt.
#   fsdyn_slosh_tank_unit        geometry, motions, analytic references, sensors (label unit)
#   fsdyn_slosh_tank_validation  fast flow-solver checks of spec 7.2 / 7.4 (label validation)
#   fsdyn_slosh_tank_long        seed reproduction runs at validation resolution (label long)
file(GLOB FSDYN_SLOSH_TANK_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
add_executable(fsdyn_slosh_tank_unit ${FSDYN_SLOSH_TANK_UNIT_TESTS})
target_link_libraries(fsdyn_slosh_tank_unit PRIVATE fsdyn_slosh GTest::gtest_main)
gtest_discover_tests(fsdyn_slosh_tank_unit PROPERTIES LABELS unit)

file(GLOB FSDYN_SLOSH_TANK_VALIDATION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_validation.cc)
if(FSDYN_SLOSH_TANK_VALIDATION_TESTS)
  add_executable(fsdyn_slosh_tank_validation ${FSDYN_SLOSH_TANK_VALIDATION_TESTS})
  target_link_libraries(fsdyn_slosh_tank_validation PRIVATE fsdyn_slosh GTest::gtest_main)
  gtest_discover_tests(fsdyn_slosh_tank_validation PROPERTIES LABELS validation)
endif()

file(GLOB FSDYN_SLOSH_TANK_LONG_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_long.cc)
if(FSDYN_SLOSH_TANK_LONG_TESTS)
  add_executable(fsdyn_slosh_tank_long ${FSDYN_SLOSH_TANK_LONG_TESTS})
  target_link_libraries(fsdyn_slosh_tank_long PRIVATE fsdyn_slosh GTest::gtest_main)
  gtest_discover_tests(fsdyn_slosh_tank_long PROPERTIES LABELS long)
endif()
