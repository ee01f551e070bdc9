#include "verify/plugin_check.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "demkit/oracles/closed_forms.hpp"
#include "input/oracle_law.hpp"

namespace demkit::verify {
namespace {

struct PathOracle {
  std::vector<StepResult> normal;  // every step: the normal steps, then the ramp's
  std::vector<double> f_t;         // along x, per ramp step
  double limit = 0;                // the Coulomb limit on the ramp (N)
  ForceLevel level;
};

PathOracle oracle_along(const LawInput& in, const DrivePath& p, bool ramp) {
  PathOracle o;
  o.level = ForceLevel(in.law.f0);
  LawModel m(in.law);
  auto add = [&](const StepResult& r) {
    o.normal.push_back(r);
    o.level.add_normal(r.f_n, r.f_hys, r.f_nd);
  };
  for (const auto& s : p.steps)
    add(m.step(s.delta, s.delta_dot));
  if (!ramp) return o;
  const double d = p.steps.empty() ? 0.0 : p.steps.back().delta;
  const auto& b = in.block.law;
  const auto which = input::to_oracle_friction_limit(b);
  std::optional<oracles::StickSlip> ss;
  const double beta_t = oracles::tangential_damping_coefficient(in.law, b.kt);
  double max_f_t = 0;
  for (std::size_t k = 1; k <= p.ramp_steps; ++k) {
    add(m.step(d, 0.0));
    double f = 0;
    if (d > 0) {
      if (!ss) ss = oracles::stick_slip(in.law, b.kt, b.mu, o.normal.back().f_hys, d, which);
      f = oracles::stick_slip_force(*ss, b.kt, static_cast<double>(k) * p.ramp_v * p.dt, beta_t,
                                    p.ramp_v);
    }
    o.f_t.push_back(f);
    max_f_t = std::max(max_f_t, std::abs(f));
  }
  o.limit = ss ? ss->limit : 0.0;
  const double kadh_term = d > 0 ? in.law.kadh * std::pow(d, oracles::chi_of(in.law)) : 0.0;
  o.level.set_tangential(b.mu, kadh_term, max_f_t);
  return o;
}

}  // namespace

bool drives_ramps(const Plugin& plugin, const LawInput& in) {
  return plugin.has_tangential() && in.block.law.kt > 0;
}

std::optional<Mismatch> check_path(const Plugin& plugin, const LawInput& in, const DrivePath& p,
                                   const Tolerance& tol) {
  // the oracle first: the tolerance is scaled by the path's force levels
  const bool ramp = p.ramp_steps > 0 && drives_ramps(plugin, in);
  const PathOracle o = oracle_along(in, p, ramp);
  const double F = o.level.normal, T = o.level.tangential;
  demkit_contact_state st{};
  auto mismatch = [&](std::size_t i, bool tangential, double delta, double delta_dot, double f,
                      double f_oracle, double bound) {
    Mismatch m;
    m.step = i;
    m.tangential = tangential;
    m.on_ramp = i >= p.steps.size();
    m.delta = delta;
    m.delta_dot = delta_dot;
    m.f_plugin = f;
    m.f_oracle = f_oracle;
    m.bound = bound;
    m.level = o.level;
    m.limit_oracle = o.limit;
    m.oracle = o.normal[i];
    m.delta_p_plugin = st.delta_p;
    return m;
  };
  auto normal_ok = [&](std::size_t i, double f) {
    return std::abs(f - o.normal[i].f_n) <= tol.bound(o.normal[i].f_n, F);  // NaN fails too
  };
  for (std::size_t i = 0; i < p.steps.size(); ++i) {
    const auto& s = p.steps[i];
    const double f = plugin.normal_force(st, s.delta, s.delta_dot, p.dt);
    if (!normal_ok(i, f))
      return mismatch(i, false, s.delta, s.delta_dot, f, o.normal[i].f_n,
                      tol.bound(o.normal[i].f_n, F));
  }
  if (!ramp) return std::nullopt;
  const double d = p.steps.empty() ? 0.0 : p.steps.back().delta;
  const double normal[3] = {0, 0, 1}, v[3] = {p.ramp_v, 0, 0};
  for (std::size_t k = 0; k < p.ramp_steps; ++k) {
    const std::size_t i = p.steps.size() + k;
    // the normal force of the ramp step first: a wrong f_n is named as such, not through f_t
    const double fn = plugin.normal_force(st, d, 0.0, p.dt);
    if (!normal_ok(i, fn))
      return mismatch(i, false, d, 0.0, fn, o.normal[i].f_n, tol.bound(o.normal[i].f_n, F));
    double ft[3] = {0, 0, 0};
    const bool ok = plugin.tangential_force(st, normal, v, p.dt, ft);
    const double bound = tol.bound(o.f_t[k], T);
    const bool off_axis = std::abs(ft[1]) > bound || std::abs(ft[2]) > bound;
    if (!ok || off_axis || !(std::abs(ft[0] - o.f_t[k]) <= bound))
      return mismatch(i, true, d, 0.0, ft[0], o.f_t[k], bound);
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
