// Shared set-up of the oracle tests: the linear SPEC §1 law the collision and capture tests use
// (k1 = 1000 N/m, the paper's reduced mass) and a collision's branch sequence as text.
#pragma once

#include <cmath>
#include <string>

#include "demkit/oracles/collision.hpp"
#include "demkit/oracles/law.hpp"

namespace demkit::oracles::test {

// m* of two paper spheres (R = 0.5 mm, rho = 1e4 kg/m^3), kg.
inline constexpr double kMassStar = 2.618e-6;

// n = chi = 1, k1 = 1000 N/m, m* = kMassStar.
inline Law linear_law(double k2, double f0, double kadh, double e, bool limit_force = false) {
  return {.k1 = 1000,
          .k2 = k2,
          .f0 = f0,
          .kadh = kadh,
          .n = 1,
          .chi = 1,
          .e = e,
          .limit_force = limit_force,
          .mass_star = kMassStar};
}

// Exponents n, chi with k1 delta^n = 1000 N/m * delta at delta = 10 um (likewise kadh_lin for
// the adhesive branch), k2 = k2_over_k1 k1, m* = kMassStar.
inline Law scaled_law(double n, double chi, double k2_over_k1, double f0, double kadh_lin, double e,
                      bool limit_force = false) {
  const double k1 = 1000 * std::pow(1e-5, 1 - n);
  return {.k1 = k1,
          .k2 = k2_over_k1 * k1,
          .f0 = f0,
          .kadh = kadh_lin * std::pow(1e-5, 1 - chi),
          .n = n,
          .chi = chi,
          .e = e,
          .limit_force = limit_force,
          .mass_star = kMassStar};
}

// The branches of the collision's segments, "load unload adhesive*" (* = clamped).
inline std::string branch_sequence(const CollisionResult& r) {
  std::string s;
  for (const auto& g : r.segments) {
    if (!s.empty()) s += ' ';
    s += branch_name(g.branch);
    if (g.clamped) s += "*";
  }
  return s;
}

}  // namespace demkit::oracles::test
