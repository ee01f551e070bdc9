// demkit oracles — tangential stick–slip and rolling spin-down closed forms (SPEC §2, §3).
//
// Derivations
// -----------
// Stick–slip under a constant normal overlap: delta' = 0, so f_n = f_hys and the Coulomb limit is
// constant, eq13: f_ct = mu |f_hys + kadh delta^chi - f0| (on the virgin branch
// mu (k1 delta^n + kadh delta^chi), on the adhesive branch exactly 0), total-normal: mu |f_n|,
// positive-normal: mu f_n where f_n > 0, else 0. The incremental spring f_ts <- f_ts - kt ds
// integrates, for a monotonic displacement s from a relaxed spring, to f_ts = -kt s; it sticks
// while kt |s| <= f_ct (slip onset s* = f_ct/kt) and slides with |f_t| = f_ct afterwards (SPEC §2:
// no dashpot while sliding). While sticking at a constant tangential velocity v_t the dashpot adds
// -beta_t v_t, beta_t from eq. 11, 12.
//
// Rolling spin-down (eq. 14): I w' = -mu_r |f_hys| R sign(w) with the torque constant while the
// body spins, so w(t) = w0 - sign(w0) tau t / I until t_rest = I |w0|/tau, after which the torque
// is 0 (w = 0, SPEC §3: the torque may not reverse the spin). Angle turned: w0 t_rest/2.
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "demkit/oracles/closed_forms.hpp"

namespace demkit::oracles {

const char* friction_limit_name(FrictionLimit f) noexcept {
  switch (f) {
  case FrictionLimit::eq13:
    return "eq13";
  case FrictionLimit::total_normal:
    return "total-normal";
  case FrictionLimit::positive_normal:
    return "positive-normal";
  }
  return "?";
}

double friction_limit(const Law& law, double mu, double f_hys, double delta, double f_n,
                      FrictionLimit which) {
  if (which == FrictionLimit::total_normal) return mu * std::abs(f_n);
  if (which == FrictionLimit::positive_normal) return f_n > 0 ? mu * f_n : 0.0;
  const double dc = delta > 0 ? std::pow(delta, chi_of(law)) : 0.0;
  return mu * std::abs(f_hys + law.kadh * dc - law.f0);
}

StickSlip stick_slip(const Law& law, double kt, double mu, double f_hys, double delta,
                     FrictionLimit which) {
  if (!(kt > 0)) throw std::invalid_argument("stick_slip: kt must be > 0");
  StickSlip s{};
  s.limit = friction_limit(law, mu, f_hys, delta, f_hys, which);
  s.slip_onset = s.limit / kt;
  s.sliding_force = s.limit;
  return s;
}

double stick_slip_force(const StickSlip& ss, double kt, double s, double beta_t, double v_t) {
  if (kt * std::abs(s) <= ss.limit) return -(kt * s + beta_t * v_t);
  return -ss.limit * (s > 0 ? 1.0 : -1.0);
}

double tangential_damping_coefficient(const Law& law, double kt) {
  if (law.e >= 1) return 0.0;
  const double r = std::numbers::pi / std::log(law.e);
  return std::sqrt(4 * law.mass_star * kt / (1 + r * r));
}

RollingSpinDown rolling_spin_down(double mu_r, double f_hys, double R, double I, double w0) {
  if (!(I > 0)) throw std::invalid_argument("rolling_spin_down: I must be > 0");
  RollingSpinDown r{};
  r.torque = mu_r * std::abs(f_hys) * R;
  r.inertia = I;
  r.w0 = w0;
  if (w0 == 0)
    r.time_to_rest = 0;
  else if (r.torque > 0)
    r.time_to_rest = I * std::abs(w0) / r.torque;
  else
    r.time_to_rest = std::numeric_limits<double>::infinity();
  r.angle_to_rest =
      std::isinf(r.time_to_rest) ? std::copysign(r.time_to_rest, w0) : 0.5 * w0 * r.time_to_rest;
  return r;
}

double RollingSpinDown::spin(double t) const {
  if (t >= time_to_rest) return 0.0;
  return w0 - std::copysign(torque * t / inertia, w0);
}

}  // namespace demkit::oracles
