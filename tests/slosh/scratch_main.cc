#include <cmath>
#include <cstdio>
#include <chrono>
#include "solvers/common/memory_context.h"
#include "solvers/slosh/slosh_solver.h"
#include "tests/slosh/test_cases.h"
using namespace fsdyn::slosh;
int main(int argc, char** argv) {
  std::string which = argc > 1 ? argv[1] : "hydro";
  if (which == "hydro") {
    auto p = testing::water_tank(1, 1, 0.5 + 0.3/32, 32, 32);
    SloshSolver s(p);
    for (int i = 0; i < 200; ++i) { s.step(0.01); if (i%20==0) { auto d = s.diagnostics(); std::printf("step %d t %g dt %g it %d umax %g verr %g\n", i, s.time(), s.last_step().dt, s.last_step().pressure_iterations, d.max_speed, d.volume_error);} }
  } else if (which == "cavity") {
    auto p = testing::cavity(32, 100);
    SloshSolver s(p);
    auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < 3000; ++i) { s.step(1); }
    double w = std::chrono::duration<double>(std::chrono::steady_clock::now()-t0).count();
    auto u = s.cell_velocity(0);
    for (int j = 0; j < 32; ++j) std::printf("%g %g\n", (j+0.5)/32, 0.5*(u[p.box.cell_index(15,j,0)]+u[p.box.cell_index(16,j,0)]));
    std::printf("t %g it %d wall %g\n", s.time(), s.last_step().pressure_iterations, w);
  } else if (which == "dam") {
    auto p = testing::dam_break(0.146, 80);
    SloshSolver s(p);
    auto t0 = std::chrono::steady_clock::now();
    double tend = 3/std::sqrt(2*9.81/0.146);
    while (s.time() < tend) { if(!s.step(1)) {std::printf("fail %s\n", s.failure_message().c_str()); break;}
      if (s.steps()%20==0) { auto d = s.diagnostics(); 
        // front
        int front=0; for (int i=0;i<80;++i) if (s.volume_fraction()[i] > 0.5) front = i;
        std::printf("t %g T %g front %g it %d verr %g umax %g\n", s.time(), s.time()*std::sqrt(2*9.81/0.146), (front+1)*4.0/80, s.last_step().pressure_iterations, d.volume_error, d.max_speed);} }
    double w = std::chrono::duration<double>(std::chrono::steady_clock::now()-t0).count();
    std::printf("steps %ld wall %g us/cell-step %g\n", (long)s.steps(), w, w*1e6/s.steps()/6400);
  }
}
