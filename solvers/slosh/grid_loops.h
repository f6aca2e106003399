// Grid loops of the sloshing solver: every loop over cells, faces or a multigrid level goes through these
// helpers, which own the OpenMP work sharing, so the parallel-region policy (docs/slosh.md, Threads) lives
// in one place (issue 15 item 5, issue 17 item 1).
//
// Policy: a loop runs on the team only when the team has more than one thread and the loop has at least
// kParallelPoints points; below that a fork-join (two futex round trips, tens of microseconds in a VM) costs
// more than the work. Static scheduling over the outer (k, j) rows: the same thread touches the same rows in
// every loop, which is also the first touch of the arrays (the constructor's fills go through these loops).
// A domain decomposition (issue 17 item 4) would run the same helpers over its own block.
//
// Thread safety: the bodies run concurrently for different points; a body may write only to its own point's
// entries (or use the reductions below).
#pragma once

#include <algorithm>
#include <cstddef>

#include "solvers/slosh/flow_grid.h"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace fsdyn::slosh {

// Loops with fewer points run on the calling thread (measured: docs/slosh.md, Threads).
inline constexpr std::size_t kParallelPoints = 16384;

// True when a loop of `points` points should be shared among the team.
inline bool share_loop(std::size_t points) {
#ifdef _OPENMP
  return points >= kParallelPoints && omp_get_max_threads() > 1 && !omp_in_parallel();
#else
  (void)points;
  return false;
#endif
}

// body(j, k) for every row (j, k) of n1 x n2 rows that hold `points` points in all (the rows are shared
// among the team when points >= kParallelPoints).
template <class Body>
void for_each_row(int n1, int n2, std::size_t points, Body&& body) {
  [[maybe_unused]] const bool shared = share_loop(points);
#pragma omp parallel for collapse(2) schedule(static) if (shared)
  for (int k = 0; k < n2; ++k)
    for (int j = 0; j < n1; ++j) body(j, k);
}

// body(i, j, k, index) for every point of an n0 x n1 x n2 box, index = i + n0 (j + n1 k).
template <class Body>
void for_each_point(int n0, int n1, int n2, Body&& body) {
  const std::size_t s1 = std::size_t(n0), s2 = std::size_t(n0) * n1;
  for_each_row(n1, n2, s2 * n2, [&](int j, int k) {
    const std::size_t row = s1 * j + s2 * k;
    for (int i = 0; i < n0; ++i) body(i, j, k, row + i);
  });
}

// body(i, j, k, q) for every cell (i, j, k) of the grid, q = grid.cell(i, j, k).
template <class Body>
void for_each_cell(const FlowGrid& g, Body&& body) {
  for_each_point(g.n(0), g.n(1), g.n(2), body);
}

// body(i, j, k, f) for every d-face (i, j, k) (boundary faces included), f = grid.face(d, i, j, k).
template <class Body>
void for_each_face(const FlowGrid& g, int d, Body&& body) {
  for_each_point(g.fn(d, 0), g.fn(d, 1), g.fn(d, 2), body);
}

// As for_each_cell, for bodies whose cost varies by orders of magnitude between cells (work only in the
// interface band): rows are handed out dynamically, a few at a time.
template <class Body>
void for_each_cell_uneven(const FlowGrid& g, Body&& body) {
  const int n0 = g.n(0), n1 = g.n(1), n2 = g.n(2);
  [[maybe_unused]] const bool shared = share_loop(g.cell_count());
#pragma omp parallel for collapse(2) schedule(dynamic, 4) if (shared)
  for (int k = 0; k < n2; ++k)
    for (int j = 0; j < n1; ++j)
      for (int i = 0; i < n0; ++i) body(i, j, k, g.cell(i, j, k));
}

// body(n) for n in [0, count): flat loops over arrays.
template <class Body>
void for_each_index(std::size_t count, Body&& body) {
  [[maybe_unused]] const bool shared = share_loop(count);
#pragma omp parallel for schedule(static) if (shared)
  for (std::size_t n = 0; n < count; ++n) body(n);
}

// Sum and maximum of term(n) over n in [0, count). The sum's order depends on the thread count (round-off).
template <class Term>
double sum_over(std::size_t count, Term&& term) {
  [[maybe_unused]] const bool shared = share_loop(count);
  double s = 0;
#pragma omp parallel for schedule(static) reduction(+ : s) if (shared)
  for (std::size_t n = 0; n < count; ++n) s += term(n);
  return s;
}

template <class Term>
double max_over(std::size_t count, Term&& term) {
  [[maybe_unused]] const bool shared = share_loop(count);
  double m = 0;
#pragma omp parallel for schedule(static) reduction(max : m) if (shared)
  for (std::size_t n = 0; n < count; ++n) m = std::max(m, term(n));
  return m;
}

}  // namespace fsdyn::slosh
