// Speed of the results library against the anchors of docs/results.md "Speed" (an interactive CLI and an
// embeddable HTTP plot):
//   render a line plot of 1,000,000 samples (a full run, as `fsdyn plot` draws it) to PNG     <= 1 s
//   the same to SVG                                                                              <= 1 s
//   render the HTTP route's decimated plot (3 channels x 3,200 points) to PNG                   <= 50 ms
//   compare 1,000,000 model samples with 1,000 reference points (2,001-shift scan + refinement) <= 1 s
//   export 10,000,000 samples (10 channels) to HDF5                                              >= 50 M samples/s
// Each figure is CPU time (the machine is shared; wall time measures the neighbours) and its ratio to the
// anchor (> 1 is better than the anchor).
#include <time.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <unistd.h>

#include "results/compare.h"
#include "results/hdf5_export.h"
#include "results/line_plot.h"
#include "results/render.h"

namespace {

using namespace fsdyn::results;
using fsdyn::FieldViolations;

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// Best of `repeats` CPU times of f.
double best_of(int repeats, const std::function<void()>& f) {
  double best = 1e30;
  for (int k = 0; k < repeats; ++k) {
    const double t0 = cpu_seconds();
    f();
    best = std::min(best, cpu_seconds() - t0);
  }
  return best;
}

RunData make_run(int channels, int samples) {
  RunData r;
  r.run.set_id("bench");
  r.run.set_kind("rig");
  for (int c = 0; c < channels; ++c) {
    ChannelData ch{"ch" + std::to_string(c), "rad", "bench", {}, {}};
    ch.t.resize(samples);
    ch.v.resize(samples);
    for (int k = 0; k < samples; ++k) {
      ch.t[k] = 1e-4 * k;
      ch.v[k] = std::sin(1e-4 * k * (3 + c)) + 0.1 * std::sin(0.37 * k);
    }
    r.channels.push_back(std::move(ch));
  }
  return r;
}

void report(const char* what, double value, const char* unit, double anchor, bool lower_is_better) {
  const double ratio = lower_is_better ? anchor / value : value / anchor;
  std::printf("%-58s %12.4g %-10s anchor %-8.4g ratio %.2f %s\n", what, value, unit, anchor, ratio, ratio >= 1 ? "ok" : "BELOW ANCHOR");
}

}  // namespace

int main() {
  const RunData big = make_run(1, 1000000);
  LinePlotOptions o;
  o.channels = {"ch0"};
  FieldViolations v;
  const Figure f = *line_plot({big}, o, v);
  std::size_t bytes = 0;
  report("line plot, 1e6 samples -> PNG 800 x 500 (CPU s)", best_of(3, [&] { bytes = render(f, ImageFormat::kPng).size(); }), "s", 1.0, true);
  report("line plot, 1e6 samples -> SVG (CPU s)", best_of(3, [&] { bytes = render(f, ImageFormat::kSvg).size(); }), "s", 1.0, true);
  std::printf("  (SVG of 1e6 samples: %.1f MB)\n", bytes / 1e6);

  const RunData small = make_run(3, 3200);
  LinePlotOptions os;
  os.channels = {"ch0", "ch1", "ch2"};
  const Figure fs = *line_plot({small}, os, v);
  report("HTTP plot, 3 x 3200 points -> PNG (CPU s)", best_of(5, [&] { bytes = render(fs, ImageFormat::kPng).size(); }), "s", 0.05, true);

  std::vector<double> rt, rv;
  for (int k = 0; k < 1000; ++k) rt.push_back(10 + 0.08 * k), rv.push_back(std::sin(3 * (rt.back() - 0.3)) + 0.01);
  CompareOptions co;
  co.max_shift = 2;
  double shift = 0;
  report("compare, 1e6 model samples x 1000 reference points (CPU s)", best_of(3, [&] {
           FieldViolations w;
           shift = compare(big.channels[0].t, big.channels[0].v, rt, rv, co, w)->shift;
         }), "s", 1.0, true);
  std::printf("  (recovered shift %.6f)\n", shift);

  const RunData wide = make_run(10, 1000000);
  const auto path = std::filesystem::temp_directory_path() / ("fsdyn_results_bench_" + std::to_string(::getpid()) + ".h5");
  const double t = best_of(2, [&] { (void)write_hdf5(wide, path.string()); });
  std::filesystem::remove(path);
  report("HDF5 export, 10 channels x 1e6 samples (M samples/s, CPU)", 1e7 / t / 1e6, "M/s", 50, false);
  return 0;
}
