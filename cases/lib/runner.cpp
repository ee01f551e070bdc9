#include "cases/lib/runner.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "demkit/oracles/capture.hpp"
#include "demkit/oracles/closed_forms.hpp"
#include "demkit/oracles/collision.hpp"
#include "demkit/oracles/path.hpp"
#include "input/oracle_law.hpp"
#include "reference/contact/eepa.hpp"
#include "reference/scene/law_params.hpp"
#include "reference/single/two_body.hpp"

namespace demkit::cases {
namespace {

using nlohmann::json;

// Peak-overlap estimate on the k1 curve without damping or adhesion: 1/2 m v^2 = k1 d^(n+1)/(n+1).
double energy_overlap(const input::LawBlock& l, double m, double v0) {
  return std::pow((l.n + 1) * m * v0 * v0 / (2 * l.k1), 1.0 / (l.n + 1));
}

double eepa_time_scale(const input::LawBlock& l, double m, double v0) {
  const double k2_eff =
      l.n == 1.0 ? l.k2 : l.n * l.k2 * std::pow(energy_overlap(l, m, v0), l.n - 1);
  return std::sqrt(m / k2_eff);
}

void add_collision_quantities(CaseResult& r, const ref::CollisionOutcome& ref_out,
                              const oracles::CollisionResult& orc) {
  r.quantities.push_back({"stuck", ref_out.stuck, orc.stuck});
  if (!orc.stuck && !ref_out.stuck) {
    r.quantities.push_back({"restitution", ref_out.restitution, orc.restitution});
    r.quantities.push_back({"contact_time", ref_out.contact_time, orc.contact_time});
  }
  if (std::isfinite(orc.max_overlap))
    r.quantities.push_back({"max_overlap", ref_out.max_overlap, orc.max_overlap});
  if (std::isfinite(orc.max_force))
    r.quantities.push_back({"max_force", ref_out.max_force, orc.max_force});
}

void loops(CaseResult& r, const ref::CollisionOutcome& ref_out,
           const oracles::CollisionResult& orc) {
  for (const auto& s : ref_out.trace)
    r.reference_loop.push_back({s.delta, s.f_n});
  for (const auto& s : orc.trajectory)
    r.oracle_loop.push_back({s[0], s[2]});
}

CaseResult run(const Case& c, const CollisionSpec& s, const RunOptions& opt) {
  CaseResult r;
  const auto law = input::to_oracle_law(s.body.law, s.body.mass_star);
  const double v0 = s.v0 ? *s.v0 : *s.v0_capture_factor * oracles::capture_velocity(law);
  oracles::CollisionOptions oo;
  oo.want_trajectory = opt.want_loops;
  const auto orc = oracles::collide(law, v0, oo);
  r.time_scale = eepa_time_scale(s.body.law, s.body.mass_star, v0);
  r.dt = opt.dt_factor.value_or(s.dt_factor) * r.time_scale;
  ref::CollisionSetup cs;
  cs.mass_star = s.body.mass_star;
  cs.v0 = v0;
  cs.dt = r.dt;
  cs.want_trace = opt.want_loops;
  const auto out =
      ref::collide_eepa(ref::make_eepa_coeffs(ref::scene::eepa_params(s.body.law)), cs);
  r.quantities.push_back({"v0", v0, v0});
  add_collision_quantities(r, out, orc);
  if (opt.want_loops) loops(r, out, orc);
  (void)c;
  return r;
}

CaseResult run(const Case&, const CaptureSpec& s, const RunOptions& opt) {
  CaseResult r;
  const auto law = input::to_oracle_law(s.body.law, s.body.mass_star);
  const double vc = oracles::capture_velocity(law);
  r.time_scale = std::sqrt(s.body.mass_star / s.body.law.k2);
  r.dt = opt.dt_factor.value_or(s.dt_factor) * r.time_scale;
  const double vr = ref::capture_velocity_eepa(
      ref::make_eepa_coeffs(ref::scene::eepa_params(s.body.law)), s.body.mass_star, r.dt, 1e-10);
  r.quantities.push_back({"capture_velocity", vr, vc});
  if (const auto cf = oracles::capture_velocity_closed_form(law))
    r.quantities.push_back({"capture_velocity_closed_form", vr, *cf});
  return r;
}

CaseResult run(const Case&, const PathSpec& s, const RunOptions& opt) {
  CaseResult r;
  std::vector<double> path;
  std::vector<std::size_t> ends;
  path.push_back(s.waypoints[0]);
  for (std::size_t k = 1; k < s.waypoints.size(); ++k) {
    for (int i = 1; i <= s.steps_per_segment; ++i)
      path.push_back(s.waypoints[k - 1] +
                     (s.waypoints[k] - s.waypoints[k - 1]) * i / s.steps_per_segment);
    ends.push_back(path.size() - 1);
  }
  const auto orc = oracles::path_oracle(input::to_oracle_law(s.body.law, s.body.mass_star), path);
  const auto c = ref::make_eepa_coeffs(ref::scene::eepa_params(s.body.law));
  ref::NormalState st;
  double max_err = 0, fscale = 0;
  std::string ref_seq, orc_seq;
  ref::Branch last_ref = ref::Branch::free;
  oracles::Branch last_orc = oracles::Branch::free;
  std::size_t mismatches = 0;
  std::vector<double> ref_f(path.size()), ref_dp(path.size());
  for (std::size_t i = 0; i < path.size(); ++i) {
    const auto f = ref::eepa_normal(c, 0.0, st, path[i], 0.0);
    ref_f[i] = f.f_hys;
    ref_dp[i] = ref::delta_p_of(st, c.n);
    max_err = std::max(max_err, std::abs(f.f_hys - orc[i].f_hys));
    fscale = std::max(fscale, std::abs(orc[i].f_hys));
    if (std::string(ref::branch_name(f.branch)) != oracles::branch_name(orc[i].branch))
      ++mismatches;
    if (i == 0 || f.branch != last_ref)
      ref_seq += std::string(ref_seq.empty() ? "" : ",") + ref::branch_name(f.branch);
    if (i == 0 || orc[i].branch != last_orc)
      orc_seq += std::string(orc_seq.empty() ? "" : ",") + oracles::branch_name(orc[i].branch);
    last_ref = f.branch;
    last_orc = orc[i].branch;
    if (opt.want_loops) {
      r.reference_loop.push_back({path[i], f.f_hys});
      r.oracle_loop.push_back({path[i], orc[i].f_hys});
    }
  }
  r.quantities.push_back({"branches", ref_seq, orc_seq});
  r.quantities.push_back({"branch_mismatches", mismatches, 0});
  r.quantities.push_back({"max_abs_error", max_err, 0.0});
  r.quantities.push_back({"force_scale", fscale, fscale});
  for (std::size_t k = 0; k < ends.size(); ++k) {
    const auto i = ends[k];
    r.quantities.push_back({"f_hys@" + std::to_string(k + 1), ref_f[i], orc[i].f_hys});
    r.quantities.push_back({"delta_p@" + std::to_string(k + 1), ref_dp[i], orc[i].delta_p});
  }
  return r;
}

CaseResult run(const Case&, const TangentialSpec& s, const RunOptions& opt) {
  CaseResult r;
  r.dt = s.dt;
  std::vector<double> load;
  for (int i = 1; i <= 200; ++i)
    load.push_back(s.load_to * i / 200.0);
  const auto c = ref::make_eepa_coeffs(ref::scene::eepa_params(s.body.law));
  const auto out = ref::tangential_ramp(c, s.body.mass_star, load, s.hold, s.v_t, s.dt,
                                        static_cast<std::size_t>(s.steps));
  // Oracle: the normal state from the path oracle (load, then hold), then the closed form.
  const auto law = input::to_oracle_law(s.body.law, s.body.mass_star);
  std::vector<double> hold_path = load;
  hold_path.push_back(s.hold);
  const auto np = oracles::path_oracle(law, hold_path).back();
  const auto ss = oracles::stick_slip(law, s.body.law.kt, s.body.law.mu, np.f_hys, s.hold,
                                      input::to_oracle_friction_limit(s.body.law));
  r.quantities.push_back({"slip_onset_displacement", out.slip_onset_displacement, ss.slip_onset});
  r.quantities.push_back({"sliding_force", out.sliding_force, ss.sliding_force});
  if (opt.want_loops)
    for (std::size_t i = 0; i < out.s.size(); ++i) {
      r.reference_loop.push_back({out.s[i], out.f_t[i]});
      r.oracle_loop.push_back({out.s[i], std::min(s.body.law.kt * out.s[i], ss.sliding_force)});
    }
  return r;
}

CaseResult run(const Case&, const RollingSpec& s, const RunOptions& opt) {
  CaseResult r;
  r.dt = s.dt;
  const auto c = ref::make_eepa_coeffs(ref::scene::eepa_params(s.body.law));
  const auto out = ref::rolling_spin_down(c, s.delta, *s.body.radius, s.inertia, s.omega0, s.dt,
                                          static_cast<std::size_t>(s.steps));
  // Oracle: the hysteretic force on the loading branch from the path oracle, then the closed form.
  const auto law = input::to_oracle_law(s.body.law, 1.0);
  const auto p = oracles::path_oracle(law, {s.delta});
  const double lever = *s.body.radius - 0.5 * s.delta;
  const double t_rest =
      oracles::rolling_spin_down(s.body.law.mu_r, p[0].f_hys, lever, s.inertia, s.omega0)
          .time_to_rest;
  r.quantities.push_back({"time_to_rest", out.time_to_rest, t_rest});
  r.quantities.push_back({"final_spin", out.final_spin, 0.0});
  if (opt.want_loops)
    for (std::size_t i = 0; i < out.t.size(); i += std::max<std::size_t>(1, out.t.size() / 400)) {
      r.reference_loop.push_back({out.t[i], out.omega[i]});
      r.oracle_loop.push_back({out.t[i], std::max(0.0, s.omega0 * (1 - out.t[i] / t_rest))});
    }
  return r;
}

CaseResult run(const Case&, const HertzImpactSpec& s, const RunOptions& opt) {
  CaseResult r;
  const auto hc = ref::make_hertz_mindlin_coeffs(ref::scene::hertz_mindlin_params(s.hm));
  // time scale from the normal stiffness 2 E* sqrt(R d) at the Hertz peak overlap
  const double dmax =
      std::pow(15 * s.mass * s.v0 * s.v0 / (16 * hc.E_star * std::sqrt(s.radius)), 0.4);
  r.time_scale = std::sqrt(s.mass / (2 * hc.E_star * std::sqrt(s.radius * dmax)));
  r.dt = opt.dt_factor.value_or(s.dt_factor) * r.time_scale;
  ref::CollisionSetup cs;
  cs.mass_star = s.mass;
  cs.v0 = s.v0;
  cs.dt = r.dt;
  cs.want_trace = opt.want_loops;
  const auto out = ref::collide_hertz(hc, s.radius, cs);
  oracles::CollisionOptions oo;
  oo.want_trajectory = opt.want_loops;
  // E* for the oracle straight from the block (SPEC §4), not from the reference's coefficients.
  const double Ep = 2 * s.hm.G * (1 + s.hm.nu), Ew = 2 * s.hm.G_wall * (1 + s.hm.nu_wall);
  const double E_star = 1 / ((1 - s.hm.nu * s.hm.nu) / Ep + (1 - s.hm.nu_wall * s.hm.nu_wall) / Ew);
  const auto orc = oracles::hertz_mindlin_collision(E_star, s.radius, s.mass, s.hm.e, s.v0, oo);
  add_collision_quantities(r, out, orc);
  if (s.hm.e == 1.0) {
    const auto h = oracles::hertz_impact(E_star, s.radius, s.mass, s.v0);
    r.quantities.push_back({"closed_form_max_overlap", out.max_overlap, h.max_overlap});
    r.quantities.push_back({"closed_form_max_force", out.max_force, h.max_force});
    r.quantities.push_back({"closed_form_contact_time", out.contact_time, h.contact_time});
  }
  if (opt.want_loops) loops(r, out, orc);
  return r;
}

CaseResult run(const Case& c, const SceneSpec& s, const RunOptions& opt) {
  return run_scene_case(c, s, opt);
}
CaseResult run(const Case& c, const UniaxialSpec& s, const RunOptions& opt) {
  return run_uniaxial_case(c, s, opt);
}

}  // namespace

CaseResult run_case(const Case& c, const RunOptions& opt) {
  CaseResult r = std::visit([&](const auto& s) { return run(c, s, opt); }, c.spec);
  r.id = c.id;
  r.kind = c.kind;
  return r;
}

const Quantity* find_quantity(const CaseResult& r, const std::string& name) {
  for (const auto& q : r.quantities)
    if (q.name == name) return &q;
  return nullptr;
}

}  // namespace demkit::cases
