#include "reference/single/two_body.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "reference/contact/law.hpp"

namespace demkit::ref {
namespace {

// The overlap just inside the contact: the one-sided limit delta -> 0+ of the laws.
constexpr double kInside = 1e-300;

// A head-on contact along x: body i approaches at delta_dot (> 0 approaching), so its velocity
// relative to the other body is -delta_dot along the normal.
ContactKinematics head_on(double delta, double delta_dot, double m_star, double R_star) {
  ContactKinematics k;
  k.normal = Eigen::Vector3d(1, 0, 0);
  k.v_rel = Eigen::Vector3d(-delta_dot, 0, 0);
  k.delta = delta;
  k.m_star = m_star;
  k.sqrt_m_star = std::sqrt(m_star);
  k.R_star = R_star;
  return k;
}

PairLaw eepa_law(const EepaCoeffs& c) {
  PairLaw l;
  l.eepa = c;
  l.clamp_tension = c.clamp_tension;
  l.mu_r = c.mu_r;
  l.tangential = c.mu > 0 && c.kt > 0;
  return l;
}

struct ForceSample {
  double f_n, f_hys;
  Branch branch;
  double delta_p;
};

// Generic head-on driver. `law(delta, delta_dot, state) -> ForceSample` commits the history into
// `state`; `State` is copied to redo the exit step.
template <class State, class Law> CollisionOutcome drive(const CollisionSetup& s, Law&& law) {
  CollisionOutcome out;
  const double m = s.mass_star, dt = s.dt;
  const std::size_t max_steps =
      s.t_max > 0 ? static_cast<std::size_t>(std::ceil(s.t_max / dt)) : std::size_t{1000000};
  State st{};
  double t = 0, d = 0, v = s.v0;
  ForceSample f = law(kInside, v, st);
  double a = -f.f_n / m;
  out.max_force = f.f_n;
  auto record = [&](double tt, double dd, double vv, const ForceSample& ff) {
    if (s.want_trace) out.trace.push_back({tt, dd, vv, ff.f_hys, ff.f_n, ff.branch, ff.delta_p});
  };
  record(0, 0, v, f);
  for (std::size_t k = 0; k < max_steps; ++k) {
    const State saved = st;
    double v_half = v + 0.5 * dt * a;
    double d_new = d + dt * v_half;
    if (d_new <= 0) {
      // Leaves the contact inside this step: solve d + h v + h^2 a / 2 = 0 for the first root
      // h in (0, dt], redo the step with length h, and end at delta = 0 exactly.
      double h;
      if (a == 0) {
        h = -d / v;
      } else {
        const double disc = std::max(v * v - 2 * a * d, 0.0);
        // both roots of (a/2) h^2 + v h + d = 0, in the cancellation-free form
        const double q = -0.5 * (v + std::copysign(std::sqrt(disc), v));
        const double r1 = q / (0.5 * a), r2 = q != 0 ? d / q : dt;
        h = dt;
        for (double r : {r1, r2})
          if (r > 0 && r <= dt * (1 + 1e-12)) h = std::min(h, r);
      }
      st = saved;
      v_half = v + 0.5 * h * a;
      const ForceSample fe = law(kInside, v_half + 0.5 * h * a, st);
      const double v_end = v_half - 0.5 * h * fe.f_n / m;
      t += h;
      ++out.steps;
      record(t, 0, v_end, fe);
      out.max_force = std::max(out.max_force, fe.f_n);
      out.restitution = -v_end / s.v0;
      out.contact_time = t;
      return out;
    }
    const ForceSample fn = law(d_new, v_half + 0.5 * dt * a, st);
    const double a_new = -fn.f_n / m;
    const double v_new = v_half + 0.5 * dt * a_new;
    // Peak overlap: parabola through the step where the approach speed changes sign.
    if (v > 0 && v_new <= 0) {
      const double jerk_free = a_new != 0 ? d_new - 0.5 * v_new * v_new / a_new : d_new;
      out.max_overlap = std::max({out.max_overlap, d_new, jerk_free});
    }
    out.max_overlap = std::max(out.max_overlap, d_new);
    out.max_force = std::max(out.max_force, fn.f_n);
    t += dt;
    ++out.steps;
    record(t, d_new, v_new, fn);
    if (v < 0 && v_new > 0) {  // turned back inside the contact: captured
      out.stuck = true;
      return out;
    }
    d = d_new;
    v = v_new;
    a = a_new;
  }
  out.stuck = true;
  return out;
}

}  // namespace

CollisionOutcome collide_eepa(const EepaCoeffs& c, const CollisionSetup& s) {
  const PairLaw law = eepa_law(c);
  return drive<NormalState>(s, [&](double d, double v, NormalState& st) {
    TangentialState none;
    const ContactForce f = contact_force<false>(law, head_on(d, v, s.mass_star, 0.0), st, none);
    return ForceSample{f.f_n, f.f_hys, f.branch, delta_p_of(st, c.n)};
  });
}

CollisionOutcome collide_hertz(const HertzMindlinCoeffs& c, double radius,
                               const CollisionSetup& s) {
  WallLaw law;
  law.kind = LawKind::hertz_mindlin;
  law.hm = c;
  return drive<NormalState>(s, [&](double d, double v, NormalState& st) {
    TangentialState none;
    const ContactForce f = contact_force<false>(law, head_on(d, v, s.mass_star, radius), st, none);
    return ForceSample{f.f_n, f.f_hys, Branch::load, 0.0};
  });
}

double capture_velocity_eepa(const EepaCoeffs& c, double mass_star, double dt, double rel_tol) {
  auto sticks = [&](double v0) {
    CollisionSetup s;
    s.mass_star = mass_star;
    s.v0 = v0;
    s.dt = dt;
    return collide_eepa(c, s).stuck;
  };
  double lo = 0, hi = 1e-3;
  while (sticks(hi)) {
    lo = hi;
    hi *= 2;
    if (hi > 1e4) return std::numeric_limits<double>::infinity();
  }
  if (lo == 0) {
    // Find a sticking lower bound by halving; none means nothing sticks.
    double v = hi;
    for (int i = 0; i < 60 && !sticks(v); ++i)
      v *= 0.5;
    if (!sticks(v)) return 0.0;
    lo = v;
    hi = 2 * v;
  }
  while ((hi - lo) > rel_tol * hi) {
    const double mid = 0.5 * (lo + hi);
    (sticks(mid) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TangentialOutcome tangential_ramp(const EepaCoeffs& c, double mass_star,
                                  const std::vector<double>& normal_path, double hold_delta,
                                  double v_t, double dt, std::size_t steps) {
  TangentialOutcome out;
  // The normal overlap is prescribed (no normal dashpot: delta_dot = 0); the tangential
  // relative velocity is v_t along x in the plane normal to z.
  const PairLaw law = eepa_law(c);
  NormalState ns;
  TangentialState ts, unused;
  ContactKinematics k0;
  k0.normal = Eigen::Vector3d(0, 0, 1);
  k0.v_rel = Eigen::Vector3d::Zero();
  for (double d : normal_path) {
    k0.delta = d;
    if (d > 0)
      contact_force<false>(law, k0, ns, unused);
    else
      ns = NormalState{};
  }
  ContactKinematics kin = k0;
  kin.delta = hold_delta;
  kin.v_rel = Eigen::Vector3d(v_t, 0, 0);
  kin.sqrt_m_star = std::sqrt(mass_star);
  kin.dt = dt;
  k0.delta = hold_delta;
  contact_force<false>(law, k0, ns, unused);
  PairLaw sliding = law;
  sliding.tangential = true;  // the ramp drives the spring even for mu = 0 (then it slides at once)
  bool slid = false;
  for (std::size_t k = 1; k <= steps; ++k) {
    const ContactForce tf = contact_force<true>(sliding, kin, ns, ts);
    const double fct = friction_limit(c, NormalForce{tf.f_hys, 0.0, tf.f_n, tf.branch}, hold_delta);
    const double s = v_t * dt * static_cast<double>(k);
    out.s.push_back(s);
    out.f_t.push_back(tf.f_t.norm());
    if (tf.sliding && !slid) {
      slid = true;
      out.slip_onset_displacement = s;
    }
    out.sliding_force = tf.f_t.norm();
    out.limit = fct;
  }
  if (!slid) out.slip_onset_displacement = -1;
  return out;
}

SpinDownOutcome rolling_spin_down(const EepaCoeffs& c, double delta, double radius, double inertia,
                                  double omega0, double dt, std::size_t max_steps) {
  SpinDownOutcome out;
  const PairLaw law = eepa_law(c);
  NormalState ns;
  TangentialState none;
  ContactKinematics k;
  k.normal = Eigen::Vector3d(0, 0, 1);
  k.v_rel = Eigen::Vector3d::Zero();
  k.delta = delta;
  const ContactForce nf = contact_force<false>(law, k, ns, none);
  const double R = radius - 0.5 * delta;  // contact point to centre, half the overlap each side
  Eigen::Vector3d w(0, 0, omega0);
  double t = 0;
  out.t.push_back(0);
  out.omega.push_back(omega0);
  const double tau_full = c.mu_r * std::abs(nf.f_hys) * R;
  for (std::size_t k = 0; k < max_steps; ++k) {
    const double w_mag = w.norm();
    if (tau_full * dt >= inertia * w_mag) {
      // The capped torque stops the spin in this step: land on exactly zero rather than on the
      // round-off of w - (dt/I)(I w/dt), which may have either sign.
      w.setZero();
    } else {
      w += (dt / inertia) * rolling_couple(law, nf, R, w, rolling_stop_torque(inertia, w_mag, dt));
    }
    t += dt;
    out.t.push_back(t);
    out.omega.push_back(w.z());
    if (w.z() == 0.0 && out.time_to_rest < 0) out.time_to_rest = t;
  }
  out.final_spin = w.z();
  return out;
}

}  // namespace demkit::ref
