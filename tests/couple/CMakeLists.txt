# Tests of the flex-slosh coupling (docs/reference/flexible-rig.md 5, acceptance P4). Labels: unit (fast
# checks), validation (fast physics checks, each < ~30 s on one core in Release), long (full runs).
if(NOT TARGET fsdyn_couple)
  return()
endif()
function(fsdyn_couple_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE fsdyn_couple GTest::gtest_main)
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

fsdyn_couple_test(couple_unit_test unit slosh_liquid_test.cc)
fsdyn_couple_test(couple_validation_test validation coupled_liquid_validation_test.cc)
fsdyn_couple_test(couple_long_test long coupled_spinup_test.cc)
target_compile_definitions(couple_long_test PRIVATE FSDYN_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples/flex")

# The rigid rig with CFD tanks (docs/rig_cfd.md).
fsdyn_couple_test(rig_cfd_unit_test unit rig_cfd_test.cc)
target_include_directories(rig_cfd_unit_test PRIVATE ${PROJECT_SOURCE_DIR})
fsdyn_couple_test(rig_cfd_validation_test validation rig_cfd_validation_test.cc)
target_include_directories(rig_cfd_validation_test PRIVATE ${PROJECT_SOURCE_DIR})
fsdyn_couple_test(rig_cfd_long_test long rig_cfd_long_test.cc)
target_include_directories(rig_cfd_long_test PRIVATE ${PROJECT_SOURCE_DIR})
if(FSDYN_BUILD_JOBS OR FSDYN_BUILD_SERVICE)
  add_executable(rig_cfd_job_test rig_cfd_job_test.cc)
  target_link_libraries(rig_cfd_job_test PRIVATE fsdyn_jobs fsdyn_examples fsdyn_couple GTest::gtest_main)
  gtest_discover_tests(rig_cfd_job_test PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endif()
