#include "verify/model.hpp"

#include <algorithm>
#include <cmath>

namespace demkit::verify {
namespace {

double delta_p_of(double p_pow_n, double n) {
  return p_pow_n > 0 ? std::pow(p_pow_n, 1.0 / n) : 0.0;
}

// What a faulty code uses instead of the given parameters.
oracles::Law apply_parameter_faults(oracles::Law l, FaultSet f) {
  if (has(f, Fault::k2_as_ratio)) l.k2 = l.k1 * l.k2;
  if (has(f, Fault::kadh_as_ratio)) l.kadh = l.k1 * l.kadh;
  if (has(f, Fault::unload_on_k1)) l.k2 = l.k1;
  if (has(f, Fault::f0_sign)) l.f0 = -l.f0;
  if (has(f, Fault::f0_missing)) l.f0 = 0;
  if (has(f, Fault::kadh_missing)) l.kadh = 0;
  if (has(f, Fault::chi_ignored)) l.chi = l.n;
  if (has(f, Fault::exponent_ignored)) l.n = l.chi = 1;
  return l;
}

double faulty_beta(const oracles::Law& law, FaultSet f) {
  oracles::Law l = law;
  if (has(f, Fault::damping_k2)) l.k1 = law.k2;
  if (has(f, Fault::damping_body_mass)) l.mass_star = 2 * law.mass_star;
  double b = oracles::damping_coefficient(l);
  if (has(f, Fault::damping_sign)) b = -b;
  if (has(f, Fault::damping_missing)) b = 0;
  return b;
}

bool faulty_clamp(const oracles::Law& l, FaultSet f) {
  bool c = oracles::clamp_active(l);
  if (has(f, Fault::limit_force_ignores_kadh)) c = l.limit_force && l.f0 == 0.0;
  if (has(f, Fault::limit_force_default_on)) c = c || (l.f0 == 0.0 && l.kadh == 0.0);
  if (has(f, Fault::limit_force_missing)) c = false;
  if (has(f, Fault::force_clamped_nonnegative)) c = true;
  return c;
}

}  // namespace

LawModel::LawModel(const oracles::Law& law, FaultSet faults)
    : law_(law), used_(apply_parameter_faults(law, faults)), faults_(faults),
      beta_(faulty_beta(law, faults)), clamp_(faulty_clamp(law, faults)) {}

StepResult LawModel::step(double delta, double delta_dot) {
  StepResult r;
  const oracles::PathState before = state_;
  r.delta_p_before = delta_p_of(before.delta_p_pow_n, used_.n);
  if (!(delta > 0)) {
    if (!has(faults_, Fault::no_history_reset)) state_ = {};
    r.delta_p = delta_p_of(state_.delta_p_pow_n, used_.n);
    return r;
  }
  const auto p = oracles::path_step(used_, state_, delta);
  const bool plastic = used_.k2 > used_.k1;
  if (p.branch == oracles::Branch::adhesive) {
    if (has(faults_, Fault::adhesive_no_update)) {
      state_ = before;
    } else if (has(faults_, Fault::adhesive_update_linear) && plastic) {
      const double dmax = (used_.k2 + used_.kadh) / (used_.k2 - used_.k1) * delta;
      state_.delta_p_pow_n = oracles::lambda_p(used_) * std::pow(dmax, used_.n);
    }
  } else if (p.branch == oracles::Branch::load && has(faults_, Fault::virgin_update_linear)) {
    state_.delta_p_pow_n = std::pow(oracles::lambda_p(used_) * delta, used_.n);
  }
  r.f_hys = p.f_hys;
  r.f_nd = beta_ * delta_dot;
  r.f_n = r.f_hys + r.f_nd;
  if (clamp_) r.f_n = std::max(r.f_n, 0.0);
  r.branch = p.branch;
  r.delta_p = delta_p_of(state_.delta_p_pow_n, used_.n);
  return r;
}

}  // namespace demkit::verify
