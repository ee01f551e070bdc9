// Speed against error of the kit's reference two-body driver (reference/single collide_eepa):
// for each dt factor f (dt = f sqrt(m/k2), m = 2 m* the mass of one of the two equal spheres, the
// kit's default f = 0.1 of SPEC §5), the restitution, peak force and steps of one head-on
// collision and its cost in ns per collision (the collision repeated for >= 0.2 s, best of 3).
// The truth (oracles, `demkit oracle collision`) is compared by bench/fronts.py.
//
//   bench_collision LAW V0 F1 [F2 ...]   LAW: linear (k = 1 kN/m, e = 0.4) |
//                                        eskal-e0.9 (k1 = 1 kN/m, k2 = 3.5 kN/m, f0 = -3 mN, e =
//                                        0.9)
// prints one JSON object: {"law", "v0", "mass_star", "params", "rows": [{"dt_factor", "dt",
// "restitution", "max_force", "steps", "ns_per_collision"}]}
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "reference/contact/eepa.hpp"
#include "reference/single/two_body.hpp"

using namespace demkit::ref;

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: bench_collision linear|eskal-e0.9 V0 F1 [F2 ...]\n");
    return 2;
  }
  const std::string law = argv[1];
  EepaParams p;
  p.k1 = p.k2 = 1000;
  p.e = 0.4;
  if (law == "eskal-e0.9") {
    p.k2 = 3500;
    p.f0 = -0.003;
    p.e = 0.9;
  } else if (law != "linear") {
    std::fprintf(stderr, "bench_collision: LAW must be linear or eskal-e0.9\n");
    return 2;
  }
  const double v0 = std::atof(argv[2]);
  const double mass_star = 0.5 * 1e4 * M_PI / 6 * 1e-9;  // two spheres d = 1 mm, rho = 1e4 kg/m^3
  const auto c = make_eepa_coeffs(p);
  nlohmann::json out;
  out["law"] = law;
  out["v0"] = v0;
  out["mass_star"] = mass_star;
  out["params"] = {{"k1", p.k1},     {"k2", p.k2}, {"f0", p.f0},
                   {"kadh", p.kadh}, {"e", p.e},   {"mass_star", mass_star}};
  for (int a = 3; a < argc; ++a) {
    const double f = std::atof(argv[a]);
    CollisionSetup s;
    s.mass_star = mass_star;
    s.v0 = v0;
    s.dt = f * std::sqrt(2 * mass_star / p.k2);
    const CollisionOutcome r = collide_eepa(c, s);
    double best = 1e300;
    for (int trial = 0; trial < 3; ++trial) {
      long reps = 0;
      double sink = 0;
      const auto t0 = std::chrono::steady_clock::now();
      double el = 0;
      do {
        for (int k = 0; k < 16; ++k)
          sink += collide_eepa(c, s).restitution;
        reps += 16;
        el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      } while (el < 0.2);
      if (sink == 12345.678) std::puts("");
      best = std::min(best, el / static_cast<double>(reps));
    }
    out["rows"].push_back({{"dt_factor", f},
                           {"dt", s.dt},
                           {"stuck", r.stuck},
                           {"restitution", r.restitution},
                           {"max_force", r.max_force},
                           {"steps", r.steps},
                           {"ns_per_collision", best * 1e9}});
  }
  std::cout << out.dump() << "\n";
  return 0;
}
