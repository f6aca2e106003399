# Tests of the rig solver (specs/seed-rigid-pendulum.md section 6). Labels: unit (model, kinematics,
# validation), validation (fast physics checks), long (multi-minute physics runs).
add_executable(rig_model_test model_test.cc)
target_link_libraries(rig_model_test PRIVATE fsdyn_rig GTest::gtest_main)
gtest_discover_tests(rig_model_test PROPERTIES LABELS unit)
