// The seed rigs with CFD tanks (docs/rig_cfd.md "Cases"), in SI units: S2 (spin about the maximum axis,
// Appendix B Table 1, six-inch spheres) and 3S (minimum axis, Appendix A Table 1, 1-ft spheres; the
// reconstructed inputs A of docs/reference/rigid-pendulum.md 3.6), each with half-full water tanks. The seed's
// upper assembly includes the non-slosh liquid; dry_rig_from_seed removes it, so the CFD liquid replaces the
// pendulums and the non-slosh masses together. Shared by the tests and the benchmark (the examples
// examples/rig/cfd_*.json hold the same numbers).
#pragma once

#include "solvers/couple/rig_cfd.h"

namespace fsdyn::couple {

RigCfdParams s2_cfd_rig(int cells_per_radius);
RigCfdParams s3_cfd_rig(int cells_per_radius);  // the CAMS run 3S

}  // namespace fsdyn::couple
