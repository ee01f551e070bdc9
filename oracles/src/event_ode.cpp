// demkit oracles — event-located adaptive integration (Boost.Odeint).
//
// Method
// ------
// Each smooth piece of a collision (one branch of the law, clamp on or off) is integrated with
// Boost.Odeint's controlled Runge–Kutta–Fehlberg 7(8) stepper (8th-order solution, 7th-order
// error estimate). After every accepted step [t, t+h] the event functions are evaluated at both
// ends; a directional sign change brackets an event, whose time is found by GSL Brent on the
// function s -> g(RK78 step of size s - t from the accepted point (t, x)). A single step of size
// at most h from an accepted point has a local error no larger than the accepted one (it scales
// as h^9), so the located event is as accurate as the integration. The caller restarts the
// integrator at a terminal event with the RHS of the next branch, so no step ever straddles a
// kink of the right-hand side. Non-terminal events (extrema) are only reported.
// The accepted state is recomputed by the same explicit single step that event location uses, so
// the bracket values are bit-consistent with the accepted trajectory.
#include "detail/event_ode.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

// GCC 12 reports Boost.Odeint's (deliberately) default-initialised scratch arrays as
// "used uninitialized" when the stepper is copied; the warning is a false positive.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#if !defined(__clang__)  // a GCC-only warning group; clang -Wall warns about unknown groups
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/controlled_step_result.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_fehlberg78.hpp>

#include "detail/roots.hpp"

namespace demkit::oracles::detail {
namespace odeint = boost::numeric::odeint;
namespace {

using Stepper = odeint::runge_kutta_fehlberg78<State2>;

struct Sys {
  const Rhs2* f;
  void operator()(const State2& x, State2& dx, double /*t*/) const { (*f)(x, dx); }
};

bool crosses(int dir, double lo, double hi) {
  return dir < 0 ? (lo > 0 && hi < 0) : (lo < 0 && hi > 0);  // strict sign change
}

}  // namespace

State2 EventIntegrator::single_step(const Rhs2& rhs, const State2& x, double t, double h) {
  if (h == 0) return x;
  Stepper st;
  State2 out{};
  st.do_step(Sys{&rhs}, x, t, out, h);
  return out;
}

SegmentRun EventIntegrator::run(const Rhs2& rhs, double t0, const State2& x0, double t_max,
                                const std::vector<Event2>& events,
                                const std::function<void(const Hit2&)>& on_event) const {
  SegmentRun out;
  auto ctrl = odeint::make_controlled<Stepper>(abs_tol, rel_tol);
  const Sys sys{&rhs};
  double t = t0, dt = std::min(dt_init, dt_max);
  State2 x = x0;
  std::vector<double> gv(events.size());
  for (std::size_t i = 0; i < events.size(); ++i)
    gv[i] = events[i].g(x);
  if (record_steps) out.steps.push_back({t, x});

  long fails = 0;
  while (t < t_max) {
    double h_try = std::min({dt, dt_max, t_max - t});
    if (dt_limit) h_try = std::min(h_try, dt_limit(x));
    State2 xn = x;
    double tn = t, dtn = h_try;
    const auto r = ctrl.try_step(sys, xn, tn, dtn);
    if (r == odeint::fail) {
      dt = dtn;
      if (++fails > 100000 || dt < 1e-300 || t + dt == t)
        throw std::runtime_error("EventIntegrator: step size underflow");
      continue;
    }
    const double h = tn - t;
    xn = single_step(rhs, x, t, h);
    if (tn > t_max) tn = t_max;
    // Events in this step.
    struct Cand {
      double t;
      std::size_t i;
    };
    std::vector<Cand> cands;
    std::vector<double> gn(events.size());
    for (std::size_t i = 0; i < events.size(); ++i) {
      gn[i] = events[i].g(xn);
      if (crosses(events[i].dir, gv[i], gn[i])) {
        const auto& ev = events[i];
        auto phi = [&](double s) { return ev.g(single_step(rhs, x, t, s - t)); };
        const double te = brent_root(phi, t, tn, gv[i], gn[i]);
        cands.push_back({te, i});
      }
    }
    std::stable_sort(cands.begin(), cands.end(),
                     [](const Cand& a, const Cand& b) { return a.t < b.t; });
    for (const auto& c : cands) {
      const Hit2 hit{events[c.i].id, c.t, single_step(rhs, x, t, c.t - t)};
      if (events[c.i].terminal) {
        out.hit = true;
        out.terminal = hit;
        out.t_end = hit.t;
        out.x_end = hit.x;
        if (record_steps) out.steps.push_back({hit.t, hit.x});
        return out;
      }
      if (on_event) on_event(hit);
    }
    t = tn;
    x = xn;
    gv = gn;
    dt = dtn;
    if (record_steps) out.steps.push_back({t, x});
  }
  out.t_end = t;
  out.x_end = x;
  return out;
}

}  // namespace demkit::oracles::detail

#pragma GCC diagnostic pop
