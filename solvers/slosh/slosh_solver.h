// SloshSolver: incompressible two-phase (liquid/gas) flow in a moving container, computed in the
// container frame on a staggered Cartesian grid (issue 5; docs/reference/sloshing-cfd.md 1.2 and 8.2).
//
// One step (t -> t + dt) is a list of named stages (step(); docs/slosh.md, Method), in this order:
//   1. choose_dt: the advective (CFL), body-force, rotation, capillary and output-time limits;
//   2. face densities, then geometric VOF with PLIC (Youngs normals), direction-split with the conservative
//      Weymouth & Yue (J. Comput. Phys. 229 (2010) 2853) divergence term: volume is conserved to the
//      projection tolerance (vof_advection.cc);
//   3. mass-momentum consistent advection on the staggered control volumes (Nangia, Patankar & Bhalla,
//      J. Comput. Phys. 390 (2019) 548): face density and momentum are transported with the same mass flux
//      and van Leer-limited upwind interpolation, so density ratios ~1000 stay stable (momentum.cc);
//   4. explicit Euler and Coriolis forces (docs/reference/sloshing-cfd.md 1.2);
//   5. implicit viscosity (backward Euler on div(mu grad u)), per component by Jacobi-preconditioned CG
//      (viscosity.cc);
//   6. body force: gravity, a_c and the centrifugal force enter as the potential Phi (spec 8.2 item 5)
//      through the balanced-force term Phi grad(rho) at faces, with p = p_d - rho Phi (the sign that makes
//      -grad p - rho grad Phi = -grad p_d + Phi grad rho; the spec's "p = p_d + rho Phi" has the opposite
//      sign of its own Phi, see docs/slosh.md);
//   7. the capillary (surface-tension) face force (surface_tension.h), with the same difference as grad p_d;
//   8. projection: div(dt/rho_f grad p_d) = div(u*) by MG-preconditioned CG (pressure_solver.h,
//      projection.cc);
//   9. the finiteness check.
// Every volume, flux and force is weighted by the cut-cell geometry (cell_open, face apertures). Every grid
// loop goes through grid_loops.h; profile() has each stage's time.
//
// Thread safety: one instance per run; uses OpenMP threads inside a step (thread_policy.h decides how many).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "solvers/common/solver_context.h"
#include "solvers/slosh/container_motion.h"
#include "solvers/slosh/flow_grid.h"
#include "solvers/slosh/pressure_solver.h"
#include "solvers/slosh/slosh_params.h"
#include "solvers/slosh/stage_profile.h"
#include "solvers/slosh/thread_policy.h"

namespace fsdyn::slosh {

// Integral quantities of the current state (spec 8.2 item 7).
struct Diagnostics {
  double liquid_volume = 0;        // m^3
  double volume_error = 0;         // (V - V0) / V0
  Vec3 mass_centre{0, 0, 0};       // of the liquid, m
  // Liquid inertia tensor about its mass centre, kg m^2: xx, yy, zz, xy, xz, yz.
  std::array<double, 6> inertia{};
  Vec3 pressure_force{0, 0, 0};    // N, force of the fluids on the container walls
  Vec3 viscous_force{0, 0, 0};     // N
  Vec3 pressure_moment{0, 0, 0};   // N m, about the container-frame origin
  Vec3 viscous_moment{0, 0, 0};
  double kinetic_energy = 0;       // J, relative to the container, both phases
  double max_speed = 0;            // m/s, relative
};

struct StepInfo {
  double dt = 0;
  int pressure_iterations = 0;
  double pressure_residual = 0;
  int viscous_iterations = 0;
  double clipped_volume = 0;  // |volume| removed by clipping c to [0, 1] this step, m^3
};

class SloshSolver {
 public:
  // REQUIRES: params.validate() reported nothing.
  explicit SloshSolver(const SloshParams& params);

  // Advances one step of at most max_dt (also bounded by the stability limits). Returns false when the
  // state became non-finite or the time step fell below params.min_dt; reason() then says which.
  bool step(double max_dt);
  const std::string& failure_reason() const { return failure_reason_; }
  const std::string& failure_message() const { return failure_message_; }

  // Runs to params.end_time into ctx: channels, samples, fields, summary, progress and stop.
  SolverOutcome run(SolverContext& ctx);

  // Externally supplied container kinematics (the flex coupling, docs/reference/flexible-rig.md 5.1-5.2):
  // advances from time() to t_end with the motion interpolated linearly in time from the state given by
  // the previous call (on the first call: `end` throughout) to `end`, sub-stepping at the solver's stable
  // dt. From the first call on, params.motion is no longer used (also not by diagnostics() or pressure()).
  // Runs that never call it are unchanged. Returns false as step() does (failure_reason()).
  // Requires: t_end >= time().
  bool advance(double t_end, const MotionState& end);
  // The container kinematics the solver uses at time t (prescribed or external).
  MotionState motion_at(double t) const;

  double time() const { return t_; }
  int64_t steps() const { return step_; }
  const StepInfo& last_step() const { return info_; }
  // Wall and CPU time per stage of step(), cumulative since construction.
  const StageProfile& profile() const { return profile_; }
  // OpenMP threads of the last step (thread_policy.h).
  int threads_in_use() const { return governor_.threads(); }
  const FlowGrid& grid() const { return grid_; }
  const SloshParams& params() const { return params_; }

  const std::vector<double>& volume_fraction() const { return c_; }
  // For initial states set from outside (curved tanks); call reset_volume_reference() afterwards.
  std::vector<double>& mutable_volume_fraction() { return c_; }
  // Takes the current liquid volume as V0 of the volume-error diagnostics.
  void reset_volume_reference();
  const std::vector<double>& velocity(int d) const { return u_[d]; }
  std::vector<double>& mutable_velocity(int d) { return u_[d]; }
  // Full pressure p = p_d - rho Phi at cell centres, Pa (gauge; its level is fixed by the solver's p_d).
  std::vector<double> pressure() const;
  // Cell-centred relative velocity (average of the two faces), component d.
  std::vector<double> cell_velocity(int d) const;

  Diagnostics diagnostics() const;
  // Height of the free surface (vertical coordinate) above the probe's column: bottom + liquid column
  // depth, by integrating the volume fraction along the vertical. Assumes a single-valued surface.
  double surface_height(double x, double y) const;
  // Smallest stable time step at the current state (advective, body-force and rotation limits).
  double stable_dt() const;

  // Peak memory of a run with these parameters, bytes (estimate, used before the start).
  static double estimate_memory_bytes(const SloshParams& params);

 private:
  void initialise_fill();
  // The stages of step(), in their order.
  bool choose_dt(double max_dt, double& dt);
  void update_face_properties();
  void advect_momentum(double dt);
  void momentum_fluxes(int d, int e, const std::vector<double>& rho, std::vector<double>& mflux,
                       std::vector<double>& pflux) const;
  void add_rotation_forces(double dt, const MotionState& ms);
  int solve_viscosity(double dt);
  // The implicit viscous system of one velocity component (viscosity.cc), kept between steps.
  struct ViscousSystem {
    std::array<std::vector<double>, 3> gup;   // conductance mu A / h of the upper e-face of each control volume
    std::array<std::vector<double>, 3> link;  // gup where both control volumes carry unknowns
    std::vector<double> diag, rhs;
  };
  void viscous_conductances(int d, const std::vector<double>& mu, ViscousSystem& s) const;
  void viscous_diagonal(int d, double dt, const std::vector<double>& mu, ViscousSystem& s) const;
  void apply_viscous(int d, const ViscousSystem& s, const std::vector<double>& x, std::vector<double>& y) const;
  int solve_viscous_component(int d, const ViscousSystem& s, std::vector<double>& x);
  void add_potential_force(double dt, const MotionState& ms);
  void add_capillary_force(double dt);
  void project(double dt);
  bool state_is_finite();
  void apply_thread_policy() { governor_.apply(); }
  Vec3 face_centre(int d, int i, int j, int k) const;
  double cell_density(std::size_t c) const { return c_[c] * params_.liquid.density + (1 - c_[c]) * params_.gas.density; }
  double cell_viscosity(std::size_t c) const { return c_[c] * params_.liquid.viscosity + (1 - c_[c]) * params_.gas.viscosity; }
  double velocity_scale() const;
  // Distance from a cut cell's open centroid to its embedded wall (first-order estimate open h / 2).
  double wall_distance(std::size_t q) const;
  void write_fields(SolverContext& ctx, int index, std::vector<std::pair<double, std::string>>& written) const;

  SloshParams params_;
  FlowGrid grid_;
  ContainerMotion motion_;
  // External motion segment [ext_t0_, ext_t1_] (advance()); empty for prescribed runs.
  std::optional<MotionState> ext_start_, ext_end_;
  double ext_t0_ = 0, ext_t1_ = 0;
  PressureSolver pressure_;
  int vertical_;  // 1 in 2D, 2 in 3D
  Vec3 phi_ref_;  // reference point of the body potential (domain centre)

  std::vector<double> c_;                  // liquid volume fraction of the open cell volume
  std::array<std::vector<double>, 3> u_;   // face velocities relative to the container
  std::vector<double> p_;                  // p_d at cell centres
  std::array<std::vector<double>, 3> rho_face_;  // face densities of the current step
  std::array<std::vector<double>, 3> conductance_;  // pressure conductances of the current step
  std::vector<double> work_cells_;         // a cell work array (cell densities or viscosities of a stage)
  ViscousSystem viscous_;
  std::array<std::vector<double>, 4> momentum_work_;  // face density, momentum, mass and momentum fluxes
  std::array<std::vector<double>, 3> u_new_;          // advected velocities before they replace u_
  std::array<std::vector<double>, 4> viscous_work_;  // CG vectors of the viscous solve

  double t_ = 0;
  int64_t step_ = 0;
  double volume0_ = 0;
  StepInfo info_;
  StageProfile profile_;
  ThreadGovernor governor_;
  std::string failure_reason_, failure_message_;
};

// VOF advection by one dt: direction-split PLIC fluxes with the Weymouth-Yue divergence correction.
// sweep_offset rotates the sweep order between steps. Returns the volume removed by clipping (m^3).
double advect_volume_fraction(const FlowGrid& grid, std::vector<double>& c, const std::array<std::vector<double>, 3>& u,
                              double dt, int sweep_offset);

// Youngs normal (pointing out of the liquid, un-normalised, cell units) of cell (i, j, k); walls and closed
// cells mirror the cell's own value (90 degree contact angle, spec 8.1).
Vec3 youngs_normal(const FlowGrid& grid, const std::vector<double>& c, int i, int j, int k);

}  // namespace fsdyn::slosh
