# Tests of the rig solver (docs/reference/rigid-pendulum.md section 6). Labels: unit (model, kinematics,
# validation), validation (fast physics checks), long (multi-minute physics runs).
add_executable(rig_model_test model_test.cc)
target_link_libraries(rig_model_test PRIVATE fsdyn_rig GTest::gtest_main)
gtest_discover_tests(rig_model_test PROPERTIES LABELS unit)

# The linear-stability checks against the seed's numbers: tests/validation/rig_stability_test.cc.

add_executable(rig_physics_test physics_test.cc)
target_link_libraries(rig_physics_test PRIVATE fsdyn_rig GTest::gtest_main)
gtest_discover_tests(rig_physics_test PROPERTIES LABELS validation)

add_executable(rig_cross_formulation_test cross_formulation_test.cc)
target_link_libraries(rig_cross_formulation_test PRIVATE fsdyn_rig GTest::gtest_main)
gtest_discover_tests(rig_cross_formulation_test PROPERTIES LABELS validation)

add_executable(rig_dormand_prince_test dormand_prince_test.cc)
target_link_libraries(rig_dormand_prince_test PRIVATE fsdyn_common GTest::gtest_main)
gtest_discover_tests(rig_dormand_prince_test PROPERTIES LABELS unit)

# The job adapter (jobs/rig_job.cc) on every example file and on bad specs. tests/rig is configured before
# jobs/ (top-level CMakeLists.txt), so the test follows the option that builds fsdyn_jobs rather than
# if(TARGET fsdyn_jobs), which would not see the target yet.
if(FSDYN_BUILD_JOBS OR FSDYN_BUILD_SERVICE)
  add_executable(rig_job_test rig_job_test.cc)
  target_link_libraries(rig_job_test PRIVATE fsdyn_jobs fsdyn_examples GTest::gtest_main)
  gtest_discover_tests(rig_job_test PROPERTIES LABELS validation)
endif()

add_executable(rig_solver_extras_test solver_extras_test.cc)
target_link_libraries(rig_solver_extras_test PRIVATE fsdyn_rig GTest::gtest_main)
gtest_discover_tests(rig_solver_extras_test PROPERTIES LABELS unit)
