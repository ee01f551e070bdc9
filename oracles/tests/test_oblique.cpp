// Oblique-impact oracle (stick–slip, spin) against closed forms and conservation laws.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "demkit/oracles/closed_forms.hpp"
#include "demkit/oracles/oblique.hpp"

using namespace demkit::oracles;

namespace {

// Chung & Ooi test 4 material: aluminium oxide sphere on a rigid plane.
constexpr double kR = 2.5e-3, kRho = 4000, kE = 3.8e11, kNu = 0.23;
const double kMass = kRho * 4.0 / 3.0 * std::numbers::pi * kR * kR * kR;
const double kInertia = 0.4 * kMass * kR * kR;

ObliqueLaw hm_wall(double e, double mu) {
  ObliqueLaw l;
  l.kind = ObliqueLaw::Kind::hertz_mindlin;
  l.E_star = kE / (1 - kNu * kNu);              // rigid wall
  l.G_star = kE / (2 * (1 + kNu)) / (2 - kNu);  // 1/G* = (2 - nu)/G
  l.R_star = kR;
  l.e = e;
  l.mu = mu;
  return l;
}

ObliqueImpact sphere(double vn, double vt, double w, double lever = 1) {
  ObliqueImpact i;
  i.mass = kMass;
  i.inertia = kInertia;
  i.radius = kR;
  i.lever_fraction = lever;
  i.v_normal = vn;
  i.v_tangent = vt;
  i.omega = w;
  return i;
}

// int_0^tc delta F_el dt of an undamped Hertz impact = m int delta'^2 dt
//   = 2 m v0 delta_max int_0^1 sqrt(1 - x^(5/2)) dx = 2 m v0 delta_max (2/5) B(2/5, 3/2).
double hertz_delta_force_integral(double E_star, double R, double m, double v0) {
  const double dmax = hertz_impact(E_star, R, m, v0).max_overlap;
  const double B = std::tgamma(0.4) * std::tgamma(1.5) / std::tgamma(1.9);
  return 2 * m * v0 * dmax * 0.4 * B;
}

}  // namespace

// Gross sliding, e = 1, contact point at R - delta: rigid-body impulses J_n = 2 m v_n, friction
// mu J_n, angular impulse mu (R J_n - int delta F_el dt) (closed form above).
TEST(Oblique, GrossSlidingUndampedMatchesImpulseClosedForm) {
  const double vn = 3.9, mu = 0.092;
  for (double vt : {3.5, 5.0, -4.0}) {  // x = 3.5 mu (1 + e) v_n / v_t < 1: no sticking
    const auto law = hm_wall(1.0, mu);
    const auto r = oblique_impact(law, sphere(vn, vt, 0));
    const double s = vt > 0 ? 1 : -1;
    const double Jn = 2 * kMass * vn;
    const double D = hertz_delta_force_integral(law.E_star, kR, kMass, vn);
    EXPECT_TRUE(r.starts_sliding);
    EXPECT_TRUE(r.events.empty()) << "slides throughout";
    EXPECT_NEAR(r.v_normal, vn, 1e-9 * vn);
    EXPECT_NEAR(r.v_tangent, vt - s * mu * Jn / kMass, 1e-9 * vn);
    EXPECT_NEAR(r.omega, -s * mu * (kR * Jn - D) / kInertia,
                1e-8 * std::abs(mu * kR * Jn / kInertia));
    EXPECT_NEAR(r.contact_time, hertz_impact(law.E_star, kR, kMass, vn).contact_time,
                1e-8 * r.contact_time);
  }
}

// Gross sliding with damping (e = 0.5), constant lever R: int F_el dt = m (1 + e_n) v_n exactly
// (the dashpot force is the time derivative of a function of delta that vanishes at both ends),
// e_n from the normal oracle.
TEST(Oblique, GrossSlidingDampedMatchesImpulseClosedForm) {
  const double vn = 1.0, vt = 4.0, mu = 0.2, e = 0.5;
  const auto law = hm_wall(e, mu);
  const auto r = oblique_impact(law, sphere(vn, vt, 0, 0.0));
  const auto nrm = hertz_mindlin_collision(law.E_star, kR, kMass, e, vn);
  const double Jn = kMass * (1 + nrm.restitution) * vn;
  EXPECT_NEAR(r.v_normal, nrm.restitution * vn, 1e-9);
  EXPECT_NEAR(r.v_tangent, vt - mu * Jn / kMass, 1e-9);
  EXPECT_NEAR(r.omega, -mu * kR * Jn / kInertia, 1e-9 * mu * kR * Jn / kInertia);
  EXPECT_NEAR(r.contact_time, nrm.contact_time, 1e-8 * nrm.contact_time);
}

namespace {
// Linear normal spring (EEPA n = 1, k1 = k2, f0 = 0) with a constant tangential spring kt and
// a Coulomb limit too large to be reached: with the lever fixed at R the contact-point slip s
// obeys m_t s'' = -kt s - beta_t s', m_t = 1/(1/m + R^2/I), while the normal motion is the damped
// linear oscillator of contact time pi/omega_d. Closed form of s'(tc), Delta v_t, Delta omega.
struct LinearStick {
  double slip_final, dv, dw, tc;
};
LinearStick linear_stick(double k1, double kt, double e, double s0) {
  const double m = kMass, I = kInertia, R = kR;
  const double le = std::log(e);
  const double c = e == 1 ? 0.0 : 1.0 / (1.0 + std::numbers::pi * std::numbers::pi / (le * le));
  const double bn = std::sqrt(4 * m * k1 * c), bt = std::sqrt(4 * m * kt * c);
  const double wn = std::sqrt(k1 / m), an = bn / (2 * m);
  const double tc = std::numbers::pi / std::sqrt(wn * wn - an * an);
  const double mt = 1 / (1 / m + R * R / I);
  const double w0 = std::sqrt(kt / mt), a = bt / (2 * mt), wd = std::sqrt(w0 * w0 - a * a);
  const double s = s0 * std::exp(-a * tc) * std::sin(wd * tc) / wd;
  const double sd = s0 * std::exp(-a * tc) * (std::cos(wd * tc) - a / wd * std::sin(wd * tc));
  // impulse of f_t = -(kt s + beta_t s') = m_t s'' : int = m_t (s'(tc) - s0)
  const double J = mt * (sd - s0);
  (void)s;
  return {sd, J / m, R * J / I, tc};
}
ObliqueLaw linear_law(double k1, double kt, double e, double mu) {
  ObliqueLaw l;
  l.kind = ObliqueLaw::Kind::eepa_elastic;
  l.k1 = k1;
  l.kt = kt;
  l.n = 1;
  l.e = e;
  l.mu = mu;
  return l;
}
}  // namespace

TEST(Oblique, LinearSpringStickingMatchesTangentialOscillation) {
  const double k1 = 1e5, vn = 0.5, vt = 0.05;
  for (double kt_ratio : {2.0 / 7.0, 1.0, 0.1}) {
    for (double e : {1.0, 0.5}) {
      const double kt = kt_ratio * k1;
      const auto cf = linear_stick(k1, kt, e, vt);
      const auto r = oblique_impact(linear_law(k1, kt, e, 1e6), sphere(vn, vt, 0, 0.0));
      EXPECT_FALSE(r.starts_sliding);
      EXPECT_NEAR(r.contact_time, cf.tc, 1e-8 * cf.tc) << kt_ratio << " " << e;
      EXPECT_NEAR(r.surface_slip_final, cf.slip_final, 1e-8 * vt) << kt_ratio << " " << e;
      EXPECT_NEAR(r.v_tangent - vt, cf.dv, 1e-8 * vt) << kt_ratio << " " << e;
      EXPECT_NEAR(r.omega, cf.dw, 1e-8 * vt / kR) << kt_ratio << " " << e;
    }
  }
  // kt = 2/7 k1, e = 1: the tangential period equals the normal one; the slip reverses exactly.
  const auto r = oblique_impact(linear_law(k1, 2.0 / 7.0 * k1, 1.0, 1e6), sphere(vn, vt, 0, 0.0));
  EXPECT_NEAR(r.surface_slip_final, -vt, 1e-8 * vt);
}

// Stick then slip: a linear contact whose limit is reached mid-contact. At the located event the
// closed-form sticking solution must put |f_s| exactly on the limit: kt |s(t_ev)| = mu k1
// delta(t_ev).
TEST(Oblique, StickToSlipEventOnTheLimit) {
  const double k1 = 1e5, kt = k1, vn = 0.5, vt = 0.05, mu = 0.3;
  const auto r = oblique_impact(linear_law(k1, kt, 1.0, mu), sphere(vn, vt, 0, 0.0));
  ASSERT_FALSE(r.events.empty());
  ASSERT_TRUE(r.events.front().to_slip);
  const double t = r.events.front().t;
  const double wn = std::sqrt(k1 / kMass);
  const double mt = 1 / (1 / kMass + kR * kR / kInertia), wt = std::sqrt(kt / mt);
  const double delta = vn / wn * std::sin(wn * t), s = vt / wt * std::sin(wt * t);
  EXPECT_NEAR(r.events.front().delta, delta, 1e-9 * vn / wn);
  EXPECT_NEAR(kt * std::abs(s), mu * k1 * delta, 1e-8 * mu * k1 * vn / wn);
}

// Mirror symmetry and tolerance convergence in a stick–slip–stick case (Chung & Ooi test 4,
// 15 degrees: sticks, slides, sticks again).
TEST(Oblique, MirrorSymmetricAndConverged) {
  const double th = 15 * std::numbers::pi / 180, v = 3.9;
  const auto law = hm_wall(0.98, 0.092);
  const auto a = oblique_impact(law, sphere(v * std::cos(th), v * std::sin(th), 0));
  const auto b = oblique_impact(law, sphere(v * std::cos(th), -v * std::sin(th), 0));
  ObliqueOptions fine;
  fine.rel_tol = 1e-13;
  const auto c = oblique_impact(law, sphere(v * std::cos(th), v * std::sin(th), 0), fine);
  EXPECT_GE(a.events.size(), 2u);
  EXPECT_NEAR(a.v_tangent, -b.v_tangent, 1e-12 * v);
  EXPECT_NEAR(a.omega, -b.omega, 1e-12 * v / kR);
  EXPECT_NEAR(a.v_tangent, c.v_tangent, 1e-9 * v);
  EXPECT_NEAR(a.omega, c.omega, 1e-9 * v / kR);
}

// Curved target (a fixed sphere): frictionless and undamped, the force is central about the
// target's centre, so kinetic energy is conserved and the spin is untouched while the normal
// turns (and so changes the velocity along the initial tangent).
TEST(Oblique, CurvedTargetConservesEnergy) {
  ObliqueLaw law = hm_wall(1.0, 0.0);
  law.R_star = kR * 5 * kR / (6 * kR);
  auto imp = sphere(0.2, 1.5, 7.0, 0.5);
  imp.target_radius = 5 * kR;
  const auto r = oblique_impact(law, imp);
  const double v2 = 0.2 * 0.2 + 1.5 * 1.5,
               v2f = r.v_tangent * r.v_tangent + r.v_normal * r.v_normal;
  EXPECT_NEAR(v2f, v2, 1e-9 * v2);
  EXPECT_NEAR(r.omega, 7.0, 1e-12);
  EXPECT_GT(std::abs(r.v_tangent - 1.5), 1e-5)
      << "the normal turned: the tangential velocity changed";
}

TEST(Oblique, RejectsNonPhysicalInput) {
  EXPECT_THROW(oblique_impact(hm_wall(1.0, 0.1), sphere(-1, 0, 0)), std::invalid_argument);
  EXPECT_THROW(oblique_impact(hm_wall(0.0, 0.1), sphere(1, 0, 0)), std::invalid_argument);
  EXPECT_THROW(oblique_impact(linear_law(1e5, 0, 1, 0.3), sphere(1, 0, 0)), std::invalid_argument);
}
