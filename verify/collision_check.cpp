#include "verify/collision_check.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "demkit/oracles/capture.hpp"
#include "verify/format.hpp"

namespace demkit::verify {

namespace {

double stiffness_rate(const oracles::Law& law, const oracles::CollisionResult& o) {
  const double d = o.max_overlap > 0 ? o.max_overlap : 0.0;
  const double chi = oracles::chi_of(law);
  const double k2_eff = law.n == 1.0 ? law.k2 : law.n * law.k2 * std::pow(d, law.n - 1);
  const double ka_eff =
      law.kadh == 0 ? 0.0 : (chi == 1.0 ? law.kadh : chi * law.kadh * std::pow(d, chi - 1));
  return std::sqrt(std::max(k2_eff, ka_eff) / law.mass_star);
}

QuantityCheck relative_check(std::string name, std::string unit, double claimed, double oracle,
                             double rel) {
  QuantityCheck q{std::move(name), std::move(unit), claimed, oracle, rel * std::abs(oracle), false};
  q.pass = std::abs(claimed - oracle) <= q.tol;
  return q;
}

}  // namespace

oracles::CollisionResult judged_collision(const oracles::Law& law, double v0) {
  oracles::CollisionOptions opt;
  opt.want_trajectory = true;
  // s_e is the largest sampled rebound speed: 2000 samples over the contact put it within
  // ~1e-3 of the peak for the studied laws (the speed peaks where f_n = 0, a smooth maximum, or
  // at a kink where the sampled value is off by at most |f'| / 2000 of the contact)
  opt.samples = 2000;
  return oracles::collide(law, v0, opt);
}

double step_rate(const oracles::Law& law, const oracles::CollisionResult& o, double v0) {
  return stiffness_rate(law, o) + oracles::damping_coefficient(law) / law.mass_star +
         std::abs(law.f0) / (law.mass_star * v0);
}

StepScales step_scales(const oracles::Law& law, const oracles::CollisionResult& o, double v0) {
  StepScales s;
  s.omega_k = stiffness_rate(law, o);
  s.rate_damping = oracles::damping_coefficient(law) / law.mass_star;
  s.rate_pull_off = std::abs(law.f0) / (law.mass_star * v0);
  s.omega = s.omega_k + s.rate_damping + s.rate_pull_off;
  const double e_o = o.stuck ? 0.0 : o.restitution;
  double peak = e_o * v0;
  for (const auto& p : o.trajectory)
    peak = std::max(peak, -p[1]);
  s.e_scale = peak / v0;
  if (!o.stuck && e_o > 0) {
    const double f_exit = oracles::clamp_active(law)
                              ? 0.0
                              : std::abs(law.f0) + s.rate_damping * law.mass_star * e_o * v0;
    if (f_exit > 0)
      s.exit_drift = std::min(1.0, law.mass_star * e_o * v0 / (o.contact_time * f_exit));
  }
  return s;
}

StepThetas step_thetas(const StepScales& s, const oracles::CollisionResult& o, double dt) {
  StepThetas t;
  const double wk2 = (s.omega_k * dt) * (s.omega_k * dt);
  const double amplify = o.stuck || o.restitution <= 0 ? 1.0 : s.e_scale / o.restitution;
  t.e = s.e_scale * (s.rate_damping * dt + amplify * wk2) + s.rate_pull_off * dt;
  t.d = (s.rate_damping + s.rate_pull_off) * dt + wk2;
  if (!o.stuck && o.restitution > 0)
    t.tc = dt / o.contact_time + t.e / o.restitution * s.exit_drift;
  return t;
}

CollisionVerdict judge_collision(const oracles::Law& law, const CollisionClaim& c,
                                 const CollisionTolerance& tol) {
  CollisionVerdict v;
  v.oracle = judged_collision(law, c.v0);
  v.claimed_stuck = c.restitution == 0;
  v.scales = step_scales(law, v.oracle, c.v0);
  v.rate = v.scales.omega;
  v.theta = c.dt ? v.rate * *c.dt : 0.0;
  if (c.dt) v.thetas = step_thetas(v.scales, v.oracle, *c.dt);
  if (c.dt && v.theta > 0.3)
    v.notes.push_back("Omega dt = " + fmt(v.theta, 3) +
                      " > 0.3: the step is too coarse for the dt terms of the tolerance to be "
                      "meaningful (the study covers Omega dt <= 0.3)");
  if (!c.dt)
    v.notes.push_back("no --dt: compared as an exact (converged or event-driven) result; give "
                      "--dt for a time-stepped code");
  const double e_oracle = v.oracle.stuck ? 0.0 : v.oracle.restitution;
  QuantityCheck e{
      "restitution", "", c.restitution, e_oracle, tol.rtol * e_oracle + tol.c_e * v.thetas.e,
      false};
  e.pass = std::abs(c.restitution - e_oracle) <= e.tol;
  if (!e.pass && v.claimed_stuck != v.oracle.stuck && c.dt) {
    // Near the capture velocity the outcome itself flips within one step's error of the impact.
    try {
      const double vc = oracles::capture_velocity(law);
      if (std::abs(c.v0 - vc) <= tol.c_capture * v.theta * c.v0) {
        e.pass = true;
        v.notes.push_back("v0 is within C_capture Omega dt v0 of the capture velocity " + fmt(vc) +
                          " m/s: stuck or not is decided by the step there");
      }
    } catch (const std::domain_error&) {
    }
  }
  v.checks.push_back(e);
  if (v.oracle.stuck || v.claimed_stuck) {
    if (c.contact_time || c.max_overlap)
      v.notes.push_back("contact time and max overlap are not compared for a captured pair");
  } else {
    if (c.contact_time)
      v.checks.push_back(relative_check("contact_time", "s", *c.contact_time, v.oracle.contact_time,
                                        tol.rtol + tol.c_tc * v.thetas.tc));
    if (c.max_overlap)
      v.checks.push_back(relative_check("max_overlap", "m", *c.max_overlap, v.oracle.max_overlap,
                                        tol.rtol + tol.c_d * v.thetas.d));
  }
  v.pass =
      std::all_of(v.checks.begin(), v.checks.end(), [](const QuantityCheck& q) { return q.pass; });
  return v;
}

}  // namespace demkit::verify
