#include "solvers/slosh/plic.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace fsdyn::slosh {
namespace {

// Area of {n1 x + n2 y <= al} in the unit square, n1, n2 >= 0 (Scardovelli & Zaleski 2000, eq. 2.10).
double line_area(double n1, double n2, double al) {
  if (al <= 0) return 0;
  if (al >= n1 + n2) return 1;
  double area;
  if (n1 < 1e-14) area = al / n2;
  else if (n2 < 1e-14) area = al / n1;
  else {
    double v = al * al;
    double a = al - n1;
    if (a > 0) v -= a * a;
    a = al - n2;
    if (a > 0) v -= a * a;
    area = v / (2 * n1 * n2);
  }
  return std::clamp(area, 0.0, 1.0);
}

// Volume of {n . x <= al} in the unit cube, n >= 0 (Scardovelli & Zaleski 2000, section 3, symmetric form).
double plane_volume(double n1, double n2, double n3, double al) {
  if (al <= 0) return 0;
  const double sum = n1 + n2 + n3;
  if (al >= sum) return 1;
  n1 /= sum; n2 /= sum; n3 /= sum;
  al /= sum;
  const double al0 = std::min(al, 1 - al);
  double b1 = std::min(n1, n2), b3 = std::max(n1, n2), b2 = n3;
  if (b2 < b1) std::swap(b1, b2);
  else if (b2 > b3) std::swap(b2, b3);
  const double b12 = b1 + b2, bm = std::min(b12, b3);
  const double pr = std::max(6 * b1 * b2 * b3, 1e-50);
  double v;
  if (al0 < b1) v = al0 * al0 * al0 / pr;
  else if (al0 < b2) v = 0.5 * al0 * (al0 - b1) / (b2 * b3) + b1 * b1 * b1 / pr;
  else if (al0 < bm) v = (al0 * al0 * (3 * b12 - al0) + b1 * b1 * (b1 - 3 * al0) + b2 * b2 * (b2 - 3 * al0)) / pr;
  else if (b12 < b3) v = (al0 - 0.5 * bm) / b3;
  else
    v = (al0 * al0 * (3 - 2 * al0) + b1 * b1 * (b1 - 3 * al0) + b2 * b2 * (b2 - 3 * al0) + b3 * b3 * (b3 - 3 * al0)) / pr;
  return std::clamp(al <= 0.5 ? v : 1 - v, 0.0, 1.0);
}

}  // namespace

double plic_volume(const Vec3& m, double alpha, int dim) {
  double n[3] = {m[0], m[1], dim == 3 ? m[2] : 0.0};
  for (int d = 0; d < dim; ++d)
    if (n[d] < 0) { alpha -= n[d]; n[d] = -n[d]; }  // reflect x -> 1 - x
  return dim == 3 ? plane_volume(n[0], n[1], n[2], alpha) : line_area(n[0], n[1], alpha);
}

double plic_alpha(const Vec3& m, double c, int dim) {
  double lo = 0, hi = 0;
  for (int d = 0; d < dim; ++d) {
    lo += std::min(m[d], 0.0);
    hi += std::max(m[d], 0.0);
  }
  if (c <= 0) return lo;
  if (c >= 1) return hi;
  // Illinois regula falsi on the monotone V(alpha) - c, bracketed by [lo, hi].
  double flo = -c, fhi = 1 - c;
  int side = 0;
  double a = 0.5 * (lo + hi);
  for (int it = 0; it < 100; ++it) {
    a = (lo * fhi - hi * flo) / (fhi - flo);
    const double fa = plic_volume(m, a, dim) - c;
    if (std::abs(fa) < 1e-15 || hi - lo < 1e-15 * (std::abs(hi) + std::abs(lo) + 1)) break;
    if (fa > 0) {
      hi = a; fhi = fa;
      if (side == -1) flo *= 0.5;
      side = -1;
    } else {
      lo = a; flo = fa;
      if (side == 1) fhi *= 0.5;
      side = 1;
    }
  }
  return a;
}

double plic_sub_volume(const Vec3& m, double alpha, int dim, int axis, double x0, double x1) {
  Vec3 ms = m;
  ms[axis] = m[axis] * (x1 - x0);
  return plic_volume(ms, alpha - m[axis] * x0, dim);
}

}  // namespace fsdyn::slosh
