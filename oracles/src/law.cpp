// demkit oracles — EEPA law helpers (SPEC §1).
//
// Derivation notes
// ----------------
// * Damping (eq. 6, 7): beta_n = sqrt(4 m* k1 / (1 + (pi/ln e)^2)). Writing L = -ln e > 0,
//   4 m k1 / (1 + pi^2/L^2) = (2 sqrt(m k1) L/sqrt(L^2 + pi^2))^2 = (2 zeta sqrt(m k1))^2, i.e.
//   beta_n is the dashpot of damping ratio zeta = L/sqrt(L^2+pi^2) on the k1 spring, and for the
//   linear spring–dashpot m x'' + beta x' + k1 x = 0 the half period pi/omega_d ends with
//   |x'| = v0 exp(-zeta pi/sqrt(1-zeta^2)) = v0 e. For e = 1 the formula's limit is 0.
// * Meeting point of a k2 line with the adhesive branch: h(d) = k2 (d^n - dp^n) + kadh d^chi is
//   strictly increasing on d > 0 (both terms increase), h(0+) = -k2 dp^n < 0 and
//   h(dp) = kadh dp^chi >= 0, so there is exactly one root in (0, dp]. For chi = n it is
//   d^n (k2 + kadh) = k2 dp^n, i.e. delta_min^n = dp^n k2/(k2 + kadh) (SPEC §1).
#include "demkit/oracles/law.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "detail/roots.hpp"

namespace demkit::oracles {

const char* branch_name(Branch b) noexcept {
  constexpr std::array<const char*, 4> names{"free", "load", "unload", "adhesive"};
  static_assert(names.size() == static_cast<std::size_t>(Branch::adhesive) + 1);
  const auto i = static_cast<std::size_t>(b);
  return i < names.size() ? names[i] : "?";
}

double chi_of(const Law& law) noexcept {
  return std::isnan(law.chi) ? law.n : law.chi;
}

double lambda_p(const Law& law) noexcept {
  return 1.0 - law.k1 / law.k2;
}

bool clamp_active(const Law& law) noexcept {
  return law.limit_force && law.f0 == 0.0 && law.kadh == 0.0;
}

void validate(const Law& law, bool need_mass) {
  auto bad = [](const std::string& what) {
    throw std::invalid_argument("demkit::oracles::Law: " + what);
  };
  const double chi = chi_of(law);
  if (!std::isfinite(law.k1) || !(law.k1 > 0)) bad("k1 must be > 0");
  if (!std::isfinite(law.k2) || !(law.k2 >= law.k1)) bad("k2 must be >= k1");
  if (!std::isfinite(law.f0) || !(law.f0 <= 0)) bad("f0 must be <= 0");
  if (!std::isfinite(law.kadh) || !(law.kadh >= 0)) bad("kadh must be >= 0");
  if (!std::isfinite(law.n) || !(law.n > 0)) bad("n must be > 0");
  if (!std::isfinite(chi) || !(chi > 0)) bad("chi must be > 0");
  if (!std::isfinite(law.e) || !(law.e > 0 && law.e <= 1)) bad("e must be in (0, 1]");
  if (need_mass && (!std::isfinite(law.mass_star) || !(law.mass_star > 0)))
    bad("mass_star must be > 0");
}

double damping_coefficient(const Law& law) {
  if (law.e >= 1.0) return 0.0;
  const double r = std::numbers::pi / std::log(law.e);
  return std::sqrt(4.0 * law.mass_star * law.k1 / (1.0 + r * r));
}

double branch_force(const Law& law, Branch b, double delta, double delta_p) {
  const double chi = chi_of(law);
  switch (b) {
  case Branch::free:
    return 0.0;
  case Branch::load:
    return law.f0 + law.k1 * std::pow(delta, law.n);
  case Branch::unload:
    return law.f0 + law.k2 * (std::pow(delta, law.n) - std::pow(delta_p, law.n));
  case Branch::adhesive:
    return law.f0 - law.kadh * std::pow(delta, chi);
  }
  return 0.0;
}

double delta_min(const Law& law, double delta_p) {
  if (!(delta_p > 0)) return 0.0;
  if (law.kadh == 0.0) return delta_p;
  const double chi = chi_of(law);
  if (chi == law.n) return delta_p * std::pow(law.k2 / (law.k2 + law.kadh), 1.0 / law.n);
  const double dpn = std::pow(delta_p, law.n);
  auto h = [&](double d) {
    return law.k2 * (std::pow(d, law.n) - dpn) + law.kadh * std::pow(d, chi);
  };
  return detail::brent_root(h, 0.0, delta_p, h(0.0), h(delta_p));
}

}  // namespace demkit::oracles
