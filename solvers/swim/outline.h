// A PanelBody is a set of closed polygonal contours (counterclockwise, so that the right-hand normal of
// each panel points into the fluid) whose panels are each owned by one beam element. build_outline() makes
// the default body of docs/reference/swimming-beam.md section 6: one contour symmetric about the
// deformed centreline with half-width h(s), m panels per face per element (2m per element), mitred joints
// (bisector normal, mitre length h / cos(psi/2)) and sharp tips where h = 0 (section 6.2).
// The shape derivative of the outline is given per joint j as a ShapeDirection: the node velocities when
// elements j+1..N-1 rotate rigidly by a unit angle about joint j (spec 6.6 option 3 made exact), so that
// d(anything)/d psi_j follows by the chain rule.
// Invariants: panels index existing nodes; owners are in [0, n_elements).
// Thread safety: plain values.
#pragma once

#include <functional>
#include <vector>

#include "solvers/swim/chain.h"

namespace fsdyn::swim {

struct Panel {
  int a = 0, b = 0;  // node indices, from a to b (counterclockwise around the body)
  int owner = 0;     // element whose rigid motion moves this panel (spec 5.1)
};

struct PanelBody {
  int n_elements = 0;
  std::vector<Vec2> nodes;
  std::vector<Panel> panels;
  std::vector<Vec2> element_centre;   // r_k
  std::vector<double> element_angle;  // theta_k
};

// Velocities of everything in a PanelBody along one shape direction.
struct ShapeDirection {
  std::vector<Vec2> dnodes;
  std::vector<Vec2> dcentre;
  std::vector<double> dangle;
  std::vector<int> panel_motion;  // per panel: 0 fixed, 1 rotating rigidly, -1 deforming (see PanelSystem)
  Vec2 pivot = Vec2::Zero();      // centre of the rigid rotation of the panels labelled 1 (the joint)
};

// Half-width of the outline at arclength s in [0, l] (m). Must be 0 at s = 0 and s = l for sharp tips.
using HalfWidth = std::function<double(double s)>;

// The ellipse-taper profile h(s) = h0 sqrt(1 - (2 s / l - 1)^2) (spec 6.1).
HalfWidth ellipse_taper(double h0, double length);
// Linear interpolation of a table (s / l, h) sorted in s / l, extended by its end values.
HalfWidth tabulated_half_width(std::vector<double> s_over_l, std::vector<double> h, double length);

// Builds the outline of the chain at q with m panels per face per element (spec 6.2). Nodes run
// counterclockwise around the body; panels are listed sorted by owner element.
// Requires: m >= 1, |psi_j| < pi for every joint.
PanelBody build_outline(const Chain& chain, const VecX& q, const HalfWidth& h, int m);

// The N-1 shape directions of build_outline(chain, q, h, m), one per joint (spec 6.6).
std::vector<ShapeDirection> outline_shape_directions(const Chain& chain, const VecX& q, const HalfWidth& h,
                                                     int m);

}  // namespace fsdyn::swim
