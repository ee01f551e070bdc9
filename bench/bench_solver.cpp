// What "model only what the scene needs" buys: one solver step on the same settled packing with
// the kernel specialised to the scene's features, against the generic kernel (clumps +
// tangential + rolling compiled in) on the same scene, and the cost of each feature a scene can
// add. Items/s = sphere-steps per second. Run: ./kit bench (ctest -L bench) or build/bench_solver.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>

#include "reference/solver/builder.hpp"
#include "reference/solver/solver.hpp"

using namespace demkit::ref;
using V3 = Eigen::Vector3d;

namespace {

struct Variant {
  bool clumps = false, friction = false, rolling = false, adhesion = false, generic = false;
};

// Sphere variants: the shared settled bed (4 407 spheres at rest, ../shared/scenes), so every
// variant sees the same packing and contacts. The clump variant: 1 000 paired particles on a
// jittered lattice after 3 000 settling steps (still moving; its contacts are reported).
Solver make(const Variant& v) {
  DemSystem s;
  EepaParams p;
  p.k1 = 1000;
  p.k2 = v.adhesion ? 3500 : 1000;
  p.f0 = v.adhesion ? -0.003 : 0;
  p.e = 0.4;
  p.kt = 2000.0 / 7;
  p.mu = v.friction ? 0.5 : 0;
  p.mu_r = v.rolling ? 0.001 : 0;
  set_uniform_law(s, p);
  s.gravity = V3(0, 0, -9.81);
  if (v.clumps) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1, 1);
    const Clump pair = paired_particle();
    int bodies = 0;
    for (int layer = 0; bodies < 1000; ++layer)
      for (int a = -4; a <= 4 && bodies < 1000; ++a)
        for (int b = -4; b <= 4 && bodies < 1000; ++b) {
          const V3 x(a * 1.6e-3 + 2e-5 * u(rng), b * 1.6e-3 + 2e-5 * u(rng),
                     0.8e-3 + layer * 1.6e-3);
          if (std::hypot(x.x(), x.y()) > 6.4e-3) continue;
          add_clump_body(s, pair, x,
                         Eigen::Quaterniond(
                             Eigen::AngleAxisd(3 * u(rng), V3(u(rng), u(rng), 1).normalized())));
          ++bodies;
        }
  } else {
    std::ifstream in(DEMKIT_BED_CSV);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      double id, x, y, z, d, rho;
      if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf", &id, &x, &y, &z, &d, &rho) == 6)
        add_sphere_body(s, V3(x, y, z), 0.5 * d, rho);
    }
  }
  EepaParams wall = p;
  wall.k2 = wall.k1;
  wall.f0 = 0;
  add_linear_wall(s, WallGeometry::plane(V3::Zero(), V3(0, 0, 1)), wall, "floor");
  add_linear_wall(s, WallGeometry::cylinder_inside(V3::Zero(), V3(0, 0, 1), 7.5e-3), wall, "side");
  s.dt = 1e-6;
  SolverOptions o;
  o.generic_kernel = v.generic;
  Solver solver(std::move(s), o);
  solver.run(v.clumps ? 3000 : 200);
  return solver;
}

void run(benchmark::State& st, Variant v) {
  Solver solver = make(v);
  for (auto _ : st)
    solver.step();
  st.SetItemsProcessed(st.iterations() * static_cast<long>(solver.system().spheres.size()));
  st.counters["contacts_per_sphere"] = 2.0 * static_cast<double>(solver.sphere_contacts()) /
                                       static_cast<double>(solver.system().spheres.size());
  st.SetLabel(solver.features().name() + (v.generic ? " (generic kernel)" : ""));
}

}  // namespace

BENCHMARK_CAPTURE(run, spheres_frictionless, Variant{false, false, false, false, false});
BENCHMARK_CAPTURE(run, spheres_frictionless_generic, Variant{false, false, false, false, true});
BENCHMARK_CAPTURE(run, spheres_friction, Variant{false, true, false, false, false});
BENCHMARK_CAPTURE(run, spheres_friction_generic, Variant{false, true, false, false, true});
BENCHMARK_CAPTURE(run, spheres_friction_rolling, Variant{false, true, true, false, false});
BENCHMARK_CAPTURE(run, spheres_friction_rolling_adhesion, Variant{false, true, true, true, false});
BENCHMARK_CAPTURE(run, clumps_friction_rolling_adhesion, Variant{true, true, true, true, false});
BENCHMARK_MAIN();
