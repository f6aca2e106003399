# The validation tier (tests/validation/README.md): one file per reference case, each opening with its
# reference and tolerance; the reference data beside them in data/ (data/README.md: source and units).
# Added last by the top-level CMakeLists.txt, so every library is known here; a group whose library is not
# built (FSDYN_SOLVERS, FSDYN_BUILD_SERVICE) is skipped. The labels are those the tests had before they moved
# here: validation (fast, in `make test`), long (`make validate`), unit (reference checks of a fast kind).
set(FSDYN_VALIDATION_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

function(fsdyn_validation_test name label library)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ${library} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE FSDYN_VALIDATION_DATA_DIR="${FSDYN_VALIDATION_DATA_DIR}"
    FSDYN_VALIDATION_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

# The order-of-accuracy helper itself (observed_order.h).
fsdyn_validation_test(validation_observed_order_test unit GTest::gtest observed_order_test.cc)

if(TARGET fsdyn_slosh)
  # Box sloshing: Ghia cavity, Martin & Moyce dam break, rectangular-tank periods, hydrostatic rest.
  fsdyn_validation_test(validation_slosh_test validation fsdyn_slosh ghia_cavity_test.cc
    martin_moyce_dam_break_test.cc rectangular_tank_sloshing_test.cc hydrostatic_rest_test.cc)
  fsdyn_unity_build(validation_slosh_test)
  fsdyn_validation_test(validation_slosh_long long fsdyn_slosh cavity_and_dam_break_long.cc)
  # Observed orders of accuracy of the sloshing solver's parts (VOF advection, projection, viscosity).
  fsdyn_validation_test(validation_slosh_order_test validation fsdyn_slosh vof_advection_order_test.cc
    pressure_projection_order_test.cc viscosity_order_test.cc)
  # Spheres: the analytic references themselves (unit), the seed cases and rest states (validation, long).
  fsdyn_validation_test(validation_sphere_references_test unit fsdyn_slosh sphere_analytic_references_test.cc)
  fsdyn_validation_test(validation_sphere_test validation fsdyn_slosh sphere_seed_cases_test.cc
    sphere_hydrostatic_rest_test.cc)
  fsdyn_validation_test(validation_sphere_long long fsdyn_slosh sphere_seed_cases_long.cc sphere_tank_flow_long.cc)
endif()

if(TARGET fsdyn_flex)
  # Beam element and rotating-beam tables (label unit, as in tests/flex before the move).
  fsdyn_validation_test(validation_flex_beam_test unit fsdyn_flex cantilever_beam_element_test.cc
    rotating_beam_test.cc)
endif()

if(TARGET fsdyn_swim)
  fsdyn_validation_test(validation_swim_long long fsdyn_swim swim_table1_long.cc swim_convergence_long.cc)
endif()

if(TARGET fsdyn_rig)
  fsdyn_validation_test(validation_rig_stability_test validation fsdyn_rig rig_stability_test.cc)
endif()

# `compare` on a real slosh run through the job kind (results/ + jobs/).
if(TARGET fsdyn_results AND TARGET fsdyn_jobs AND TARGET fsdyn_slosh)
  fsdyn_validation_test(validation_surge_front_compare_test validation fsdyn_results
    martin_moyce_surge_front_compare_test.cc)
  target_link_libraries(validation_surge_front_compare_test PRIVATE fsdyn_jobs)
endif()
