// demkit oracles — oblique impact with stick–slip events (see oblique.hpp for the model).
//
// Method
// ------
// The state (tangential and normal displacement of the centre from first touch, its velocity,
// the spin and the spring force) is scaled by the undamped overlap scale L, the approach speed V,
// T = L/V, V/R and m V/T, and integrated by Boost.Odeint's controlled Runge–Kutta–Fehlberg 7(8)
// stepper. Each mode (stick, slide with sigma = +-1, frictionless) has a smooth right-hand side;
// after every accepted step the mode's terminal events are checked for a sign change, located by
// GSL Brent on single RK78 steps from the accepted point (as in the collision oracles), and the
// integration restarts there in the mode the rates select. As in the collision oracles the run
// starts at delta = kEdge L and ends when delta falls back to kEdge L (the forces there are
// O(kEdge^1.5), far below the tolerance), with steps graded towards delta = 0.
#include "demkit/oracles/oblique.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>

// GCC 12 reports Boost.Odeint's default-initialised scratch arrays as "used uninitialized" when
// the stepper is copied (a false positive; see event_ode.cpp).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#if !defined(__clang__)  // a GCC-only warning group; clang -Wall warns about unknown groups
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/controlled_step_result.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_fehlberg78.hpp>

#include "demkit/oracles/closed_forms.hpp"
#include "detail/collision_common.hpp"
#include "detail/roots.hpp"

namespace demkit::oracles {
namespace {
namespace odeint = boost::numeric::odeint;

using State = std::array<double, 6>;  // d_u, d_w, v_u, v_w, omega R, f_s (scaled)
using Stepper = odeint::runge_kutta_fehlberg78<State>;

enum class Mode { none, stick, slide_pos, slide_neg };

// Everything the right-hand side and the events need at one state, in SI units.
struct Local {
  double delta, delta_dot, slip;  // overlap, its rate (> 0 approaching), contact-point slip along t
  std::array<double, 2> n, t, arm;
  double f_el, f_n, kt, beta_t, fct, fct_dot;
};

class Model {
public:
  Model(const ObliqueLaw& law, const ObliqueImpact& imp) : law_(law), imp_(imp) {
    const double m = imp.mass, v = imp.v_normal;
    const double le = std::log(law.e);
    const double pi2 = std::numbers::pi * std::numbers::pi;
    if (law.kind == ObliqueLaw::Kind::hertz_mindlin) {
      L_ = hertz_impact(law.E_star, law.R_star, m, v).max_overlap;
      damp_ =
          law.e == 1 ? 0.0 : 2.0 * std::sqrt(5.0 / 6.0) * std::abs(le) / std::sqrt(le * le + pi2);
    } else {
      L_ = std::max(std::pow((law.n + 1) * m * v * v / (2 * law.k1), 1 / (law.n + 1)),
                    std::pow(std::abs(law.f0) / law.k1, 1 / law.n));
      const double c = law.e == 1 ? 0.0 : 1.0 / (1.0 + pi2 / (le * le));
      beta_n_ = std::sqrt(4 * m * law.k1 * c);
      beta_t_ = std::sqrt(4 * m * law.kt * c);
    }
    V_ = v;
    T_ = L_ / V_;
    F_ = m * V_ / T_;
  }
  double L() const { return L_; }
  double T() const { return T_; }
  double V() const { return V_; }
  double F() const { return F_; }

  State initial() const {
    return {0.0, -detail::kEdge, imp_.v_tangent / V_, -1.0, imp_.omega * imp_.radius / V_, 0.0};
  }

  Local local(const State& y) const {
    Local c{};
    const double du = L_ * y[0], dw = L_ * y[1];
    const double vu = V_ * y[2], vw = V_ * y[3], w = V_ * y[4] / imp_.radius;
    if (imp_.target_radius > 0) {
      const double D0 = imp_.radius + imp_.target_radius;
      const double ru = du, rw = D0 + dw;
      const double dist = std::hypot(ru, rw);
      c.n = {ru / dist, rw / dist};
      c.delta = -(2 * D0 * dw + du * du + dw * dw) / (dist + D0);
    } else {
      c.n = {0.0, 1.0};
      c.delta = -dw;
    }
    c.t = {c.n[1], -c.n[0]};
    const double a = imp_.radius - imp_.lever_fraction * c.delta;
    c.arm = {-a * c.n[0], -a * c.n[1]};
    const double vcu = vu - w * c.arm[1], vcw = vw + w * c.arm[0];
    c.delta_dot = -(vu * c.n[0] + vw * c.n[1]);
    c.slip = vcu * c.t[0] + vcw * c.t[1];
    const double d = std::max(c.delta, 0.0);
    if (law_.kind == ObliqueLaw::Kind::hertz_mindlin) {
      const double sq = std::sqrt(law_.R_star * d);
      const double Sn = 2 * law_.E_star * sq;
      c.f_el = 4.0 / 3.0 * law_.E_star * sq * d;
      c.f_n = c.f_el + damp_ * std::sqrt(Sn * imp_.mass) * c.delta_dot;
      c.kt = 8 * law_.G_star * sq;
      c.beta_t = damp_ * std::sqrt(c.kt * imp_.mass);
      c.fct = law_.mu * c.f_el;
      c.fct_dot = law_.mu * Sn * c.delta_dot;
    } else {
      const double dn = std::pow(d, law_.n);
      c.f_el = law_.f0 + law_.k1 * dn;
      c.f_n = c.f_el + beta_n_ * c.delta_dot;
      c.kt = law_.kt;
      c.beta_t = beta_t_;
      c.fct = law_.mu * law_.k1 * dn;  // eq13 with k1 = k2: mu |f_hys - f0|
      c.fct_dot = d > 0 ? law_.mu * law_.n * law_.k1 * dn / d * c.delta_dot : 0.0;
    }
    return c;
  }

  void rhs(Mode mode, const State& y, State& dy) const {
    const Local c = local(y);
    const double fs = F_ * y[5];
    double ft = 0, dfs = 0;
    switch (mode) {
    case Mode::none:
      break;
    case Mode::stick:
      dfs = -c.kt * c.slip;
      ft = fs - c.beta_t * c.slip;
      break;
    case Mode::slide_pos:
    case Mode::slide_neg:
      dfs = (mode == Mode::slide_pos ? 1.0 : -1.0) * c.fct_dot;
      ft = fs;
      break;
    }
    const double Fu = c.f_n * c.n[0] + ft * c.t[0], Fw = c.f_n * c.n[1] + ft * c.t[1];
    const double tau = c.arm[0] * Fw - c.arm[1] * Fu;
    dy[0] = y[2] * T_ * V_ / L_;
    dy[1] = y[3] * T_ * V_ / L_;
    dy[2] = T_ / (V_ * imp_.mass) * Fu;
    dy[3] = T_ / (V_ * imp_.mass) * Fw;
    dy[4] = T_ * imp_.radius / (V_ * imp_.inertia) * tau;
    dy[5] = T_ / F_ * dfs;
  }

  // The mode the rates select at a state (used at the start of every segment). At first touch
  // spring and limit are both 0: the rates alone decide.
  Mode select(const State& y, bool first_touch = false) const {
    if (law_.mu == 0) return Mode::none;
    const Local c = local(y);
    const double fs = F_ * y[5];
    const double sigma =
        fs != 0 ? std::copysign(1.0, fs) : (c.slip != 0 ? -std::copysign(1.0, c.slip) : 1.0);
    const bool at_limit = first_touch || std::abs(fs) >= c.fct * (1 - 1e-12);
    if (at_limit && sigma * (-c.kt * c.slip) > c.fct_dot)
      return sigma > 0 ? Mode::slide_pos : Mode::slide_neg;
    return Mode::stick;
  }

  // Project the spring onto the limit when a slide starts.
  void enter(Mode mode, State& y) const {
    if (mode == Mode::slide_pos || mode == Mode::slide_neg)
      y[5] = (mode == Mode::slide_pos ? 1.0 : -1.0) * local(y).fct / F_;
  }

  // The terminal switching event of a mode (falls through 0), scaled; none for Mode::none.
  double switch_g(Mode mode, const State& y) const {
    const Local c = local(y);
    if (mode == Mode::stick) return (c.fct - std::abs(F_ * y[5])) / F_;
    const double sigma = mode == Mode::slide_pos ? 1.0 : -1.0;
    return (sigma * (-c.kt * c.slip) - c.fct_dot) * T_ / F_;
  }

private:
  ObliqueLaw law_;
  ObliqueImpact imp_;
  double L_ = 0, T_ = 0, V_ = 0, F_ = 0;
  double damp_ = 0, beta_n_ = 0, beta_t_ = 0;
};

struct Sys {
  const Model* m;
  Mode mode;
  void operator()(const State& y, State& dy, double /*t*/) const { m->rhs(mode, y, dy); }
};

State single_step(const Sys& sys, const State& x, double t, double h) {
  if (h == 0) return x;
  Stepper st;
  State out{};
  st.do_step(sys, x, t, out, h);
  return out;
}

void check(const ObliqueLaw& law, const ObliqueImpact& imp) {
  auto bad = [](const char* what) {
    throw std::invalid_argument(std::string("oblique_impact: ") + what);
  };
  if (!(imp.mass > 0 && std::isfinite(imp.mass))) bad("mass > 0");
  if (!(imp.inertia > 0 && std::isfinite(imp.inertia))) bad("inertia > 0");
  if (!(imp.radius > 0 && std::isfinite(imp.radius))) bad("radius > 0");
  if (!(imp.target_radius >= 0 && std::isfinite(imp.target_radius)))
    bad("target_radius >= 0 (0: a plane)");
  if (!(imp.lever_fraction >= 0 && imp.lever_fraction <= 1)) bad("lever_fraction in [0, 1]");
  if (!(imp.v_normal > 0 && std::isfinite(imp.v_normal))) bad("v_normal > 0 (approaching)");
  if (!std::isfinite(imp.v_tangent) || !std::isfinite(imp.omega)) bad("finite v_tangent and omega");
  if (!(law.e > 0 && law.e <= 1)) bad("e in (0, 1]");
  if (!(law.mu >= 0 && std::isfinite(law.mu))) bad("mu >= 0");
  if (law.kind == ObliqueLaw::Kind::hertz_mindlin) {
    if (!(law.E_star > 0 && law.G_star > 0 && law.R_star > 0)) bad("E*, G*, R* > 0");
  } else {
    if (!(law.k1 > 0 && law.n > 0 && law.f0 <= 0 && law.kt >= 0))
      bad("k1 > 0, n > 0, f0 <= 0, kt >= 0");
    if (law.mu > 0 && !(law.kt > 0)) bad("kt > 0 with friction");
  }
}

}  // namespace

ObliqueResult oblique_impact(const ObliqueLaw& law, const ObliqueImpact& imp,
                             const ObliqueOptions& opt) {
  check(law, imp);
  const Model model(law, imp);
  const double edge = detail::kEdge;
  ObliqueResult res;
  res.surface_slip_initial = imp.v_tangent + imp.omega * imp.radius;

  State x = model.initial();
  double t = edge;  // scaled time of delta = kEdge L at the approach speed
  Mode mode = model.select(x, true);
  res.starts_sliding = mode == Mode::slide_pos || mode == Mode::slide_neg;
  model.enter(mode, x);
  const double t_max = 1000.0;
  auto ctrl = odeint::make_controlled<Stepper>(opt.rel_tol, opt.rel_tol);
  double dt = 1e-5;
  int switches = 0;
  double last_switch = -1;
  double slide_from = res.starts_sliding ? t : -1;
  bool separated = false;

  auto g_sep = [&](const State& y) { return model.local(y).delta / model.L() - edge; };
  auto g_max = [&](const State& y) { return model.local(y).delta_dot; };

  while (!separated) {
    if (t >= t_max)
      throw std::runtime_error("oblique_impact: the contact did not end within 1000 L/V");
    const Sys sys{&model, mode};
    double g_sw = mode == Mode::none ? 1.0 : model.switch_g(mode, x);
    double g_s = g_sep(x), g_m = g_max(x);
    bool restart = false;
    long fails = 0;
    while (!restart && !separated && t < t_max) {
      const Local c = model.local(x);
      double h = std::min(dt, 0.05);
      const double ds = c.delta / model.L(), dd = std::abs(c.delta_dot) / model.V();
      if (ds < 0.5) h = std::min(h, detail::kGrade * std::max(ds, edge) / std::max(dd, 1e-300));
      State xn = x;
      double tn = t, dtn = h;
      if (ctrl.try_step(sys, xn, tn, dtn) == odeint::fail) {
        dt = dtn;
        if (++fails > 100000 || dt < 1e-300)
          throw std::runtime_error("oblique_impact: step size underflow");
        continue;
      }
      xn = single_step(sys, x, t, tn - t);
      const double gs_n = g_sep(xn), gm_n = g_max(xn);
      const double gsw_n = mode == Mode::none ? 1.0 : model.switch_g(mode, xn);
      // earliest terminal event in (t, tn]
      double te = std::numeric_limits<double>::infinity();
      int which = -1;
      if (g_s > 0 && gs_n < 0) {
        te = detail::brent_root([&](double s) { return g_sep(single_step(sys, x, t, s - t)); }, t,
                                tn, g_s, gs_n);
        which = 0;
      }
      if (mode != Mode::none && g_sw >= 0 && gsw_n < 0) {
        const double ts = detail::brent_root(
            [&](double s) { return model.switch_g(mode, single_step(sys, x, t, s - t)); }, t, tn,
            g_sw, gsw_n);
        if (ts < te) {
          te = ts;
          which = 1;
        }
      }
      if (g_m > 0 && gm_n < 0) {  // maximum overlap (not terminal)
        const double tm = detail::brent_root(
            [&](double s) { return g_max(single_step(sys, x, t, s - t)); }, t, tn, g_m, gm_n);
        if (tm <= te)
          res.max_overlap =
              std::max(res.max_overlap, model.local(single_step(sys, x, t, tm - t)).delta);
      }
      if (which >= 0) {
        x = single_step(sys, x, t, te - t);
        t = te;
        if (which == 0) {
          separated = true;
        } else {
          const Mode next = model.select(x);
          const bool was_slide = mode == Mode::slide_pos || mode == Mode::slide_neg;
          const bool is_slide = next == Mode::slide_pos || next == Mode::slide_neg;
          if (++switches > 10000)
            throw std::runtime_error("oblique_impact: more than 10000 stick-slip switches");
          // Two switches in quick succession, or a switch the rates do not confirm: the state sits
          // on the stick–slip boundary, where the dashpot switching on decelerates the slip back
          // into sliding and off again (a Filippov sliding motion, the limit of a step-to-step
          // chatter of the discrete rule). Its force is a convex combination of the two modes,
          // which this oracle does not compute: refuse rather than answer wrongly.
          if (next == mode || (t - last_switch) < 1e-6 * t)
            throw std::runtime_error(
                "oblique_impact: the motion stays on the stick-slip boundary at t = " +
                std::to_string(t * model.T()) + " s (a Filippov sliding motion, not modelled)");
          last_switch = t;
          if (was_slide != is_slide) {
            res.events.push_back({t * model.T(), is_slide, model.local(x).delta});
            if (is_slide)
              slide_from = t;
            else
              res.slide_time += (t - slide_from) * model.T();
          }
          mode = next;
          model.enter(mode, x);
          restart = true;
        }
      } else {
        t = tn;
        x = xn;
        g_s = gs_n;
        g_m = gm_n;
        g_sw = gsw_n;
        dt = dtn;
      }
    }
  }
  if (slide_from >= 0 && (res.events.empty() ? res.starts_sliding : res.events.back().to_slip))
    res.slide_time += (t - slide_from) * model.T();
  res.contact_time = (t - edge) * model.T();
  res.v_tangent = model.V() * x[2];
  res.v_normal = model.V() * x[3];
  res.omega = model.V() * x[4] / imp.radius;
  res.surface_slip_final = res.v_tangent + res.omega * imp.radius;
  return res;
}

}  // namespace demkit::oracles

#pragma GCC diagnostic pop
