// Beam configurations of a `swim` run at chosen times (issue 9, Build 2), in the style of Kanso, Marsden,
// Rowley and Melli-Huber (2005) and the seed's figures: the chain of rigid elements drawn element by element
// along its trajectory (the path of the centre of mass), each element as a segment along its tangent
// director d1 = (cos theta_k, sin theta_k) with a short tick along its normal director d2 at its centre.
//
// Data (solvers/swim/swim_record.cc): channels x_k, y_k (element centres, m) and theta_k (tangent angle, rad),
// k = 1 (head) ... N, and com_x, com_y. The element length is not recorded; it follows from the centres of a
// chain of rigid elements joined at their ends, r_{k+1} - r_k = (dl / 2)(d1_k + d1_{k+1}), so
// |r_{k+1} - r_k| = dl cos((theta_{k+1} - theta_k) / 2) (element_length(), averaged over the joints).
//
// Thread safety: pure functions.
#pragma once

#include <optional>
#include <vector>

#include "results/figure.h"
#include "results/run_data.h"

namespace fsdyn::results {

struct BeamShape {
  double t = 0;                  // sample time used (nearest to the one asked for)
  std::vector<double> x, y, theta;  // element centres and tangent angles, head first
};

// Number of elements recorded (largest k with x_k, y_k, theta_k present), 0 if none.
int element_count(const RunData& run);
// The shape at the sample nearest to t.
BeamShape shape_at(const RunData& run, double t);
// dl from the centres and angles of one shape (header comment); NaN with fewer than 2 elements.
double element_length(const BeamShape& s);

struct BeamShapesOptions {
  std::vector<double> times;  // empty: 6 evenly spaced over the run
  std::string title;
  int width = 900, height = 600;
};

// Violations: not a swim run ("kind"), no element channels ("history"), times outside the run ("times").
std::optional<Figure> beam_shapes(const RunData& run, const BeamShapesOptions& o, FieldViolations& v);

}  // namespace fsdyn::results
