#include "verify/plugin_check.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "demkit/oracles/closed_forms.hpp"

namespace demkit::verify {
namespace {

struct RampOracle {
  std::vector<double> f_t;         // along x, per ramp step
  std::vector<StepResult> normal;  // the normal law at the ramp's overlap, per ramp step
  double scale = 0;
};

RampOracle ramp_oracle(const LawInput& in, LawModel& m, const DrivePath& p) {
  RampOracle r;
  const double d = p.steps.empty() ? 0.0 : p.steps.back().delta;
  const auto& b = in.block.law;
  const auto which =
      b.total_normal_limit ? oracles::FrictionLimit::total_normal : oracles::FrictionLimit::eq13;
  std::optional<oracles::StickSlip> ss;
  const double beta_t = oracles::tangential_damping_coefficient(in.law, b.kt);
  for (std::size_t k = 1; k <= p.ramp_steps; ++k) {
    const auto n = m.step(d, 0.0);
    double f = 0;
    if (d > 0) {
      if (!ss) ss = oracles::stick_slip(in.law, b.kt, b.mu, n.f_hys, d, which);
      f = oracles::stick_slip_force(*ss, b.kt, static_cast<double>(k) * p.ramp_v * p.dt, beta_t,
                                    p.ramp_v);
    }
    r.f_t.push_back(f);
    r.normal.push_back(n);
    r.scale = std::max(r.scale, std::abs(f));
  }
  return r;
}

}  // namespace

std::optional<Mismatch> check_path(const Plugin& plugin, const LawInput& in, const DrivePath& p,
                                   const Tolerance& tol) {
  // the oracle first: the tolerance is scaled to the path's largest force
  LawModel m(in.law);
  std::vector<StepResult> o;
  double scale = 0;
  for (const auto& s : p.steps) {
    o.push_back(m.step(s.delta, s.delta_dot));
    scale = std::max(scale, std::abs(o.back().f_n));
  }
  const bool ramp = p.ramp_steps > 0 && plugin.has_tangential() && in.block.law.kt > 0;
  RampOracle ro;
  if (ramp) ro = ramp_oracle(in, m, p);

  demkit_contact_state st{};
  for (std::size_t i = 0; i < p.steps.size(); ++i) {
    const double f = plugin.normal_force(st, p.steps[i].delta, p.steps[i].delta_dot, p.dt);
    if (!(std::abs(f - o[i].f_n) <= tol.bound(o[i].f_n, scale)))  // NaN fails too
      return Mismatch{i,         false,    p.steps[i].delta,           p.steps[i].delta_dot,
                      f,         o[i].f_n, tol.bound(o[i].f_n, scale), o[i],
                      st.delta_p};
  }
  if (!ramp) return std::nullopt;
  const double d = p.steps.empty() ? 0.0 : p.steps.back().delta;
  const double normal[3] = {0, 0, 1}, v[3] = {p.ramp_v, 0, 0};
  for (std::size_t k = 0; k < p.ramp_steps; ++k) {
    plugin.normal_force(st, d, 0.0, p.dt);
    double ft[3] = {0, 0, 0};
    const bool ok = plugin.tangential_force(st, normal, v, p.dt, ft);
    const double bound = tol.bound(ro.f_t[k], ro.scale);
    const bool off_axis = std::abs(ft[1]) > bound || std::abs(ft[2]) > bound;
    if (!ok || off_axis || !(std::abs(ft[0] - ro.f_t[k]) <= bound)) {
      return Mismatch{p.steps.size() + k, true,      d, 0.0, ft[0], ro.f_t[k], bound,
                      ro.normal[k],       st.delta_p};
    }
  }
  return std::nullopt;
}

Trace plugin_trace(const Plugin& plugin, const DrivePath& p, const std::string& source) {
  Trace tr;
  tr.source = source;
  demkit_contact_state st{};
  for (std::size_t i = 0; i < p.steps.size(); ++i) {
    tr.t.push_back(i < p.t.size() ? p.t[i] : static_cast<double>(i + 1) * p.dt);
    tr.delta.push_back(p.steps[i].delta);
    tr.delta_dot.push_back(p.steps[i].delta_dot);
    tr.f_n.push_back(plugin.normal_force(st, p.steps[i].delta, p.steps[i].delta_dot, p.dt));
    tr.delta_p.push_back(st.delta_p);
    tr.line.push_back(i < p.line.size() ? p.line[i] : static_cast<int>(i) + 2);
  }
  return tr;
}

}  // namespace demkit::verify
