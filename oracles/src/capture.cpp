// demkit oracles — capture velocity (SPEC §8: adhesive elasto-plastic collisions stick below it).
//
// Derivation of the closed form (e = 1, n = chi = 1)
// -------------------------------------------------
// Without damping, m v^2/2 changes by -f_hys d(delta). Loading on k1 from 0 to dm:
//   m v0^2/2 = f0 dm + k1 dm^2/2.                                                  (1)
// Unloading from dm on the k2 line (dp = lambda_p dm) to delta_min = k2 dp/(k2 + kadh) and on
// the adhesive branch to 0 gives back
//   E_out = f0 dm + (k2/2)[(dm - dp)^2 - (dmin - dp)^2] - kadh dmin^2/2
//         = f0 dm + (a/2) dm^2,   a = k1^2/k2 - kadh (k2 - k1)^2/(k2 (k2 + kadh)).
// On the way out the force is positive above its zero and negative (attractive) everywhere
// below it (the k2 line rises with delta, the adhesive branch f0 - kadh delta <= f0 <= 0), so the
// kinetic energy is smallest at delta = 0: the bodies separate iff E_out > 0. For a > 0 that is
// dm > 2|f0|/a; inserting dm* = 2|f0|/a into (1):
//   m v_c^2/2 = -2 f0^2/a + 2 k1 f0^2/a^2   =>   v_c = (2|f0|/a) sqrt((k1 - a)/m*).
// (k1 - a >= k1 - k1^2/k2 >= 0.) For a <= 0 every collision sticks (+infinity); k1 = k2 gives
// a = k1 and v_c = 0 (a conservative law returns every joule). Collisions below v_c turn back
// inside the contact (stuck); above it they separate.
//
// Bisection: collide() decides stuck/free; the bracket is found by doubling/halving from
// 1e-2 m/s (up to 1e8 m/s; down to the resolution floor, see resolution_floor), then bisected
// to the relative tolerance.
#include "demkit/oracles/capture.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "demkit/oracles/collision.hpp"

namespace demkit::oracles {

std::optional<double> capture_velocity_closed_form(const Law& law) {
  validate(law, true);
  if (law.e != 1.0 || law.n != 1.0 || chi_of(law) != 1.0) return std::nullopt;
  const double k1 = law.k1, k2 = law.k2, kadh = law.kadh;
  const double a = k1 * k1 / k2 - kadh * (k2 - k1) * (k2 - k1) / (k2 * (k2 + kadh));
  if (!(a > 0)) return std::numeric_limits<double>::infinity();
  return 2.0 * std::abs(law.f0) / a * std::sqrt((k1 - a) / law.mass_star);
}

namespace {
// Below v_f = sqrt(|f0| L_f/m*), L_f = (|f0|/k1)^(1/n), the pull-off itself sets the speeds in the
// contact; a round-off of eps L_f in delta then injects |f0| eps L_f of energy, i.e. an
// impact speed below about 1e-6 v_f cannot be told from capture. The search stops there.
double resolution_floor(const Law& law) {
  if (law.f0 == 0) return 1e-12;
  const double Lf = std::pow(std::abs(law.f0) / law.k1, 1.0 / law.n);
  return std::max(1e-12, 1e-6 * std::sqrt(std::abs(law.f0) * Lf / law.mass_star));
}
}  // namespace

double capture_velocity(const Law& law, double rel_tol) {
  validate(law, true);
  if (!(rel_tol > 0)) throw std::invalid_argument("capture_velocity: rel_tol must be > 0");
  auto stuck = [&](double v) { return collide(law, v).stuck; };
  double lo, hi;
  const double v_start = 1e-2;
  if (stuck(v_start)) {
    lo = v_start;
    hi = 2 * v_start;
    while (stuck(hi)) {
      lo = hi;
      hi *= 2;
      if (hi > 1e8)
        throw std::domain_error("capture_velocity: every collision up to 1e8 m/s sticks");
    }
  } else {
    hi = v_start;
    lo = 0.5 * v_start;
    const double floor = resolution_floor(law);
    while (!stuck(lo)) {
      hi = lo;
      lo *= 0.5;
      if (lo < floor) return 0.0;
    }
  }
  while (hi - lo > rel_tol * hi) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    if (stuck(mid))
      lo = mid;
    else
      hi = mid;
  }
  return lo;
}

}  // namespace demkit::oracles
