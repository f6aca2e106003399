// StageProfile: where a SloshSolver's time goes, per stage of the step (issue 17 item 1). Each stage is
// timed with the wall clock and the process CPU clock (all threads: on a shared machine the CPU time is the
// fair figure for the work, and with threads it also counts their waits). Cumulative since construction.
// The clocks cost ~1 us per stage and step (two clock_gettime calls), < 0.1 % of a 160^2 step.
//
// Thread safety: none; one per solver.
#pragma once

#include <array>
#include <chrono>
#include <ctime>

namespace fsdyn::slosh {

// The stages of SloshSolver::step(), in their order (docs/slosh.md, Method).
enum class Stage { kTimeStep, kFaceDensity, kVof, kMomentum, kRotation, kViscosity, kBodyForce, kCapillary,
                   kPressure, kCheck, kCount };
inline constexpr int kStageCount = static_cast<int>(Stage::kCount);

inline const char* stage_name(Stage s) {
  static constexpr const char* kNames[kStageCount] = {"time step", "face density", "VOF advection", "momentum",
                                                      "Euler+Coriolis", "viscosity", "body force",
                                                      "capillary force", "pressure", "checks"};
  return kNames[static_cast<int>(s)];
}

// Identifier form of the names, for summaries and channels ("pressure", "vof", ...).
inline const char* stage_key(Stage s) {
  static constexpr const char* kKeys[kStageCount] = {"time_step", "face_density", "vof", "momentum", "rotation",
                                                     "viscosity", "body_force", "capillary", "pressure", "check"};
  return kKeys[static_cast<int>(s)];
}

struct StageProfile {
  std::array<double, kStageCount> wall_seconds{};
  std::array<double, kStageCount> cpu_seconds{};
  double total_cpu() const {
    double s = 0;
    for (double v : cpu_seconds) s += v;
    return s;
  }
};

inline double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// Runs work() and adds its wall and CPU time to profile's entry for stage.
template <class Work>
void timed_stage(StageProfile& profile, Stage stage, Work&& work) {
  const auto w0 = std::chrono::steady_clock::now();
  const double c0 = process_cpu_seconds();
  work();
  profile.cpu_seconds[static_cast<int>(stage)] += process_cpu_seconds() - c0;
  profile.wall_seconds[static_cast<int>(stage)] +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
}

}  // namespace fsdyn::slosh
