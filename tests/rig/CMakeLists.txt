# Tests of the rig solver (specs/seed-rigid-pendulum.md section 6). Labels: unit (model, kinematics,
# validation), validation (fast physics checks), long (multi-minute physics runs).
add_executable(rig_model_test model_test.cc)
target_link_libraries(rig_model_test PRIVATE fsdyn_rig GTest::gtest_main)
gtest_discover_tests(rig_model_test PROPERTIES LABELS unit)

add_executable(rig_stability_test stability_test.cc)
target_link_libraries(rig_stability_test PRIVATE fsdyn_rig GTest::gtest_main)
gtest_discover_tests(rig_stability_test PROPERTIES LABELS validation)

add_executable(rig_physics_test physics_test.cc)
target_link_libraries(rig_physics_test PRIVATE fsdyn_rig GTest::gtest_main)
gtest_discover_tests(rig_physics_test PROPERTIES LABELS validation)

add_executable(rig_cross_formulation_test cross_formulation_test.cc)
target_link_libraries(rig_cross_formulation_test PRIVATE fsdyn_rig GTest::gtest_main)
gtest_discover_tests(rig_cross_formulation_test PROPERTIES LABELS validation)

add_executable(rig_dormand_prince_test dormand_prince_test.cc)
target_link_libraries(rig_dormand_prince_test PRIVATE fsdyn_common GTest::gtest_main)
gtest_discover_tests(rig_dormand_prince_test PROPERTIES LABELS unit)
