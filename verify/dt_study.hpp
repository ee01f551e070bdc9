// The measured Delta-t study behind verify collision's tolerance: a plain DEM collision
// (plain_dem.hpp, both schemes) against the oracle, (1) over random EEPA laws, impact speeds,
// steps and touch phases: the largest |error| / theta of each quantity (theta_e, theta_tc, theta_d:
// collision_check.hpp), which sets C_e, C_tc, C_d; (2) over a fixed grid of laws (k2/k1, e,
// adhesion, n) x v0 x dt: the phase-averaged errors, their ratio to theta and the observed
// order in dt, which shows how the error depends on dt and on how plastic the contact is.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "demkit/oracles/law.hpp"
#include "verify/plain_dem.hpp"

namespace demkit::verify {

struct DtStudyResult {
  std::size_t collisions = 0;       // compared (both rebound)
  std::size_t skipped_capture = 0;  // v0 < 1.5 v_capture or stuck in the oracle
  std::size_t stuck_mismatch = 0;  // plain DEM stuck although the oracle rebounds (scored as e = 0)
  double max_ratio_e = 0;          // max |de| / theta_e
  double max_ratio_tc = 0;         // max |dtc|/tc / theta_tc
  double max_ratio_d = 0;          // max |ddmax|/dmax / theta_d
  double max_ratio_e_old = 0;  // max |de| / (Omega dt), the former absolute form, for comparison
  double max_theta = 0;        // largest Omega dt sampled
  std::string worst_e, worst_tc, worst_d;  // descriptions of the worst samples
  std::string stuck_example;               // one plain-DEM capture of a rebounding pair
};

// `laws` random laws, each at `steps_per_law` (dt, phase) samples with sqrt(k_eff/m*) dt in
// [0.005, max_stiffness_theta] and Omega dt <= 0.3. n_one_only restricts to n = chi = 1 (fast:
// exact oracle). With `rows`, every sample is also written there as a CSV row (header included:
// the law, v0, dt, the oracle's e, tc, dmax, s_e, the rates and the plain DEM's results).
DtStudyResult run_dt_study(std::size_t laws, std::size_t steps_per_law, std::uint64_t seed,
                           double max_stiffness_theta = 0.2, bool n_one_only = false,
                           std::FILE* rows = nullptr);

// Plain DEM at one (law, v0, dt), over `phases` touch phases (k - 1/2)/phases.
struct DtSample {
  double dt = 0, omega_dt = 0, theta_e = 0, theta_tc = 0, theta_d = 0;
  double mean_de = 0, max_de = 0;    // |e - e_o|
  double mean_dtc = 0, max_dtc = 0;  // |tc - tc_o| / tc_o
  double mean_dd = 0, max_dd = 0;    // |dmax - dmax_o| / dmax_o
  std::size_t stuck = 0;             // phases where the plain DEM captured a rebounding pair
};

struct DtGridRow {
  std::string label;  // the law
  oracles::Law law;
  double v0 = 0, e_o = 0, e_scale = 0;
  std::vector<DtSample> samples;                  // dt decreasing by `ratio` each
  double order_e = 0, order_tc = 0, order_d = 0;  // fitted p of mean error ~ dt^p (least squares)
};

DtSample plain_dem_sample(const oracles::Law& law, double v0, double dt, int phases = 16,
                          Scheme scheme = Scheme::verlet_half_step);

// The grid: n = 1 laws with k1 = 1 kN/m, m* = 2.618e-6 kg (the paper's), k2/k1 in {1, 3.5, 10}
// x e in {0.4, 0.9, 1} x {no adhesion, limit_force, f0 = -1 mN, f0 = -1 mN with kadh = 300 N/m},
// and Hertzian n = 1.5 sets without kadh, at v0 in {0.2, 1} m/s; sqrt(k_eff/m*) dt = 0.1 / 4^j,
// j = 0..levels-1. Captured pairs are left out.
std::vector<DtGridRow> run_dt_grid(int levels = 4, int phases = 16,
                                   Scheme scheme = Scheme::verlet_half_step);

}  // namespace demkit::verify
