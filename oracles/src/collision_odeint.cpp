// demkit oracles — general EEPA collision (any n, chi, both limit_force settings) by Boost.Odeint.
//
// Derivation
// ----------
// State (delta, delta'), scaled by a length L (detail::length_scale) and the velocity V = v0, so
// that x = delta/L, y = delta'/V, tau = t/T with T = L/V are all O(1):
//     dx/dtau = y,   dy/dtau = -(T/(V m*)) f_n(L x, V y).
// On a fixed branch the right-hand side is smooth for delta > 0:
//   load      f_hys = f0 + k1 delta^n
//   unload    f_hys = f0 + k2 (delta^n - dp^n)            (dp^n fixed on the segment)
//   adhesive  f_hys = f0 - kadh delta^chi
//   f_n = f_hys + beta_n delta'   (clamped: f_n = 0, free flight, when the limit_force clamp holds)
// (delta^p is continued oddly to delta < 0 only so that trial RK stages just past the separation
// event stay finite; no accepted state lies there.)
// Branch switches are the zeros of (SPEC §1 table, see collision_analytic.cpp for the n = 1 form):
//   load -> unload      delta' falls through 0; dp^n <- lambda_p delta^n
//   unload -> adhesive  k2 (delta^n - dp^n) + kadh delta^chi falls through 0
//   unload -> load      k2 (delta^n - dp^n) - k1 delta^n rises through 0
//   unload: delta' rises through 0 -> stuck (bodies turned back inside the contact)
//   adhesive -> unload  delta' rises through 0 -> stuck; dp^n <- delta^n + (kadh/k2) delta^chi
//   separation          delta falls through 0
//   clamp on / off      f_hys + beta delta' falls / rises through 0
// Each is located as described in event_ode.cpp and the integrator is restarted on the new
// branch. Maxima: delta at the load -> unload switch (and at non-terminal delta' = 0 falling on
// the unloading branch); f_n at segment ends and at the non-terminal zeros (falling) of
//   d f_n/dt = f_hys'(delta) delta' + beta delta'',  delta'' = -f_n/m*.
// A contact that does not end before collision_time_bound() counts as stuck.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "demkit/oracles/collision.hpp"
#include "detail/collision_common.hpp"
#include "detail/event_ode.hpp"

namespace demkit::oracles {
namespace {

using detail::Ev;
using detail::State2;

constexpr int kMaxForce = 100;
constexpr int kMaxOverlap = 101;
constexpr int kEdgeEvent = 102;

double opow(double d, double p) {
  return d >= 0 ? std::pow(d, p) : -std::pow(-d, p);
}
double dpow(double d, double p) {
  return p * std::pow(std::abs(d), p - 1);
}  // d/dd |d|^p (odd ext.)

using detail::Mode;

struct SegStore {
  detail::Rhs2 rhs;
  std::vector<detail::StepRecord> steps;
  Mode mode;
  double dpn;
};

}  // namespace

CollisionResult collide_odeint(const Law& law, double v0, const CollisionOptions& opt) {
  validate(law, true);
  if (!(v0 > 0) || !std::isfinite(v0))
    throw std::invalid_argument("collide_odeint: v0 must be > 0");
  if (!opt.stop_when_stuck && !(opt.t_end > 0))
    throw std::invalid_argument("collide_odeint: stop_when_stuck = false needs t_end > 0");
  if (!(opt.rel_tol > 0)) throw std::invalid_argument("collide_odeint: rel_tol must be > 0");

  const double m = law.mass_star, k1 = law.k1, k2 = law.k2, f0 = law.f0, kadh = law.kadh;
  const double n = law.n, chi = chi_of(law);
  const double beta = damping_coefficient(law);
  const double lam = lambda_p(law);
  const bool clamp = clamp_active(law);
  const double L = detail::length_scale(law, v0);
  const double V = v0;
  const double T = L / V;
  const double acc_fac = T / (V * m);  // dy/dtau = -acc_fac f_n
  const double t_bound = collision_time_bound(law, v0);

  auto fhys = [&](Branch br, double dpn, double d) {
    switch (br) {
    case Branch::load:
      return f0 + k1 * opow(d, n);
    case Branch::unload:
      return f0 + k2 * (opow(d, n) - dpn);
    default:
      return f0 - kadh * opow(d, chi);
    }
  };
  auto dfhys = [&](Branch br, double d) {
    switch (br) {
    case Branch::load:
      return k1 * dpow(d, n);
    case Branch::unload:
      return k2 * dpow(d, n);
    default:
      return -kadh * dpow(d, chi);
    }
  };
  auto branch_dt = [&](double k, double p) {  // 0.1 of the local oscillation time, scaled
    if (!(k > 0)) return 1.0;
    const double tk = std::sqrt(m / (p * k * std::pow(L, p - 1)));
    return std::min(1.0, 0.1 * tk / T);
  };

  detail::EventIntegrator integ;
  integ.abs_tol = opt.rel_tol;
  integ.rel_tol = opt.rel_tol;
  integ.dt_init = 1e-4;
  integ.record_steps = opt.want_trajectory;
  integ.dt_limit = detail::graded_dt_limit;

  CollisionResult res;
  Mode mode{Branch::load, false};
  double tau = 0, dpn = 0;
  State2 x{0.0, 1.0};
  bool edge_enabled = true;
  bool continuing = false;
  double tau_limit = t_bound / T;
  bool separated = false, stop = false;
  res.max_overlap = 0;
  res.max_force = f0 + beta * v0;
  std::vector<SegStore> stores;
  // Series start (see detail::kEdge): delta = v0 t + a0 t^2/2 with a0 from f_n(0, v0).
  const double a0 = -acc_fac * (f0 + beta * V);
  {
    tau = detail::kEdge;
    x = {tau + 0.5 * a0 * tau * tau, 1.0 + a0 * tau};
  }

  auto track = [&](const Mode& md, double dpn_, const State2& s) {
    const double d = L * s[0], v = V * s[1];
    res.max_overlap = std::max(res.max_overlap, d);
    if (!md.clamped)
      res.max_force = std::max(res.max_force, fhys(md.br, dpn_, d) + beta * v);
    else
      res.max_force = std::max(res.max_force, 0.0);
  };

  for (int nseg = 0; !stop; ++nseg) {
    if (nseg > 100000) throw std::runtime_error("collide_odeint: too many segments");
    if (x[0] <= 0 && tau > 0) {
      separated = true;
      break;
    }
    const Mode md = mode;
    const double sdpn = dpn;
    detail::Rhs2 rhs = [=](const State2& s, State2& ds) {
      ds[0] = s[1];
      if (md.clamped) {
        ds[1] = 0;
        return;
      }
      const double fn = fhys(md.br, sdpn, L * s[0]) + beta * V * s[1];
      ds[1] = -acc_fac * fn;
    };
    auto fn_raw = [=](const State2& s) { return fhys(md.br, sdpn, L * s[0]) + beta * V * s[1]; };

    std::vector<detail::Event2> evs;
    evs.push_back(
        {[](const State2& s) { return s[0]; }, -1, static_cast<int>(Ev::separation), true});
    switch (md.br) {
    case Branch::load:
      evs.push_back(
          {[](const State2& s) { return s[1]; }, -1, static_cast<int>(Ev::to_unload), true});
      break;
    case Branch::unload:
      if (sdpn > 0)  // else the adhesive branch is met only at delta = 0 = separation
        evs.push_back({[=](const State2& s) {
                         const double d = L * s[0];
                         return k2 * (opow(d, n) - sdpn) + kadh * opow(d, chi);
                       },
                       -1, static_cast<int>(Ev::to_adhesive), true});
      evs.push_back({[=](const State2& s) {
                       const double d = L * s[0];
                       return k2 * (opow(d, n) - sdpn) - k1 * opow(d, n);
                     },
                     +1, static_cast<int>(Ev::to_load), true});
      evs.push_back({[](const State2& s) { return s[1]; }, +1, static_cast<int>(Ev::turn), true});
      evs.push_back({[](const State2& s) { return s[1]; }, -1, kMaxOverlap, false});
      break;
    default:
      evs.push_back({[](const State2& s) { return s[1]; }, +1, static_cast<int>(Ev::reload), true});
      break;
    }
    if (clamp) {
      evs.push_back({fn_raw, md.clamped ? +1 : -1,
                     static_cast<int>(md.clamped ? Ev::clamp_off : Ev::clamp_on), true});
    }
    if (edge_enabled)
      evs.push_back({[](const State2& s) { return s[0] - detail::kEdge; }, -1, kEdgeEvent, true});
    if (!md.clamped) {
      evs.push_back({[=](const State2& s) {
                       const double d = L * s[0], v = V * s[1];
                       const double fn = fhys(md.br, sdpn, d) + beta * v;
                       return dfhys(md.br, d) * v - beta * fn / m;
                     },
                     -1, kMaxForce, false});
    }

    if (md.clamped)
      integ.dt_max = 1.0;
    else if (md.br == Branch::load)
      integ.dt_max = branch_dt(k1, n);
    else if (md.br == Branch::unload)
      integ.dt_max = branch_dt(k2, n);
    else
      integ.dt_max = branch_dt(kadh, chi);

    track(md, sdpn, x);
    const bool merge = continuing;
    continuing = false;
    const auto run = integ.run(rhs, tau, x, tau_limit, evs,
                               [&](const detail::Hit2& h) { track(md, sdpn, h.x); });
    if (merge)  // the same piece, restarted without the edge event
      res.segments.back().t_end = run.t_end * T;
    else
      res.segments.push_back(
          {md.br, md.clamped, res.segments.empty() ? 0.0 : tau * T, run.t_end * T});
    if (opt.want_trajectory) stores.push_back({rhs, run.steps, md, sdpn});
    tau = run.t_end;
    x = run.x_end;
    track(md, sdpn, x);

    if (!run.hit) {
      res.stuck = true;
      break;
    }
    if (run.terminal.id == kEdgeEvent) {
      if (detail::finish_at_edge(rhs, x, tau)) {
        res.segments.back().t_end = tau * T;
        separated = true;
        stop = true;
      } else {
        edge_enabled = false;  // turning back right at the edge: integrate on
        continuing = true;
      }
      continue;
    }
    const detail::EventEffect fx = detail::apply_event(static_cast<Ev>(run.terminal.id), mode);
    if (fx.at_rest) x[1] = 0;
    if (fx.virgin_update) dpn = lam * opow(L * x[0], n);
    if (fx.adhesive_update) dpn = opow(L * x[0], n) + (kadh / k2) * opow(L * x[0], chi);
    if (fx.separated) separated = stop = true;
    if (fx.stuck) {
      res.stuck = true;
      if (!opt.stop_when_stuck) tau_limit = opt.t_end / T;
      stop = opt.stop_when_stuck || tau >= tau_limit;
    }
  }
  detail::set_outcome(res, separated, tau * T, -x[1]);

  if (opt.want_trajectory && !stores.empty()) {
    res.trajectory_time = detail::sample_times(res.end_time, opt.samples);
    std::size_t j = 0, k = 0;
    for (double ts : res.trajectory_time) {
      const double tt = ts / T;
      while (j + 1 < stores.size() && tt > stores[j].steps.back().t) {
        ++j;
        k = 0;
      }
      const auto& st = stores[j];
      while (k + 1 < st.steps.size() && st.steps[k + 1].t <= tt)
        ++k;
      const auto& p = st.steps[k];
      const State2 s = tt < p.t ? State2{tt + 0.5 * a0 * tt * tt, 1.0 + a0 * tt}  // series start
                                : detail::EventIntegrator::single_step(st.rhs, p.x, p.t, tt - p.t);
      const double d = L * s[0], v = V * s[1];
      const double fn = st.mode.clamped ? 0.0 : fhys(st.mode.br, st.dpn, d) + beta * v;
      res.trajectory.push_back({d, v, fn});
    }
  }
  return res;
}

}  // namespace demkit::oracles
