// demkit oracles — exact piecewise solution of the n = chi = 1 EEPA collision.
//
// Derivation
// ----------
// With n = chi = 1 every branch of SPEC §1 is affine in delta, so on each branch the equation
// of motion m delta'' = -(f_hys + beta delta') is the constant-coefficient linear ODE
//
//     m delta'' + beta delta' + k delta = F,
//
//   load      (f = f0 + k1 delta):              k =  k1,   F = -f0
//   unload    (f = f0 + k2 (delta - dp)):       k =  k2,   F = -f0 + k2 dp
//   adhesive  (f = f0 - kadh delta):            k = -kadh, F = -f0      (kadh = 0: plateau)
//   clamped   (limit_force, fn = 0):            k = 0, beta = 0, F = 0  (free flight)
//
// and its solution from (delta0, v0) is, with gamma = beta/2m:
//   k > 0, gamma^2 < k/m (always: zeta(k) <= zeta(k1) < 1 since k2 >= k1):
//       delta = deq + exp(-gamma t) (A cos wt + B sin wt), deq = F/k, w = sqrt(k/m - gamma^2),
//       A = delta0 - deq, B = (v0 + gamma A)/w;
//   k < 0 (or an over-damped k > 0): r1,2 = (-beta +- sqrt(beta^2 - 4 m k))/2m real,
//       delta = deq + A e^{r1 t} + B e^{r2 t},  A = (v0 - r2 x0)/(r1 - r2), B = (r1 x0 - v0)/(r1 -
//       r2); (r1 = -2k/(beta + sqrt(.)) is used to avoid cancellation);
//   k = 0, beta > 0 (plateau): with s = beta/m, u = F/beta, W = v0 - u:
//       delta' = u + W e^{-st},  delta = delta0 + u t + W (1 - e^{-st})/s;
//   k = 0, beta = 0: delta = delta0 + v0 t + F t^2/(2m).
//
// Switch conditions (all of them are zeros of functionals g = a delta + b delta' + c that are
// linear in the state, because the law is piecewise affine):
//   load -> unload      delta' = 0 falling (maximum overlap); there dp = lambda_p delta (the k2
//                       line through the current k1 point: k2 (delta - dp) = k1 delta).
//   unload -> adhesive  k2 (delta - dp) = -kadh delta, i.e. (k2 + kadh) delta - k2 dp = 0 falling:
//                       delta_min = k2 dp/(k2 + kadh).
//   unload -> load      k2 (delta - dp) = k1 delta rising: (k2 - k1) delta - k2 dp = 0.
//   unload, delta' = 0 rising: the bodies turn back inside the contact (stuck).
//   adhesive -> unload  delta' = 0 rising (stuck); the new k2 line passes through the current
//                       adhesive point: dp = delta + (kadh/k2) delta.
//   separation          delta = 0 falling (end of contact, restitution = -delta'/v0).
//   clamp on / off      f_hys + beta delta' = 0 falling / rising (limit_force with f0 = kadh = 0).
// Why stuck is final: when delta' = 0 rises through 0 at delta_t > 0 the force there is
// attractive. Until the bodies are back at delta_t moving outwards, they move on a k2 line
// (conservative) or on k1/with the dashpot (dissipative), so they come back with at most zero
// kinetic energy and are pulled in again: they can never reach delta = 0.
//
// Root finding: along a segment g(t) is c' + exp(-gamma t)(P cos wt + Q sin wt) or
// c' + P e^{r1 t} + Q e^{r2 t} (or the k = 0 forms); its derivative g' has the same form with
// zero constant, whose zeros are known in closed form (atan2 for the oscillatory case, a
// logarithm for the exponential ones). Between consecutive zeros of g' the function g is
// monotone, so a directional sign change between them brackets exactly one root, which GSL's
// Brent solver finds and a bisection polishes to machine precision (detail::brent_root). After
// the last zero of g' a doubling search brackets the root or proves there is none (g moving
// away from 0). An oscillatory g whose envelope exp(-gamma t) sqrt(P^2+Q^2) has fallen below |c'|
// has no further root; an undamped one has none if none is found within one period.
// Maxima of delta and f_n over a segment are taken at its ends and at the interior zeros of the
// derivative of the respective functional.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "demkit/oracles/collision.hpp"
#include "detail/collision_common.hpp"
#include "detail/roots.hpp"

namespace demkit::oracles {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Kin {
  double d, v, a;
};

// m d'' + beta d' + k d = F from (d0, v0) at t = 0.
class LinSeg {
public:
  LinSeg(double m, double beta, double k, double F, double d0, double v0, double fallback_scale)
      : m_(m), beta_(beta), k_(k), F_(F), d0_(d0), v0_(v0), fallback_(fallback_scale) {
    if (k != 0.0) {
      deq_ = F / k;
      const double x0 = d0 - deq_;
      gam_ = beta / (2 * m);
      const double w2 = k / m - gam_ * gam_;
      if (k > 0 && w2 > 0) {
        kind_ = Kind::osc;
        w_ = std::sqrt(w2);
        A_ = x0;
        B_ = (v0 + gam_ * x0) / w_;
      } else {
        const double disc = beta * beta - 4 * m * k;
        if (!(disc > 0)) throw std::logic_error("collide_analytic: critically damped segment");
        kind_ = Kind::real2;
        const double sq = std::sqrt(disc);
        r2_ = -(beta + sq) / (2 * m);
        r1_ = -2 * k / (beta + sq);
        A_ = (v0 - r2_ * x0) / (r1_ - r2_);
        B_ = (r1_ * x0 - v0) / (r1_ - r2_);
      }
    } else if (beta > 0) {
      kind_ = Kind::drift_damped;
      s_ = beta / m;
      u_ = F / beta;
      W_ = v0 - u_;
    } else {
      kind_ = Kind::drift_free;
      alpha_ = F / m;
    }
  }

  // g(t) = ca d + cb v + cc, evaluated by coefficients (no inf - inf at large t).
  double g(double ca, double cb, double cc, double t) const {
    if (t == 0) return ca * d0_ + cb * v0_ + cc;  // exact initial state (consistent with at(0))
    switch (kind_) {
    case Kind::osc: {
      const double E = std::exp(-gam_ * t), c = std::cos(w_ * t), s = std::sin(w_ * t);
      const double A1 = -gam_ * A_ + w_ * B_, B1 = -gam_ * B_ - w_ * A_;
      return (cc + ca * deq_) + E * ((ca * A_ + cb * A1) * c + (ca * B_ + cb * B1) * s);
    }
    case Kind::real2: {
      const double PA = (ca + cb * r1_) * A_, PB = (ca + cb * r2_) * B_;
      return (cc + ca * deq_) + (PA == 0 ? 0 : PA * std::exp(r1_ * t)) +
             (PB == 0 ? 0 : PB * std::exp(r2_ * t));
    }
    case Kind::drift_damped: {
      const double em = std::expm1(-s_ * t);  // e^{-st} - 1
      const double d = d0_ + u_ * t - W_ * em / s_;
      const double v = u_ + W_ * (em + 1);
      return ca * d + cb * v + cc;
    }
    case Kind::drift_free: {
      const double d = d0_ + v0_ * t + 0.5 * alpha_ * t * t;
      const double v = v0_ + alpha_ * t;
      return ca * d + cb * v + cc;
    }
    }
    return 0;
  }

  Kin at(double t) const {
    if (t == 0) return {d0_, v0_, (F_ - beta_ * v0_ - k_ * d0_) / m_};
    switch (kind_) {
    case Kind::osc: {
      const double E = std::exp(-gam_ * t), c = std::cos(w_ * t), s = std::sin(w_ * t);
      const double A1 = -gam_ * A_ + w_ * B_, B1 = -gam_ * B_ - w_ * A_;
      const double A2 = -gam_ * A1 + w_ * B1, B2 = -gam_ * B1 - w_ * A1;
      return {deq_ + E * (A_ * c + B_ * s), E * (A1 * c + B1 * s), E * (A2 * c + B2 * s)};
    }
    case Kind::real2: {
      const double e1 = A_ == 0 ? 0 : A_ * std::exp(r1_ * t);
      const double e2 = B_ == 0 ? 0 : B_ * std::exp(r2_ * t);
      return {deq_ + e1 + e2, r1_ * e1 + r2_ * e2, r1_ * r1_ * e1 + r2_ * r2_ * e2};
    }
    case Kind::drift_damped: {
      const double em = std::expm1(-s_ * t);
      return {d0_ + u_ * t - W_ * em / s_, u_ + W_ * (em + 1), -s_ * W_ * (em + 1)};
    }
    case Kind::drift_free:
      return {d0_ + v0_ * t + 0.5 * alpha_ * t * t, v0_ + alpha_ * t, alpha_};
    }
    return {0, 0, 0};
  }

  // Smallest zero of d/dt (ca d + cb v) strictly greater than t, or +inf.
  double next_critical(double ca, double cb, double t) const {
    switch (kind_) {
    case Kind::osc: {
      const double A1 = -gam_ * A_ + w_ * B_, B1 = -gam_ * B_ - w_ * A_;
      const double A2 = -gam_ * A1 + w_ * B1, B2 = -gam_ * B1 - w_ * A1;
      const double P = ca * A1 + cb * A2, Q = ca * B1 + cb * B2;  // g' = E (P cos + Q sin)
      if (P == 0 && Q == 0) return kInf;
      const double th0 = std::atan2(-P, Q);  // P cos th0 + Q sin th0 = 0
      const double pi = std::numbers::pi;
      double kk = std::floor((w_ * t - th0) / pi) + 1;
      double tc = (th0 + kk * pi) / w_;
      while (!(tc > t)) {
        kk += 1;
        tc = (th0 + kk * pi) / w_;
      }
      return tc;
    }
    case Kind::real2: {
      const double P = (ca * r1_ + cb * r1_ * r1_) * A_, Q = (ca * r2_ + cb * r2_ * r2_) * B_;
      if (P == 0 || Q == 0) return kInf;
      const double ratio = -Q / P;
      if (!(ratio > 0)) return kInf;
      const double tc = std::log(ratio) / (r1_ - r2_);
      return tc > t ? tc : kInf;
    }
    case Kind::drift_damped: {
      // g' = ca u + W (ca - cb s) e^{-st}
      const double P = W_ * (ca - cb * s_);
      if (P == 0) return kInf;
      const double ratio = -ca * u_ / P;
      if (!(ratio > 0)) return kInf;
      const double tc = -std::log(ratio) / s_;
      return tc > t ? tc : kInf;
    }
    case Kind::drift_free: {
      // g' = ca (v0 + alpha t) + cb alpha
      if (ca * alpha_ == 0) return kInf;
      const double tc = -(ca * v0_ + cb * alpha_) / (ca * alpha_);
      return tc > t ? tc : kInf;
    }
    }
    return kInf;
  }

  // Oscillatory case: true when g = ca d + cb v + cc cannot vanish at any time >= t.
  bool no_root_after(double ca, double cb, double cc, double t) const {
    if (kind_ != Kind::osc) return false;
    const double A1 = -gam_ * A_ + w_ * B_, B1 = -gam_ * B_ - w_ * A_;
    const double G1 = ca * A_ + cb * A1, G2 = ca * B_ + cb * B1;
    const double env = std::exp(-gam_ * t) * std::hypot(G1, G2);
    const double c = std::abs(cc + ca * deq_);
    if (env < c * (1 - 1e-12)) return true;
    // undamped: periodic; a full period has been scanned
    if (gam_ == 0 && t > 2 * std::numbers::pi / w_) return true;
    return false;
  }

  double scale() const {
    switch (kind_) {
    case Kind::osc:
      return 1.0 / std::sqrt(k_ / m_);
    case Kind::real2:
      return 1.0 / std::max(std::abs(r1_), std::abs(r2_));
    case Kind::drift_damped:
      return 1.0 / s_;
    case Kind::drift_free:
      return fallback_;
    }
    return fallback_;
  }

private:
  enum class Kind { osc, real2, drift_damped, drift_free };
  Kind kind_{};
  double m_, beta_, k_, F_, d0_, v0_, fallback_;
  double deq_ = 0, A_ = 0, B_ = 0, gam_ = 0, w_ = 0, r1_ = 0, r2_ = 0;
  double s_ = 0, u_ = 0, W_ = 0, alpha_ = 0;
};

// First time in (0, t_max] where g = ca d + cb v + cc crosses 0 in direction dir
// (-1: from > 0 to < 0, +1: from < 0 to > 0); +inf if none.
double first_crossing(const LinSeg& s, double ca, double cb, double cc, int dir, double t_max) {
  auto g = [&](double t) { return s.g(ca, cb, cc, t); };
  auto crosses = [dir](double lo, double hi) {
    // strict sign change: an asymptotic approach that underflows to (-)0 is not a crossing
    return dir < 0 ? (lo > 0 && hi < 0) : (lo < 0 && hi > 0);
  };
  if (!(t_max > 0)) return kInf;
  double tl = 0, gl = g(0);
  for (long it = 0;; ++it) {
    if (it > 10'000'000) throw std::runtime_error("collide_analytic: root scan did not end");
    const double tc = s.next_critical(ca, cb, tl);
    if (std::isinf(tc)) break;
    const double th = std::min(tc, t_max);
    const double gh = g(th);
    if (crosses(gl, gh)) return detail::brent_root(g, tl, th, gl, gh);
    if (th >= t_max) return kInf;
    if (s.no_root_after(ca, cb, cc, th)) return kInf;
    tl = th;
    gl = gh;
  }
  // Tail: g is monotone on [tl, inf).
  double step = s.scale();
  double pt = tl, pg = gl;
  for (int j = 0; j < 400; ++j) {
    const double th = std::min(tl + step, t_max);
    const double gh = g(th);
    if (crosses(pg, gh)) return detail::brent_root(g, pt, th, pg, gh);
    if (th >= t_max) return kInf;
    if (dir < 0 ? !(gh < pg) : !(gh > pg)) return kInf;  // moving away from the crossing
    pt = th;
    pg = gh;
    step *= 2;
  }
  return kInf;
}

struct EvSpec {
  double ca, cb, cc;
  int dir;
  detail::Ev kind;
};

struct SegRec {
  LinSeg seg;
  double t0, t1;
  double fa, fb, fc;  // f_n = fa d + fb v + fc on this segment
};

}  // namespace

CollisionResult collide_analytic(const Law& law, double v0, const CollisionOptions& opt) {
  validate(law, true);
  if (law.n != 1.0 || chi_of(law) != 1.0)
    throw std::invalid_argument("collide_analytic: needs n = chi = 1");
  if (!(v0 > 0) || !std::isfinite(v0))
    throw std::invalid_argument("collide_analytic: v0 must be > 0");
  if (!opt.stop_when_stuck && !(opt.t_end > 0))
    throw std::invalid_argument("collide_analytic: stop_when_stuck = false needs t_end > 0");

  using detail::Ev;
  const double m = law.mass_star, k1 = law.k1, k2 = law.k2, f0 = law.f0, kadh = law.kadh;
  const double beta = damping_coefficient(law);
  const double lam = lambda_p(law);
  const bool clamp = clamp_active(law);
  const double T1 = detail::k1_time_scale(law, v0);
  const double t_bound = collision_time_bound(law, v0);

  CollisionResult res;
  detail::Mode mode{Branch::load, false};
  double t = 0, d = 0, v = v0, dp = 0;
  double t_limit = t_bound;
  bool separated = false, stop = false;
  res.max_overlap = 0;
  res.max_force = f0 + beta * v0;
  std::vector<SegRec> recs;

  for (int nseg = 0; !stop; ++nseg) {
    if (nseg > 100000) throw std::runtime_error("collide_analytic: too many segments");
    if (d <= 0 && t > 0) {
      separated = true;
      break;
    }
    // ODE and force functional of this mode.
    double k, F, fa, fc;
    switch (mode.br) {
    case Branch::load:
      k = k1;
      F = -f0;
      fa = k1;
      fc = f0;
      break;
    case Branch::unload:
      k = k2;
      F = -f0 + k2 * dp;
      fa = k2;
      fc = f0 - k2 * dp;
      break;
    default:
      k = -kadh;
      F = -f0;
      fa = -kadh;
      fc = f0;
      break;
    }
    const LinSeg seg =
        mode.clamped ? LinSeg(m, 0.0, 0.0, 0.0, d, v, T1) : LinSeg(m, beta, k, F, d, v, T1);
    const double nfa = mode.clamped ? 0 : fa, nfb = mode.clamped ? 0 : beta,
                 nfc = mode.clamped ? 0 : fc;

    std::vector<EvSpec> evs;
    evs.push_back({1, 0, 0, -1, Ev::separation});
    switch (mode.br) {
    case Branch::load:
      evs.push_back({0, 1, 0, -1, Ev::to_unload});
      break;
    case Branch::unload:
      // dp = 0 (k1 = k2): the k2 line meets the adhesive branch only at delta = 0 = separation.
      if (dp > 0) evs.push_back({k2 + kadh, 0, -k2 * dp, -1, Ev::to_adhesive});
      evs.push_back({k2 - k1, 0, -k2 * dp, +1, Ev::to_load});
      evs.push_back({0, 1, 0, +1, Ev::turn});
      break;
    default:
      evs.push_back({0, 1, 0, +1, Ev::reload});
      break;
    }
    if (clamp) {
      if (!mode.clamped)
        evs.push_back({fa, beta, fc, -1, Ev::clamp_on});
      else
        evs.push_back({fa, beta, fc, +1, Ev::clamp_off});
    }

    const double horizon = t_limit - t;
    double tau = kInf;
    Ev which = Ev::separation;
    for (const auto& e : evs) {
      const double te = first_crossing(seg, e.ca, e.cb, e.cc, e.dir, horizon);
      if (te < tau) {  // strict: earlier entries (separation first) win ties
        tau = te;
        which = e.kind;
      }
    }
    const bool timed_out = std::isinf(tau);
    if (timed_out) tau = std::max(horizon, 0.0);

    // Maxima over [0, tau].
    auto track = [&](double s) {
      const Kin q = seg.at(s);
      res.max_overlap = std::max(res.max_overlap, q.d);
      res.max_force = std::max(res.max_force, nfa * q.d + nfb * q.v + nfc);
    };
    track(0);
    for (double s = seg.next_critical(1, 0, 0); s < tau; s = seg.next_critical(1, 0, s))
      track(s);
    for (double s = seg.next_critical(nfa, nfb, 0); s < tau; s = seg.next_critical(nfa, nfb, s))
      track(s);
    track(tau);

    const Kin q = seg.at(tau);
    res.segments.push_back({mode.br, mode.clamped, t, t + tau});
    if (opt.want_trajectory) recs.push_back({seg, t, t + tau, nfa, nfb, nfc});
    t += tau;
    d = q.d;
    v = q.v;

    if (timed_out) {
      if (!res.stuck) res.stuck = true;  // never separated within the bound
      break;
    }
    const detail::EventEffect fx = detail::apply_event(which, mode);
    if (fx.at_rest) v = 0;
    if (fx.virgin_update) dp = lam * d;
    if (fx.adhesive_update) dp = d + (kadh / k2) * d;
    if (fx.separated) separated = stop = true;
    if (fx.stuck) {
      res.stuck = true;
      if (!opt.stop_when_stuck) t_limit = opt.t_end;
      stop = opt.stop_when_stuck || t >= t_limit;
    }
  }
  detail::set_outcome(res, separated, t, -v / v0);

  if (opt.want_trajectory && !recs.empty()) {
    res.trajectory_time = detail::sample_times(res.end_time, opt.samples);
    std::size_t j = 0;
    for (double ts : res.trajectory_time) {
      while (j + 1 < recs.size() && ts > recs[j].t1)
        ++j;
      const auto& r = recs[j];
      const Kin k = r.seg.at(std::clamp(ts - r.t0, 0.0, r.t1 - r.t0));
      res.trajectory.push_back({k.d, k.v, r.fa * k.d + r.fb * k.v + r.fc});
    }
  }
  return res;
}

}  // namespace demkit::oracles
