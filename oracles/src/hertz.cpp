// demkit oracles — Hertz impact closed form and the damped Hertz–Mindlin wall impact (SPEC §4).
//
// Derivation (undamped Hertz)
// ---------------------------
// m x'' = -K x^(3/2), K = (4/3) E* sqrt(R*). Energy: m v^2/2 = m v0^2/2 - (2/5) K x^(5/2), so
//   x_max = (5 m v0^2/(4 K))^(2/5) = (15 m v0^2/(16 E* sqrt(R*)))^(2/5),  F_max = K x_max^(3/2),
//   t_c = 2 int_0^x_max dx/v = 2 (x_max/v0) I,  I = int_0^1 (1 - u^(5/2))^(-1/2) du.
// With s = u^p (p = 5/2): I = (1/p) B(1/p, 1/2) = Gamma(1 + 1/p) sqrt(pi)/Gamma(1/p + 1/2)
//   = sqrt(pi) Gamma(7/5)/Gamma(9/10) = 1.4716...,
// and x_max/v0 = (15/16)^(2/5) (m^2/(R* E*^2 v0))^(1/5), hence
//   t_c = C (m^2/(R* E*^2 v0))^(1/5),  C = 2 (15/16)^(2/5) sqrt(pi) Gamma(7/5)/Gamma(9/10)
//   = 2.868...
// (the "2.87" of SPEC §8). Gamma functions from GSL (gsl_sf_gamma).
//
// Damped Hertz–Mindlin (normal part of SPEC §4), integrated like collision_odeint:
//   m x'' = -[K x^(3/2) + c(x) x'],  c(x) = -2 sqrt(5/6) beta sqrt(Sn m),  Sn = 2 E* sqrt(R* x),
//   beta = ln e/sqrt(ln^2 e + pi^2) <= 0 (so c >= 0 resists the motion). The damping grows as
//   x^(1/4), which makes the problem self-similar in v0: with x = x_max(v0) X, t = (x_max/v0) S
//   the equation loses v0, so the restitution depends on e only (a test checks this).
//   Events: separation x = 0 falling; x' = 0 falling (maximum overlap); x' = 0 rising inside the
//   contact (stuck); df/dt = 0 falling (maximum force) with
//   df/dt = (3/2) K x^(1/2) x' + c(x) (x'^2/(4x) + x''), x'' = -f/m.
#include <gsl/gsl_sf_gamma.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "demkit/oracles/closed_forms.hpp"
#include "detail/collision_common.hpp"
#include "detail/event_ode.hpp"

namespace demkit::oracles {

double hertz_contact_time_coefficient() {
  const double I = std::sqrt(std::numbers::pi) * gsl_sf_gamma(1.4) / gsl_sf_gamma(0.9);
  return 2.0 * std::pow(15.0 / 16.0, 0.4) * I;
}

HertzImpact hertz_impact(double E, double R, double m, double v0) {
  if (!(E > 0 && R > 0 && m > 0 && v0 > 0)) throw std::invalid_argument("hertz_impact: all > 0");
  HertzImpact h{};
  h.max_overlap = std::pow(15.0 * m * v0 * v0 / (16.0 * E * std::sqrt(R)), 0.4);
  h.max_force = 4.0 / 3.0 * E * std::sqrt(R) * std::pow(h.max_overlap, 1.5);
  const double I = std::sqrt(std::numbers::pi) * gsl_sf_gamma(1.4) / gsl_sf_gamma(0.9);
  h.contact_time = 2.0 * h.max_overlap / v0 * I;
  return h;
}

double effective_youngs_modulus(double E1, double nu1, double E2, double nu2) {
  return 1.0 / ((1 - nu1 * nu1) / E1 + (1 - nu2 * nu2) / E2);
}
double effective_shear_modulus(double G1, double nu1, double G2, double nu2) {
  return 1.0 / ((2 - nu1) / G1 + (2 - nu2) / G2);
}
double youngs_modulus(double G, double nu) {
  return 2.0 * G * (1.0 + nu);
}

CollisionResult hertz_mindlin_collision(double E, double R, double m, double e, double v0,
                                        const CollisionOptions& opt) {
  if (!(E > 0 && R > 0 && m > 0 && v0 > 0))
    throw std::invalid_argument("hertz_mindlin_collision: E*, R*, m*, v0 > 0");
  if (!(e > 0 && e <= 1)) throw std::invalid_argument("hertz_mindlin_collision: e in (0, 1]");
  using detail::State2;
  const double K = 4.0 / 3.0 * E * std::sqrt(R);
  const double le = std::log(e);
  const double bHM = e == 1 ? 0.0 : le / std::sqrt(le * le + std::numbers::pi * std::numbers::pi);
  // c(x) = cc * |x|^(1/4):  -2 sqrt(5/6) beta sqrt(2 E* sqrt(R) m) |x|^(1/4)
  const double cc = -2.0 * std::sqrt(5.0 / 6.0) * bHM * std::sqrt(2.0 * E * std::sqrt(R) * m);
  const HertzImpact ref = hertz_impact(E, R, m, v0);
  const double L = ref.max_overlap, V = v0, T = L / V;
  auto force = [=](double x, double v) {
    const double ax = std::abs(x);
    const double el = K * std::copysign(ax * std::sqrt(ax), x);
    return el + cc * std::sqrt(std::sqrt(ax)) * v;
  };
  const detail::Rhs2 rhs = [=](const State2& s, State2& ds) {
    ds[0] = s[1];
    ds[1] = -(T / (V * m)) * force(L * s[0], V * s[1]);
  };
  std::vector<detail::Event2> evs;
  evs.push_back({[](const State2& s) { return s[0]; }, -1, 0, true});
  evs.push_back({[](const State2& s) { return s[1]; }, +1, 1, true});
  evs.push_back({[](const State2& s) { return s[1]; }, -1, 2, false});
  evs.push_back({[=](const State2& s) {
                   const double x = L * s[0], v = V * s[1];
                   if (!(x > 0)) return std::numeric_limits<double>::infinity();
                   const double f = force(x, v);
                   const double c = cc * std::sqrt(std::sqrt(x));
                   return 1.5 * K * std::sqrt(x) * v + c * (v * v / (4 * x) - f / m);
                 },
                 -1, 3, false});

  detail::EventIntegrator integ;
  integ.abs_tol = opt.rel_tol;
  integ.rel_tol = opt.rel_tol;
  integ.dt_init = 1e-5;
  integ.dt_max = 0.05;
  integ.record_steps = opt.want_trajectory;
  integ.dt_limit = detail::graded_dt_limit;
  evs.push_back({[](const State2& s) { return s[0] - detail::kEdge; }, -1, 4, true});

  CollisionResult res;
  res.max_overlap = 0;
  res.max_force = 0;
  auto track = [&](const State2& s) {
    res.max_overlap = std::max(res.max_overlap, L * s[0]);
    res.max_force = std::max(res.max_force, force(L * s[0], V * s[1]));
  };
  const double tau_bound =
      200.0 * (ref.contact_time + (cc > 0 ? m / (cc * std::pow(L, 0.25)) : 0.0)) / T;
  // Series start at tau0 = kEdge (the force vanishes at delta = 0): x = tau0, y = 1.
  auto run = integ.run(rhs, detail::kEdge, State2{detail::kEdge, 1.0}, tau_bound, evs,
                       [&](const detail::Hit2& h) { track(h.x); });
  double t_end = run.t_end;
  State2 x_end = run.x_end;
  bool separated = run.hit && run.terminal.id == 0;
  if (run.hit && run.terminal.id == 4) {
    if (detail::finish_at_edge(rhs, x_end, t_end)) {
      separated = true;
    } else {  // turning back at the edge: integrate on without the edge event
      evs.pop_back();
      auto steps = std::move(run.steps);
      run =
          integ.run(rhs, t_end, x_end, tau_bound, evs, [&](const detail::Hit2& h) { track(h.x); });
      steps.insert(steps.end(), run.steps.begin(), run.steps.end());
      run.steps = std::move(steps);
      t_end = run.t_end;
      x_end = run.x_end;
      separated = run.hit && run.terminal.id == 0;
    }
  }
  track(x_end);
  res.segments.push_back({Branch::load, false, 0.0, t_end * T});
  detail::set_outcome(res, separated, t_end * T, -x_end[1]);
  if (opt.want_trajectory) {
    res.trajectory_time = detail::sample_times(res.end_time, opt.samples);
    std::size_t k = 0;
    for (double ts : res.trajectory_time) {
      const double tt = ts / T;
      while (k + 1 < run.steps.size() && run.steps[k + 1].t <= tt)
        ++k;
      const auto& p = run.steps[k];
      const State2 s = tt < p.t ? State2{tt, 1.0}  // series start (the force vanishes at 0)
                                : detail::EventIntegrator::single_step(rhs, p.x, p.t, tt - p.t);
      res.trajectory.push_back({L * s[0], V * s[1], force(L * s[0], V * s[1])});
    }
  }
  return res;
}

}  // namespace demkit::oracles
