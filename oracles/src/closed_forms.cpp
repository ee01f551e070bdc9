// demkit oracles — closed forms of the linear spring–dashpot and the elasto-plastic cycle.
//
// Derivations
// -----------
// Linear spring–dashpot m x'' + beta x' + k x = 0, x(0) = 0, x'(0) = v0, with gamma = beta/2m,
// w0^2 = k/m, w = sqrt(w0^2 - gamma^2) and beta from eq. 7 (zeta = gamma/w0 =
// -ln e/sqrt(ln^2 e + pi^2) < 1):
//   x = (v0/w) e^{-gamma t} sin wt,   x' = v0 e^{-gamma t} (cos wt - (gamma/w) sin wt).
//   Contact ends at x = 0: t_c = pi/w = pi/sqrt(k/m - (beta/2m)^2); there
//   x' = -v0 e^{-gamma pi/w} = -v0 exp(-zeta pi/sqrt(1 - zeta^2)) = -v0 e (viscous tension
//   allowed). Maximum overlap at x' = 0: tan w t_m = w/gamma, x_max = (v0/w) e^{-gamma t_m} sin w
//   t_m. Force f = k x + beta x' = m v0 e^{-gamma t} [2 gamma cos wt + ((w0^2 - 2 gamma^2)/w) sin
//   wt]; f' is proportional to (w0^2 - 4 gamma^2) cos wt - (gamma/w)(3 w0^2 - 4 gamma^2) sin wt, so
//   the maximum is at tan w t_f = w (w0^2 - 4 gamma^2)/(gamma (3 w0^2 - 4 gamma^2)) when w0^2 > 4
//   gamma^2 (zeta < 1/2), and at t = 0 (f = beta v0) otherwise.
//
// Walton–Braun (n = 1, e = 1, f0 = kadh = 0): loading stores k1 d^2/2 = m v0^2/2; unloading on the
// k2 line from d to dp = (1 - k1/k2) d returns k2 (d - dp)^2/2 = (k1/k2) k1 d^2/2, so
// e = sqrt(k1/k2).
//
// Cycle dissipation (any n, chi; load 0 -> dm on k1, unload dm -> 0 on the k2 line then on the
// adhesive branch; f0 contributes f0 dm to both integrals and cancels):
//   W_load   = k1 dm^(n+1)/(n+1)
//   W_unload = k2 [(dm^(n+1) - dmin^(n+1))/(n+1) - dp^n (dm - dmin)] - kadh dmin^(chi+1)/(chi+1)
//   with dp^n = lambda_p dm^n and dmin the meeting point of the k2 line and the adhesive branch;
//   D = W_load - W_unload (>= 0, the area enclosed by the branches).
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "demkit/oracles/closed_forms.hpp"

namespace demkit::oracles {

double linear_damping_ratio(double e) {
  if (!(e > 0 && e <= 1)) throw std::invalid_argument("linear_damping_ratio: e must be in (0, 1]");
  if (e == 1) return 0.0;
  const double le = std::log(e);
  return -le / std::sqrt(le * le + std::numbers::pi * std::numbers::pi);
}

namespace {
double linear_beta(double k, double m, double e) {
  if (e >= 1) return 0.0;
  const double r = std::numbers::pi / std::log(e);
  return std::sqrt(4 * m * k / (1 + r * r));
}
}  // namespace

double linear_contact_time(double k, double mass_star, double e) {
  if (!(k > 0 && mass_star > 0)) throw std::invalid_argument("linear_contact_time: k, m* > 0");
  const double beta = linear_beta(k, mass_star, e);
  const double g = beta / (2 * mass_star);
  return std::numbers::pi / std::sqrt(k / mass_star - g * g);
}

LinearImpact linear_impact(double k, double m, double e, double v0) {
  if (!(k > 0 && m > 0 && v0 > 0)) throw std::invalid_argument("linear_impact: k, m*, v0 > 0");
  const double beta = linear_beta(k, m, e);
  const double g = beta / (2 * m);
  const double w02 = k / m;
  const double w = std::sqrt(w02 - g * g);
  LinearImpact r{};
  r.contact_time = std::numbers::pi / w;
  r.restitution = std::exp(-g * std::numbers::pi / w);
  const double tm = std::atan2(w, g) / w;
  r.max_overlap = v0 / w * std::exp(-g * tm) * std::sin(w * tm);
  if (w02 > 4 * g * g) {
    const double tf = std::atan2(w * (w02 - 4 * g * g), g * (3 * w02 - 4 * g * g)) / w;
    r.max_force = m * v0 * std::exp(-g * tf) *
                  (2 * g * std::cos(w * tf) + (w02 - 2 * g * g) / w * std::sin(w * tf));
  } else {
    r.max_force = beta * v0;
  }
  return r;
}

double walton_braun_restitution(double k1, double k2) {
  if (!(k1 > 0 && k2 >= k1)) throw std::invalid_argument("walton_braun_restitution: 0 < k1 <= k2");
  return std::sqrt(k1 / k2);
}

double cycle_dissipation(const Law& law, double dm) {
  validate(law);
  if (!(dm >= 0)) throw std::invalid_argument("cycle_dissipation: delta_max must be >= 0");
  if (dm == 0) return 0.0;
  const double n = law.n, chi = chi_of(law);
  const double dpn = lambda_p(law) * std::pow(dm, n);
  const double dp = dpn > 0 ? std::pow(dpn, 1.0 / n) : 0.0;
  const double dmin = delta_min(law, dp);
  const double w_load = law.k1 * std::pow(dm, n + 1) / (n + 1);
  const double w_unload =
      law.k2 * ((std::pow(dm, n + 1) - std::pow(dmin, n + 1)) / (n + 1) - dpn * (dm - dmin)) -
      law.kadh * std::pow(dmin, chi + 1) / (chi + 1);
  return w_load - w_unload;
}

}  // namespace demkit::oracles
