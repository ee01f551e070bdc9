// demkit oracles — path oracle (SPEC §1 table applied to a prescribed overlap sequence).
//
// Derivation
// ----------
// State: the plastic overlap raised to n, P = delta_p^n (0 at first touch). For each overlap
// delta > 0 let D = delta^n, C = delta^chi and the trial t = k2 (D - P):
//   t >= k1 D          -> virgin loading, f = f0 + k1 D,     P <- lambda_p D  (lambda_p = 1 -
//   k1/k2) k1 D > t > -kadh C -> unloading/reloading, f = f0 + t,   P unchanged t <= -kadh C ->
//   adhesive, f = f0 - kadh C,         P <- D + (kadh/k2) C
// delta <= 0: the contact is free, f = 0 and the history is lost (P <- 0).
//
// Continuity: the virgin update makes the new k2 line pass through (D, k1 D) since
// k2 (D - lambda_p D) = k1 D; the adhesive update makes it pass through (D, -kadh C) since
// k2 (D - D - kadh C/k2) = -kadh C. Hence f is continuous in delta along any path at every
// switch, and a later unload from (or reload towards) that point starts on the new line: the
// "infinite number of k2 paths" of the paper. Reloading on such a line meets the k1 curve where
// k2 (D - P) = k1 D, i.e. D = P k2/(k2 - k1) (never for k1 = k2, where P stays 0).
#include "demkit/oracles/path.hpp"

#include <cmath>

namespace demkit::oracles {

PathPoint path_step(const Law& law, PathState& state, double delta) {
  if (!(delta > 0)) {
    state.delta_p_pow_n = 0.0;
    return {0.0, Branch::free, 0.0};
  }
  const double chi = chi_of(law);
  const double D = std::pow(delta, law.n);
  const double C = std::pow(delta, chi);
  const double t = law.k2 * (D - state.delta_p_pow_n);
  PathPoint p{};
  if (t >= law.k1 * D) {
    p.f_hys = law.f0 + law.k1 * D;
    p.branch = Branch::load;
    state.delta_p_pow_n = lambda_p(law) * D;
  } else if (t > -law.kadh * C) {
    p.f_hys = law.f0 + t;
    p.branch = Branch::unload;
  } else {
    p.f_hys = law.f0 - law.kadh * C;
    p.branch = Branch::adhesive;
    state.delta_p_pow_n = D + (law.kadh / law.k2) * C;
  }
  p.delta_p = state.delta_p_pow_n > 0 ? std::pow(state.delta_p_pow_n, 1.0 / law.n) : 0.0;
  return p;
}

std::vector<PathPoint> path_oracle(const Law& law, const std::vector<double>& delta) {
  validate(law);
  PathState s;
  std::vector<PathPoint> out;
  out.reserve(delta.size());
  for (double d : delta)
    out.push_back(path_step(law, s, d));
  return out;
}

}  // namespace demkit::oracles
