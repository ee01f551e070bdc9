#include "verify/collision_check.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "demkit/oracles/capture.hpp"
#include "verify/format.hpp"

namespace demkit::verify {

double step_rate(const oracles::Law& law, const oracles::CollisionResult& o, double v0) {
  const double d = o.max_overlap > 0 ? o.max_overlap : 0.0;
  const double chi = oracles::chi_of(law);
  const double k2_eff = law.n == 1.0 ? law.k2 : law.n * law.k2 * std::pow(d, law.n - 1);
  const double ka_eff =
      law.kadh == 0 ? 0.0 : (chi == 1.0 ? law.kadh : chi * law.kadh * std::pow(d, chi - 1));
  const double k_eff = std::max(k2_eff, ka_eff);
  return std::sqrt(k_eff / law.mass_star) + oracles::damping_coefficient(law) / law.mass_star +
         std::abs(law.f0) / (law.mass_star * v0);
}

namespace {

QuantityCheck relative_check(std::string name, std::string unit, double claimed, double oracle,
                             double rel) {
  QuantityCheck q{std::move(name), std::move(unit), claimed, oracle, rel * std::abs(oracle), false};
  q.pass = std::abs(claimed - oracle) <= q.tol;
  return q;
}

}  // namespace

CollisionVerdict judge_collision(const oracles::Law& law, const CollisionClaim& c,
                                 const CollisionTolerance& tol) {
  CollisionVerdict v;
  v.oracle = oracles::collide(law, c.v0);
  v.claimed_stuck = c.restitution == 0;
  v.rate = step_rate(law, v.oracle, c.v0);
  v.theta = c.dt ? v.rate * *c.dt : 0.0;
  if (c.dt && v.rate * *c.dt > 0.3)
    v.notes.push_back("Omega dt = " + fmt(v.theta, 3) +
                      " > 0.3: the step is too coarse for the dt term of the tolerance to be "
                      "meaningful (the study covers Omega dt <= 0.3)");
  if (!c.dt)
    v.notes.push_back("no --dt: compared as an exact (converged or event-driven) result; give "
                      "--dt for a time-stepped code");
  const double e_oracle = v.oracle.stuck ? 0.0 : v.oracle.restitution;
  QuantityCheck e{
      "restitution", "", c.restitution, e_oracle, tol.rtol * e_oracle + tol.c_e * v.theta, false};
  e.pass = std::abs(c.restitution - e_oracle) <= e.tol;
  if (!e.pass && v.claimed_stuck != v.oracle.stuck && c.dt) {
    // Near the capture velocity the outcome itself flips within one step's error of the impact.
    try {
      const double vc = oracles::capture_velocity(law);
      if (std::abs(c.v0 - vc) <= tol.c_e * v.theta * c.v0) {
        e.pass = true;
        v.notes.push_back("v0 is within C_e Omega dt of the capture velocity " + fmt(vc) +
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
                                        tol.rtol + tol.c_tc * v.theta / std::min(1.0, e_oracle)));
    if (c.max_overlap)
      v.checks.push_back(relative_check("max_overlap", "m", *c.max_overlap, v.oracle.max_overlap,
                                        tol.rtol + tol.c_d * v.theta));
  }
  v.pass =
      std::all_of(v.checks.begin(), v.checks.end(), [](const QuantityCheck& q) { return q.pass; });
  return v;
}

}  // namespace demkit::verify
