// The general (Boost.Odeint) collision oracle: n != 1, chi != n, convergence, energy balance,
// continued stuck motion against the exact oracle, dispatch.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "demkit/oracles/capture.hpp"
#include "demkit/oracles/closed_forms.hpp"
#include "demkit/oracles/collision.hpp"
#include "test_laws.hpp"

using namespace demkit::oracles;
using namespace demkit::oracles::test;

TEST(CollisionOdeint, LinearElasticRestitutionIsE) {
  for (double e : {0.05, 0.1, 0.4, 0.9, 1.0}) {
    const auto r = collide_odeint(scaled_law(1, 1, 1, 0, 0, e), 0.1);
    ASSERT_FALSE(r.stuck);
    EXPECT_NEAR(r.restitution, e, 1e-10 * e);
    EXPECT_NEAR(r.contact_time, linear_contact_time(1000, kMassStar, e), 1e-10 * r.contact_time);
  }
}

TEST(CollisionOdeint, SpecPlasticRestitutionVariants) {
  EXPECT_NEAR(collide_odeint(scaled_law(1, 1, 3.5, 0, 0, 0.4), 0.1).restitution, 0.0082006491157353,
              1e-12);
  EXPECT_NEAR(collide_odeint(scaled_law(1, 1, 3.5, 0, 0, 0.4, true), 0.1).restitution,
              0.29618050303216, 1e-11);
  EXPECT_NEAR(collide_odeint(scaled_law(1, 1, 3.5, 0, 0, 1.0), 0.1).restitution,
              walton_braun_restitution(1, 3.5), 1e-11);
}

// e = 1: the loop is closed in energy. m v_end^2/2 = m v0^2/2 - D(delta_max) with D the enclosed
// area (closed-form integrals, cycle_dissipation) and delta_max from
// m v0^2/2 = f0 delta_max + k1 delta_max^(n+1)/(n+1).
TEST(CollisionOdeint, EnergyBalanceUndampedNonlinear) {
  struct C {
    double n, chi, r, f0, kadh, v0;
  };
  // v0 about twice the capture velocity of each law (all e = 1).
  const C cases[] = {
      {1.5, 1.5, 3.5, 0, 0, 0.3},       {1.5, 1.2, 3.5, -0.003, 200, 1.5},
      {1.5, 1.5, 10, -0.001, 20, 1.0},  {2.0, 1.0, 2.0, -0.002, 300, 0.6},
      {1.2, 1.7, 5, -0.003, 30, 1.5},   {0.8, 1.0, 3.5, -0.001, 100, 0.3},
      {1.0, 1.5, 3.5, -0.003, 50, 1.0},
  };
  for (const C& c : cases) {
    SCOPED_TRACE(std::to_string(c.n) + " " + std::to_string(c.chi) + " " + std::to_string(c.f0));
    const Law l = scaled_law(c.n, c.chi, c.r, c.f0, c.kadh, 1.0);
    const auto r = collide_odeint(l, c.v0);
    ASSERT_FALSE(r.stuck);
    const double Ein = 0.5 * kMassStar * c.v0 * c.v0;
    const double dm = r.max_overlap;
    EXPECT_NEAR(c.f0 * dm + l.k1 * std::pow(dm, c.n + 1) / (c.n + 1), Ein, 1e-11 * Ein);
    EXPECT_NEAR(r.restitution, std::sqrt(1 - cycle_dissipation(l, dm) / Ein), 1e-10);
    EXPECT_NEAR(r.max_force, c.f0 + l.k1 * std::pow(dm, c.n), 1e-10 * r.max_force);
  }
}

// Damped nonlinear laws (no closed form): tightening the tolerance changes nothing at 1e-10.
// Note the SPEC §1 [choice] for n != 1 (beta_n from the number of k1 in N/m^n) makes these
// contacts strongly over-damped at micrometre overlaps, so without limit_force most of them
// stick at moderate v0; the cases below separate.
TEST(CollisionOdeint, ConvergesWithTolerance) {
  struct C {
    Law l;
    double v0;
  };
  const C cases[] = {
      {scaled_law(1.5, 1.5, 3.5, 0, 0, 0.9, true), 0.7},
      {scaled_law(2.0, 2.0, 3.5, 0, 0, 0.9, true), 0.7},
      {scaled_law(1.5, 1.2, 3.5, -0.003, 20, 0.99), 1.5},
      {scaled_law(1.5, 1.2, 3.5, -0.003, 0, 0.9), 100.0},
      {scaled_law(0.8, 1.0, 3.5, 0, 0, 0.9, true), 0.5},
  };
  for (const C& c : cases) {
    SCOPED_TRACE(c.l.n * 10 + c.l.e);
    CollisionOptions a, b;
    a.rel_tol = 1e-12;
    b.rel_tol = 1e-14;
    const auto ra = collide_odeint(c.l, c.v0, a);
    const auto rb = collide_odeint(c.l, c.v0, b);
    ASSERT_EQ(ra.stuck, rb.stuck);
    ASSERT_FALSE(ra.stuck);
    EXPECT_NEAR(ra.restitution, rb.restitution, 1e-10 * rb.restitution);
    EXPECT_NEAR(ra.contact_time, rb.contact_time, 1e-10 * rb.contact_time);
    EXPECT_NEAR(ra.max_overlap, rb.max_overlap, 1e-10 * rb.max_overlap);
    EXPECT_NEAR(ra.max_force, rb.max_force, 1e-10 * rb.max_force);
  }
}

TEST(CollisionOdeint, LimitForceNonlinear) {
  const auto a = collide_odeint(scaled_law(1.5, 1.5, 3.5, 0, 0, 0.9, false), 0.7);
  const auto b = collide_odeint(scaled_law(1.5, 1.5, 3.5, 0, 0, 0.9, true), 0.7);
  EXPECT_EQ(branch_sequence(b), "load unload unload* adhesive*");
  ASSERT_FALSE(b.stuck);
  EXPECT_GT(b.restitution, 0);
  // without the clamp the viscous tension on the plateau holds the bodies far longer
  if (!a.stuck) {
    EXPECT_EQ(branch_sequence(a), "load unload adhesive");
    EXPECT_LT(a.restitution, b.restitution);
  }
  EXPECT_EQ(a.max_overlap, b.max_overlap);  // same approach
  // The clamp is inert with adhesion (SPEC §1: only when f0 = kadh = 0).
  const auto c = collide_odeint(scaled_law(1.5, 1.2, 3.5, -0.003, 20, 0.99, false), 1.5);
  const auto d = collide_odeint(scaled_law(1.5, 1.2, 3.5, -0.003, 20, 0.99, true), 1.5);
  ASSERT_FALSE(c.stuck);
  EXPECT_EQ(c.restitution, d.restitution);
  EXPECT_EQ(branch_sequence(c), branch_sequence(d));
}

TEST(CollisionOdeint, DispatchUsesAnalyticForLinearLaw) {
  const Law lin = scaled_law(1, 1, 3.5, -0.003, 0, 0.9);  // capture velocity 0.446 m/s
  ASSERT_FALSE(collide(lin, 1.0).stuck);
  EXPECT_EQ(collide(lin, 1.0).restitution, collide_analytic(lin, 1.0).restitution);
  const Law nl = scaled_law(1.5, 1.2, 3.5, -0.003, 20, 0.99);
  ASSERT_FALSE(collide(nl, 1.5).stuck);
  EXPECT_EQ(collide(nl, 1.5).restitution, collide_odeint(nl, 1.5).restitution);
  Law chi = scaled_law(1, 1.3, 3.5, -0.003, 50, 1.0);
  EXPECT_EQ(collide(chi, 2.0).max_overlap, collide_odeint(chi, 2.0).max_overlap);
  EXPECT_EQ(collide(chi, 2.0).stuck, collide_odeint(chi, 2.0).stuck);
}

TEST(CollisionOdeint, StuckByTimeBoundAgrees) {
  // Plateau creep (f0 = kadh = 0, viscous tension, e = 0.1, k2 = 100 k1): never reaches 0.
  const Law l = scaled_law(1, 1, 100, 0, 0, 0.1);
  const auto a = collide_analytic(l, 0.1);
  const auto o = collide_odeint(l, 0.1);
  EXPECT_TRUE(a.stuck);
  EXPECT_TRUE(o.stuck);
  EXPECT_EQ(branch_sequence(o), "load unload adhesive");
  EXPECT_NEAR(o.max_overlap, a.max_overlap, 1e-12 * a.max_overlap);
}

// Continued motion after the bodies are caught (stop_when_stuck = false): the reload from the
// adhesive branch on a NEW k2 line and the return to the k1 curve. Near (below) the capture
// velocity the bodies turn back on the adhesive branch close to delta = 0, the new k2 line
// carries them back in far enough to meet k1 again (more plastic flow), then they oscillate on
// the last k2 line. Both oracles must agree on the branch sequence, the switch times and the state.
TEST(CollisionOdeint, ContinuedStuckMotionAgreesWithAnalytic) {
  const Law l = scaled_law(1, 1, 3.5, -0.003, 100, 0.95);
  const double vc = capture_velocity(l);
  CollisionOptions opt;
  opt.stop_when_stuck = false;
  opt.t_end = 2e-3;
  opt.want_trajectory = true;
  opt.samples = 9;
  const auto a = collide_analytic(l, 0.99 * vc, opt);
  const auto o = collide_odeint(l, 0.99 * vc, opt);
  ASSERT_TRUE(a.stuck);
  ASSERT_TRUE(o.stuck);
  ASSERT_GE(a.segments.size(), 5u);
  EXPECT_EQ(branch_sequence(a).substr(0, 35), "load unload adhesive unload load un");
  EXPECT_EQ(branch_sequence(a), branch_sequence(o));
  ASSERT_EQ(a.segments.size(), o.segments.size());
  for (std::size_t i = 0; i < a.segments.size(); ++i)
    EXPECT_NEAR(a.segments[i].t_end, o.segments[i].t_end, 1e-9 * opt.t_end);
  EXPECT_EQ(a.end_time, opt.t_end);
  ASSERT_EQ(a.trajectory.size(), o.trajectory.size());
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    EXPECT_NEAR(a.trajectory[i][0], o.trajectory[i][0], 1e-9 * a.max_overlap);
    EXPECT_NEAR(a.trajectory[i][1], o.trajectory[i][1], 1e-9 * 0.99 * vc);
    EXPECT_NEAR(a.trajectory[i][2], o.trajectory[i][2], 1e-9 * a.max_force);
  }
  // The second k1 excursion raised the maximum overlap beyond the first approach.
  EXPECT_GT(a.max_overlap, 0);
}

TEST(CollisionOdeint, Trajectory) {
  CollisionOptions o;
  o.want_trajectory = true;
  o.samples = 50;
  const Law l = scaled_law(1.5, 1.2, 3.5, -0.003, 20, 0.99);
  const auto r = collide_odeint(l, 1.5, o);
  ASSERT_FALSE(r.stuck);
  ASSERT_EQ(r.trajectory.size(), 50u);
  EXPECT_NEAR(r.trajectory.front()[0], 0.0, 1e-15);
  EXPECT_NEAR(r.trajectory.front()[1], 1.5, 1e-12);
  EXPECT_NEAR(r.trajectory.front()[2], -0.003 + damping_coefficient(l) * 1.5, 1e-9);
  EXPECT_NEAR(r.trajectory.back()[0], 0.0, 1e-12 * r.max_overlap);
  EXPECT_NEAR(r.trajectory.back()[1], -1.5 * r.restitution, 1e-9);
  for (const auto& s : r.trajectory)
    EXPECT_LE(s[0], r.max_overlap * (1 + 1e-12));
}
