#include "solvers/slosh/slosh_channels.h"

namespace fsdyn::slosh {

std::vector<ChannelInfo> slosh_channels(const SloshParams& p) {
  std::vector<ChannelInfo> ch = {
      {"dt", "s", "time step"},
      {"volume", "m^3", "liquid volume"},
      {"volume_error", "1", "(V - V0) / V0"},
      {"mass_centre_x", "m", "liquid mass centre"},
      {"mass_centre_y", "m", "liquid mass centre"},
      {"mass_centre_z", "m", "liquid mass centre"},
      {"inertia_xx", "kg m^2", "liquid inertia about its mass centre"},
      {"inertia_yy", "kg m^2", "liquid inertia about its mass centre"},
      {"inertia_zz", "kg m^2", "liquid inertia about its mass centre"},
      {"inertia_xy", "kg m^2", "liquid inertia about its mass centre"},
      {"inertia_xz", "kg m^2", "liquid inertia about its mass centre"},
      {"inertia_yz", "kg m^2", "liquid inertia about its mass centre"},
      {"pressure_force_x", "N", "pressure force on the container"},
      {"pressure_force_y", "N", "pressure force on the container"},
      {"pressure_force_z", "N", "pressure force on the container"},
      {"viscous_force_x", "N", "viscous force on the container"},
      {"viscous_force_y", "N", "viscous force on the container"},
      {"viscous_force_z", "N", "viscous force on the container"},
      {"pressure_moment_x", "N m", "pressure moment about the container origin"},
      {"pressure_moment_y", "N m", "pressure moment about the container origin"},
      {"pressure_moment_z", "N m", "pressure moment about the container origin"},
      {"viscous_moment_x", "N m", "viscous moment about the container origin"},
      {"viscous_moment_y", "N m", "viscous moment about the container origin"},
      {"viscous_moment_z", "N m", "viscous moment about the container origin"},
      {"kinetic_energy", "J", "kinetic energy relative to the container"},
      {"max_speed", "m/s", "largest relative face velocity"},
      {"pressure_iterations", "1", "MG-PCG iterations of the last step"},
  };
  for (const auto& probe : p.probes) ch.push_back({"probe." + probe.name, "m", "free-surface height at the probe"});
  return ch;
}

}  // namespace fsdyn::slosh
