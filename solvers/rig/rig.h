// The rigid spinning rig solver's public API (docs/reference/rigid-pendulum.md; docs/rig.md): a RigParams case
// (the SATELL rig in SI: platform, two pendulum slosh masses, Hooke joint, spin profile, collar) is validated
// into FieldViolations (validate), analysed about its relative equilibrium (analyze_stability: linearisation,
// eigenvalues, the seed's balance rules, the Hessian classification) and run into a SolverContext as a
// nonlinear time integration (run_rig, channels rig_channels()); a SweepParams grid of such cases is
// classified point by point (run_sweep). This is the header other libraries and the jobs layer include; the
// headers below it are the parts.
// Invariants: none. Thread safety: every function uses only its arguments; concurrent runs are independent.
#pragma once

#include "solvers/rig/equilibrium.h"  // relative equilibrium of a spin rate (the linearisation's base state)
#include "solvers/rig/rig_params.h"   // RigParams, SpinProfile, validate(RigParams)
#include "solvers/rig/simulate.h"     // run_rig, rig_channels, initial_state
#include "solvers/rig/stability.h"    // analyze_stability, linearize, seed_balance_rules
#include "solvers/rig/sweep.h"        // SweepParams, run_sweep, sweep_points, sweep_csv
