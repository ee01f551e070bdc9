#include "verify/report_collision.hpp"

#include <algorithm>
#include <cmath>

#include "verify/format.hpp"

namespace demkit::verify {

std::string collision_verdict_text(const oracles::Law& law, const CollisionClaim& c,
                                   const CollisionTolerance& tol, const CollisionVerdict& v) {
  std::string s = std::string("demkit verify collision: ") + (v.pass ? "PASS" : "FAIL") + "\n";
  s += "  law        " + law_summary(law) + "\n";
  s += "  impact     v0 = " + fmt(c.v0) + " m/s" + (c.dt ? ", dt = " + fmt(*c.dt) + " s" : "") +
       "\n";
  s += "  oracle     " +
       std::string(v.oracle.stuck ? "stuck (captured)"
                                  : "restitution " + fmt(v.oracle.restitution, 9) +
                                        ", contact time " + fmt(v.oracle.contact_time, 9) +
                                        " s, max overlap " + fmt(v.oracle.max_overlap, 9) + " m") +
       "\n";
  s += "  tolerance  rtol " + fmt(tol.rtol, 3) +
       (c.dt ? " + C theta: theta_e " + fmt(v.thetas.e, 3) + ", theta_tc " + fmt(v.thetas.tc, 3) +
                   ", theta_d " + fmt(v.thetas.d, 3) + " (C_e " + fmt(tol.c_e, 3) + ", C_tc " +
                   fmt(tol.c_tc, 3) + ", C_d " + fmt(tol.c_d, 3) + ")"
             : std::string(" (no dt term)")) +
       "\n";
  s += "  step rates sqrt(k_eff/m*) " + fmt(v.scales.omega_k, 4) + ", beta_n/m* " +
       fmt(v.scales.rate_damping, 4) + ", |f0|/(m* v0) " + fmt(v.scales.rate_pull_off, 4) +
       " 1/s; Omega = " + fmt(v.rate, 4) + " 1/s, Omega dt = " + fmt(v.theta, 4) +
       "; rebound scale s_e = " + fmt(v.scales.e_scale, 4) + "\n";
  for (const auto& q : v.checks)
    s += "  " + q.name + std::string(14 - std::min<std::size_t>(q.name.size(), 13), ' ') +
         (q.pass ? "ok    " : "FAIL  ") + "claimed " + fmt(q.claimed, 9) + ", oracle " +
         fmt(q.oracle, 9) + ", |diff| " + fmt(std::abs(q.claimed - q.oracle), 3) +
         (q.pass ? " <= " : " > ") + fmt(q.tol, 3) + (q.unit.empty() ? "" : " " + q.unit) + "\n";
  for (const auto& n : v.notes)
    s += "  note: " + n + "\n";
  return s;
}

nlohmann::json collision_verdict_json(const oracles::Law& law, const CollisionClaim& c,
                                      const CollisionTolerance& tol, const CollisionVerdict& v) {
  nlohmann::json j;
  j["verdict"] = v.pass ? "pass" : "fail";
  j["law"] = law_json(law);
  j["v0"] = c.v0;
  j["dt"] = c.dt ? nlohmann::json(*c.dt) : nlohmann::json(nullptr);
  j["oracle"] = {{"stuck", v.oracle.stuck},
                 {"restitution", number(v.oracle.stuck ? NAN : v.oracle.restitution)},
                 {"contact_time", number(v.oracle.stuck ? NAN : v.oracle.contact_time)},
                 {"max_overlap", number(v.oracle.max_overlap)}};
  j["tolerance"] = {{"rtol", tol.rtol},
                    {"c_e", tol.c_e},
                    {"c_tc", tol.c_tc},
                    {"c_d", tol.c_d},
                    {"c_capture", tol.c_capture},
                    {"theta_e", v.thetas.e},
                    {"theta_tc", v.thetas.tc},
                    {"theta_d", v.thetas.d},
                    {"omega", v.rate},
                    {"omega_dt", v.theta},
                    {"omega_k", v.scales.omega_k},
                    {"rate_damping", v.scales.rate_damping},
                    {"rate_pull_off", v.scales.rate_pull_off},
                    {"e_scale", v.scales.e_scale},
                    {"exit_drift", v.scales.exit_drift}};
  nlohmann::json checks = nlohmann::json::array();
  for (const auto& q : v.checks)
    checks.push_back({{"quantity", q.name},
                      {"claimed", q.claimed},
                      {"oracle", q.oracle},
                      {"tolerance", q.tol},
                      {"pass", q.pass}});
  j["checks"] = checks;
  j["notes"] = v.notes;
  return j;
}

}  // namespace demkit::verify
