// The measured Delta-t study behind verify collision's tolerance: random EEPA laws, impact
// speeds, steps and touch phases; a plain DEM collision (plain_dem.hpp) against the oracle.
// Reports the largest |error| / (Omega dt) of each quantity (Omega: collision_check.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace demkit::verify {

struct DtStudyResult {
  std::size_t collisions = 0;       // compared (both rebound)
  std::size_t skipped_capture = 0;  // v0 < 1.5 v_capture or stuck in the oracle
  std::size_t stuck_mismatch = 0;  // plain DEM stuck although the oracle rebounds (scored as e = 0)
  double max_ratio_e = 0;          // max |de| / (Omega dt)
  double max_ratio_tc = 0;         // max |dtc|/tc min(1, e) / (Omega dt)
  double max_ratio_d = 0;          // max |ddmax|/dmax / (Omega dt)
  double max_ratio_e_stiffness_only = 0;   // max |de| / (sqrt(k_eff/m*) dt), for comparison
  double max_theta = 0;                    // largest Omega dt sampled
  std::string worst_e, worst_tc, worst_d;  // descriptions of the worst samples
  std::string stuck_example;               // one plain-DEM capture of a rebounding pair
};

// `laws` random laws, each at `steps_per_law` (dt, phase) samples with sqrt(k_eff/m*) dt in
// [0.005, max_stiffness_theta]. n_one_only restricts to n = chi = 1 (fast: exact oracle).
DtStudyResult run_dt_study(std::size_t laws, std::size_t steps_per_law, std::uint64_t seed,
                           double max_stiffness_theta = 0.2, bool n_one_only = false);

}  // namespace demkit::verify
