# Tests of fsdyn_results (docs/results.md): plot geometry read back from the PNG with cairo, comparisons
# against synthetic references with known shifts, exports read back with independent readers (h5dump, the
# HDF5 library, Python's xml.etree for VTK).
find_package(PkgConfig REQUIRED)
pkg_check_modules(RESULTS_TEST_CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(RESULTS_TEST_HDF5 REQUIRED IMPORTED_TARGET hdf5)
find_program(H5DUMP h5dump)
if(NOT H5DUMP)
  set(H5DUMP "")  # the h5dump test then skips, saying so
endif()
find_package(Python3 COMPONENTS Interpreter)

add_executable(results_tests
  ticks_test.cc plot_geometry_test.cc compare_test.cc csv_table_test.cc kind_views_test.cc export_test.cc)
target_link_libraries(results_tests PRIVATE fsdyn_results PkgConfig::RESULTS_TEST_CAIRO PkgConfig::RESULTS_TEST_HDF5
  GTest::gtest_main)
fsdyn_unity_build(results_tests)
target_compile_definitions(results_tests PRIVATE
  FSDYN_VALIDATION_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/validation/data"
  FSDYN_H5DUMP="${H5DUMP}"
  FSDYN_PYTHON="${Python3_EXECUTABLE}")
gtest_discover_tests(results_tests PROPERTIES LABELS unit)

# compare on a real slosh run (the Martin and Moyce dam break through the slosh job) is a reference case:
# tests/validation/martin_moyce_surge_front_compare_test.cc.

# The HTTP plot and export routes on an in-process gateway (server/http_results_routes.cc).
if(TARGET fsdyn_server_core)
  add_executable(results_http_tests http_routes_test.cc)
  target_link_libraries(results_http_tests PRIVATE fsdyn_results fsdyn_server_core PkgConfig::RESULTS_TEST_CAIRO
    PkgConfig::RESULTS_TEST_HDF5 GTest::gtest_main)
  gtest_discover_tests(results_http_tests PROPERTIES LABELS unit)
endif()
