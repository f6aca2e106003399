#include "solvers/slosh/geometry/plane_cut.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace fsdyn::slosh {
namespace {
// Below this a normal component counts as zero: the cut is then a lower-dimensional problem.
constexpr double kTinyNormal = 1e-12;
}  // namespace

double line_area(double nx, double ny, double alpha) {
  // Shift to the corner square [0,1]^2 with non-negative normal components.
  double al = alpha + 0.5 * (nx + ny);
  if (nx < 0) { al -= nx; nx = -nx; }
  if (ny < 0) { al -= ny; ny = -ny; }
  if (al <= 0) return 0.0;
  if (al >= nx + ny) return 1.0;
  double area;
  if (nx < kTinyNormal) {
    area = al / ny;
  } else if (ny < kTinyNormal) {
    area = al / nx;
  } else {
    // Triangle al^2/2 minus the parts beyond x = 1 and y = 1 (Scardovelli & Zaleski 2000, eq. 2.2).
    double v = al * al;
    const double a = al - nx, b = al - ny;
    if (a > 0) v -= a * a;
    if (b > 0) v -= b * b;
    area = v / (2 * nx * ny);
  }
  return std::clamp(area, 0.0, 1.0);
}

double plane_volume(double nx, double ny, double nz, double alpha) {
  double al = alpha + 0.5 * (nx + ny + nz);
  if (nx < 0) { al -= nx; nx = -nx; }
  if (ny < 0) { al -= ny; ny = -ny; }
  if (nz < 0) { al -= nz; nz = -nz; }
  if (al <= 0) return 0.0;
  const double sum = nx + ny + nz;
  if (al >= sum) return 1.0;
  // Normalise so that n1 + n2 + n3 = 1, then sort n1 <= n2 <= n3.
  double n1 = nx / sum, n2 = ny / sum, n3 = nz / sum;
  al /= sum;
  if (n1 > n2) std::swap(n1, n2);
  if (n2 > n3) std::swap(n2, n3);
  if (n1 > n2) std::swap(n1, n2);
  if (n1 < kTinyNormal) {
    // The plane is parallel to one axis: the fraction is a line cut of the cross-section.
    return line_area(n2, n3, al - 0.5 * (n2 + n3));
  }
  // Symmetry V(al) = 1 - V(1 - al): evaluate for al <= 1/2 (eq. 2.4 of Scardovelli & Zaleski 2000).
  const bool flip = al > 0.5;
  const double a = flip ? 1.0 - al : al;
  const double n12 = n1 + n2;
  const double pr = 6.0 * n1 * n2 * n3;
  double v;
  if (a < n1) {
    v = a * a * a / pr;
  } else if (a < n2) {
    v = 0.5 * a * (a - n1) / (n2 * n3) + n1 * n1 / (6.0 * n2 * n3);
  } else if (a < std::min(n12, n3)) {
    v = (a * a * (3.0 * n12 - a) + n1 * n1 * (n1 - 3.0 * a) + n2 * n2 * (n2 - 3.0 * a)) / pr;
  } else if (n12 < n3) {
    v = (a - 0.5 * n12) / n3;
  } else {
    v = (a * a * (3.0 - 2.0 * a) + n1 * n1 * (n1 - 3.0 * a) + n2 * n2 * (n2 - 3.0 * a) +
         n3 * n3 * (n3 - 3.0 * a)) / pr;
  }
  v = std::clamp(v, 0.0, 1.0);
  return flip ? 1.0 - v : v;
}

}  // namespace fsdyn::slosh
