# fsdyn_swim: the swimming Kirchhoff beam in potential flow (docs/reference/swimming-beam.md).
add_library(fsdyn_swim STATIC
  chain.cc
  outline.cc
  panel.cc
  added_mass.cc
  added_mass_derivative.cc
  stored_energy.cc
  discrete_lagrangian.cc
  swim_params.cc
  swim_run.cc
  swim_record.cc
  table1.cc)
target_link_libraries(fsdyn_swim PUBLIC fsdyn_common)
# The panel influence coefficients and their derivatives are complex products of finite numbers; without
# this flag every complex multiplication carries the C99 Annex G inf/nan recovery check (a branch and a
# possible __muldc3 call). There are no complex-by-complex divisions in panel.cc, so results are unchanged.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-fcx-limited-range FSDYN_HAVE_CX_LIMITED_RANGE)
if(FSDYN_HAVE_CX_LIMITED_RANGE)
  set_source_files_properties(panel.cc PROPERTIES COMPILE_OPTIONS -fcx-limited-range)
endif()
