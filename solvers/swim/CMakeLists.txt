# fsdyn_swim: the swimming Kirchhoff beam in potential flow (docs/reference/swimming-beam.md).
add_library(fsdyn_swim STATIC
  chain.cc
  outline.cc
  panel.cc
  added_mass.cc
  stored_energy.cc
  discrete_lagrangian.cc
  swim_params.cc
  swim_run.cc
  swim_record.cc
  table1.cc)
target_link_libraries(fsdyn_swim PUBLIC fsdyn_common)
