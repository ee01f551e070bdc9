// demkit_verify_dt_study [LAWS] [STEPS_PER_LAW] [SEED] [n1|all] [ROWS.csv]: the random study
// behind the constants C_e, C_tc, C_d of `demkit verify collision` (the largest |error| / theta;
// ROWS.csv: every sample, for refitting).
// demkit_verify_dt_study grid: the fixed grid of laws x v0 x dt (phase-averaged errors, their
// ratio to theta, the fitted order in dt) and issue 21's plastic example.
// Both are described in docs/validating-your-code.md §4.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "demkit/oracles/law.hpp"
#include "verify/collision_check.hpp"
#include "verify/dt_study.hpp"

namespace {

void print_grid() {
  using demkit::verify::DtSample;
  using demkit::verify::Scheme;
  std::printf("law | v0 | e_o | s_e | per sqrt(k/m*)dt: Omega dt, mean|de|/e_o, max|de|/theta_e, "
              "max|dtc|/tc/theta_tc, max|dd|/d/theta_d | order p of mean |de|, |dtc|, |dd|\n");
  for (Scheme scheme : {Scheme::verlet_half_step, Scheme::verlet_predicted}) {
    const auto rows = demkit::verify::run_dt_grid(4, 16, scheme);
    double worst_e = 0, worst_tc = 0, worst_d = 0;
    double p_lo[2] = {1e9, 1e9}, p_hi[2] = {0, 0};  // order of e: [with beta_n or f0, without]
    for (const auto& r : rows) {
      if (scheme == Scheme::verlet_half_step)
        std::printf("%-34s %.2g %.4g %.3g |", r.label.c_str(), r.v0, r.e_o, r.e_scale);
      for (const DtSample& s : r.samples) {
        if (scheme == Scheme::verlet_half_step)
          std::printf(" %.3g: %.2g %.2f %.2f %.2f%s", s.omega_dt, s.mean_de / r.e_o,
                      s.max_de / s.theta_e, s.max_dtc / s.theta_tc, s.max_dd / s.theta_d,
                      s.stuck ? " (stuck)" : "");
        worst_e = std::max(worst_e, s.max_de / s.theta_e);
        worst_tc = std::max(worst_tc, s.max_dtc / s.theta_tc);
        worst_d = std::max(worst_d, s.max_dd / s.theta_d);
      }
      if (scheme == Scheme::verlet_half_step)
        std::printf(" | p %.2f %.2f %.2f\n", r.order_e, r.order_tc, r.order_d);
      const int smooth = r.law.e == 1.0 && r.law.f0 == 0 ? 1 : 0;
      p_lo[smooth] = std::min(p_lo[smooth], r.order_e);
      p_hi[smooth] = std::max(p_hi[smooth], r.order_e);
    }
    std::printf("grid, %s: %zu (law, v0) rows, largest ratios e %.3g tc %.3g dmax %.3g; order of "
                "e %.2f-%.2f with beta_n or f0, %.2f-%.2f without\n",
                demkit::verify::scheme_name(scheme), rows.size(), worst_e, worst_tc, worst_d,
                p_lo[0], p_hi[0], p_lo[1], p_hi[1]);
  }
  // issue 21 item 3: k1 = 1 kN/m, k2 = 3.5 kN/m, e = 0.4, no adhesion, m* = 2.618e-6 kg
  const demkit::oracles::Law l{
      .k1 = 1000, .k2 = 3500, .f0 = 0, .kadh = 0, .e = 0.4, .mass_star = 2.618e-6};
  const auto s = demkit::verify::plain_dem_sample(l, 0.1, 1e-7, 64);
  const demkit::verify::CollisionTolerance tol;
  std::printf("issue 21 example (k2/k1 = 3.5, e = 0.4, v0 = 0.1, dt = 1e-7, 64 phases): plain DEM "
              "max |de| %.3g (bound %.3g), max |dtc|/tc %.3g (bound %.3g), max |dd|/d %.3g "
              "(bound %.3g)\n",
              s.max_de, tol.c_e * s.theta_e, s.max_dtc, tol.c_tc * s.theta_tc, s.max_dd,
              tol.c_d * s.theta_d);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "grid") {
    print_grid();
    return 0;
  }
  const std::size_t laws = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 400;
  const std::size_t steps = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 20;
  const std::uint64_t seed = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 2024;
  const bool n_one_only = argc > 4 && std::string(argv[4]) == "n1";
  std::FILE* rows = argc > 5 ? std::fopen(argv[5], "w") : nullptr;
  if (argc > 5 && !rows) {
    std::fprintf(stderr, "%s: cannot write\n", argv[5]);
    return 2;
  }
  const demkit::verify::CollisionTolerance tol;
  const auto r = demkit::verify::run_dt_study(laws, steps, seed, 0.2, n_one_only, rows);
  if (rows) std::fclose(rows);
  std::printf("%zu collisions (%zu laws near capture skipped, %zu plain-DEM captures of rebounding "
              "pairs), max Omega dt = %.3g\n",
              r.collisions, r.skipped_capture, r.stuck_mismatch, r.max_theta);
  std::printf("  max |de|/theta_e          = %.4g  (C_e %g; the former |de|/(Omega dt): %.4g)\n",
              r.max_ratio_e, tol.c_e, r.max_ratio_e_old);
  std::printf("  max |dtc|/tc/theta_tc     = %.4g  (C_tc %g)\n", r.max_ratio_tc, tol.c_tc);
  std::printf("  max |ddmax|/dmax/theta_d  = %.4g  (C_d %g)\n", r.max_ratio_d, tol.c_d);
  std::printf("  worst restitution: %s\n  worst contact time: %s\n  worst max overlap: %s\n",
              r.worst_e.c_str(), r.worst_tc.c_str(), r.worst_d.c_str());
  if (r.stuck_mismatch) std::printf("  e.g. captured: %s\n", r.stuck_example.c_str());
  return 0;
}
