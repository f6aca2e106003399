# fsdyn_results: what people look at (issue 9, docs/results.md): a plotting model rendered with cairo (PNG,
# SVG, PDF), reference CSV reading, comparisons with measurements (RMS, maximum error, best-fit time shift),
# per-kind pictures (sweep maps, swim beam shapes, slosh free-surface profiles and volume-fraction slices) and
# exports (HDF5 through the HDF5 C library, CSV, VTK XML series). Used by the CLI (client/cmd_plot.cc, ...)
# and the HTTP gateway (server/http_results_routes.cc); it works on the API's messages (runs.proto), never on
# the store.
find_package(PkgConfig REQUIRED)
# cairo (Debian libcairo2-dev): anti-aliased vector and raster rendering with PNG, SVG and PDF surfaces, so no
# image format is encoded by hand.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# HDF5 C library (Debian libhdf5-dev, serial): the export format engineers' tools (h5py, MATLAB, ParaView) read.
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)

add_library(fsdyn_results STATIC
  ticks.cc plot_frame.cc render.cc colour_map.cc contour.cc
  csv_table.cc compare.cc run_data.cc
  line_plot.cc sweep_map.cc beam_shapes.cc surface_profiles.cc vti_image.cc vof_slice.cc view.cc
  hdf5_export.cc csv_export.cc vtk_export.cc)
target_include_directories(fsdyn_results PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsdyn_results PUBLIC fsdyn_proto fsdyn_common PRIVATE PkgConfig::CAIRO PkgConfig::HDF5)
fsdyn_unity_build(fsdyn_results)
