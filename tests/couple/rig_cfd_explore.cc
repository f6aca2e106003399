#include <cstdio>
#include <cstdlib>
#include <ctime>
#include "solvers/couple/rig_cfd_cases.h"
#include "solvers/couple/rig_cfd_equivalents.h"
using namespace fsdyn::couple;
int main(int argc, char** argv) {
  const int cpr = argc > 1 ? atoi(argv[1]) : 8;
  const double settle = argc > 2 ? atof(argv[2]) : 0.5;
  const double tend = argc > 3 ? atof(argv[3]) : 1.0;
  const int which = argc > 4 ? atoi(argv[4]) : 2;
  RigCfdParams p = which == 2 ? s2_cfd_rig(cpr) : s3_cfd_rig(cpr);
  if (argc > 5) p.tank.liquid.viscosity = atof(argv[5]);
  if (argc > 6) p.scheme = atoi(argv[6]) ? RigCfdParams::Scheme::kLagged : RigCfdParams::Scheme::kImplicit;
  p.settle_time = settle;
  std::printf("dry m %.4f p %.5f I %.5f %.5f %.5f\n", p.upper_mass, p.cg_height, p.i_xx, p.i_yy, p.i_zz);
  RigCfdSolver s(p);
  clock_t c0 = clock();
  FILE* csv = std::fopen(argc > 7 ? argv[7] : "/tmp/rigcfd_explore.csv", "w");
  s.settle([&](double tf) {
    const auto d = s.tanks()[0].solver().diagnostics();
    std::fprintf(csv, "%.4f,0,0,%.6e,%.6e,%.6e,0,0\n", tf - settle, d.mass_centre[0], d.mass_centre[1], d.mass_centre[2]);
  });
  std::printf("settle cpu %.2f s, liquid mass %.4f  steps %ld\n", double(clock() - c0) / CLOCKS_PER_SEC,
              s.tanks()[0].liquid_mass(), long(s.tanks()[0].solver().steps()));
  for (int n = 0; s.state().t < tend - 1e-9; ++n) {
    if (!s.step()) { std::printf("FAIL %s\n", s.failure().c_str()); return 1; }
    const auto& r = s.last_report();
    {
      const auto d = s.tanks()[0].solver().diagnostics();
      std::fprintf(csv, "%.4f,%.6e,%.6e,%.6e,%.6e,%.6e,%d,%.3e\n", s.state().t, s.state().q[1], s.state().q[2], d.mass_centre[0],
                   d.mass_centre[1], d.mass_centre[2], r.iterations, s.ledger().imbalance());
      std::fflush(csv);
    }
    if (n % 10 == 0) {
      const auto d = s.tanks()[0].solver().diagnostics();
      std::printf("t %.3f l1 %+.5f l2 %+.5f it %d res", s.state().t, s.state().q[1], s.state().q[2], r.iterations);
      for (double x : r.residuals) std::printf(" %.1e", x);
      std::printf(" | c %+.4f %+.4f %+.4f KE %.2e sub %ld | W %.4e dE %.4e D %.4e imb %.3e\n", d.mass_centre[0], d.mass_centre[1], d.mass_centre[2], d.kinetic_energy,
                  long(s.tanks()[0].last_substeps()), s.ledger().work_on_rig, s.ledger().energy - s.ledger().energy0,
                  s.ledger().dissipated, s.ledger().imbalance());
    }
  }
  std::printf("cpu liquid %.2f rig %.3f total %.2f\n", s.cpu_liquid_seconds(), s.cpu_rig_seconds(), double(clock() - c0) / CLOCKS_PER_SEC);
}
