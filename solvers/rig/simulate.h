// run_rig integrates the rig's nonlinear equations of motion (docs/reference/rigid-pendulum.md sections 2 and
// 2.9-2.10) from the initial state of a RigParams with the adaptive Dormand-Prince 5(4) integrator of
// solvers/common/dormand_prince.h, and records every coordinate and rate, the half-cone angle beta, the modal
// amplitudes, the motor torque, T, V, the Jacobi integral h, p_psi and the composite inertia and mass centre
// at sample_rate (dense output, so the samples do not constrain the step size).
//
// Events, located on the dense output to 1e-12 s:
//  - collar contact, |lambda1| or |lambda2| reaching collar_limit: recorded as the summary entry
//    "collar_contact_time" (kRecord), or ends the run kFailed "COLLAR_CONTACT" with a last sample at the
//    contact (kStop);
//  - chart singularity, |cos phi_i| or |cos lambda1| falling to kChartLimit (spec 2.3 and G4): ends the run
//    kFailed "PENDULUM_CHART_SINGULAR" (or "JOINT_CHART_SINGULAR") with a last sample there.
// A non-finite state or a step-size underflow returns diverged(...) with the step and time; what was
// recorded stays. stop_requested() is checked every step.
//
// REQUIRES: validate(p) found nothing. Thread-safe (no shared state).
#pragma once

#include <vector>

#include "solvers/common/solver_context.h"
#include "solvers/rig/rig_params.h"

namespace fsdyn::rig {

inline constexpr double kChartLimit = 0.02;  // |cos| below which a chart is treated as singular

// The initial full state (q, qdot) of p: the relative equilibrium of p's own g and spin rate plus the
// offsets of p (RigParams "Initial state").
void initial_state(const RigParams& p, double* q7, double* qd7);

// The channels run_rig records, in the order of its rows (the one list; the job's estimate counts it).
std::vector<ChannelInfo> rig_channels();

SolverOutcome run_rig(const RigParams& p, SolverContext& ctx);

}  // namespace fsdyn::rig
