// Capture velocity: bisection on the collision oracles against the energy-balance closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "demkit/oracles/capture.hpp"
#include "demkit/oracles/closed_forms.hpp"
#include "demkit/oracles/collision.hpp"
#include "test_laws.hpp"

using namespace demkit::oracles;
using namespace demkit::oracles::test;

// e = 1, n = 1: v_c = (2|f0|/a) sqrt((k1 - a)/m*), a = k1^2/k2 - kadh (k2-k1)^2/(k2 (k2+kadh)).
// Values (recorded): ESKAL set f0 = -3 mN, k2 = 3.5 kN/m, kadh = 0: v_c = 0.34687296755 m/s;
// with kadh = 500 N/m: a = 62.5 N/m, v_c = 1.8166532917929 m/s.
TEST(Capture, BisectionAgreesWithClosedForm) {
  struct C {
    double k2, f0, kadh;
  };
  for (const C c : {C{3500, -0.003, 0}, C{3500, -0.003, 500}, C{1250, -0.002, 100},
                    C{10000, -0.05, 0}, C{100000, -0.003, 10}, C{2000, -0.0005, 1000}}) {
    SCOPED_TRACE(c.k2 + c.kadh);
    const Law l = linear_law(c.k2, c.f0, c.kadh, 1.0);
    const auto cf = capture_velocity_closed_form(l);
    ASSERT_TRUE(cf.has_value());
    ASSERT_TRUE(std::isfinite(*cf));
    const double vb = capture_velocity(l, 1e-12);
    EXPECT_NEAR(vb, *cf, 1e-9 * *cf);
    // just below sticks, just above separates (the restitution tends to 0 at the boundary)
    EXPECT_TRUE(collide(l, *cf * (1 - 1e-6)).stuck);
    const auto above = collide(l, *cf * (1 + 1e-6));
    ASSERT_FALSE(above.stuck);
    EXPECT_LT(above.restitution, 1e-2);
  }
  const Law eskal = linear_law(3500, -0.003, 0, 1.0);
  const double a = 1000.0 * 1000.0 / 3500.0;
  EXPECT_NEAR(*capture_velocity_closed_form(eskal),
              2 * 0.003 / a * std::sqrt((1000 - a) / 2.618e-6), 1e-15);
  EXPECT_NEAR(*capture_velocity_closed_form(linear_law(3500, -0.003, 500, 1.0)), 1.8166532917929,
              1e-12);
}

TEST(Capture, ClosedFormDomain) {
  EXPECT_FALSE(capture_velocity_closed_form(linear_law(3500, -0.003, 0, 0.4)).has_value());
  Law nl = linear_law(3500, -0.003, 0, 1.0);
  nl.n = 1.5;
  nl.chi = 1.5;
  EXPECT_FALSE(capture_velocity_closed_form(nl).has_value());
  // conservative law (k1 = k2): every joule comes back, nothing sticks
  EXPECT_EQ(*capture_velocity_closed_form(linear_law(1000, -0.003, 500, 1.0)), 0.0);
  // a <= 0 (adhesive branch stronger than the elastic return): everything sticks
  EXPECT_TRUE(std::isinf(*capture_velocity_closed_form(linear_law(3500, -0.003, 1e5, 1.0))));
}

TEST(Capture, NothingSticksReturnsZero) {
  EXPECT_EQ(capture_velocity(linear_law(3500, 0, 0, 1.0)), 0.0);  // Walton–Braun, no adhesion
  EXPECT_EQ(capture_velocity(linear_law(1000, -0.003, 500, 1.0)), 0.0);  // elastic with pull-off
  Law lim = linear_law(3500, 0, 0, 0.4);
  lim.limit_force = true;
  EXPECT_EQ(capture_velocity(lim), 0.0);
}

TEST(Capture, EverythingSticksThrows) {
  EXPECT_THROW(capture_velocity(linear_law(3500, -0.003, 1e5, 1.0)), std::domain_error);
  // f0 = kadh = 0 with viscous tension and heavy damping: the plateau creep never ends
  EXPECT_THROW(capture_velocity(linear_law(100000, 0, 0, 0.1)), std::domain_error);
}

TEST(Capture, DampingRaisesCaptureVelocity) {
  const double v1 = capture_velocity(linear_law(3500, -0.003, 0, 1.0));
  const double v9 = capture_velocity(linear_law(3500, -0.003, 0, 0.9));
  const double v5 = capture_velocity(linear_law(3500, -0.003, 0, 0.5));
  EXPECT_GT(v9, v1);
  EXPECT_GT(v5, v9);
  // the bisection brackets the boundary of collide()
  EXPECT_TRUE(collide(linear_law(3500, -0.003, 0, 0.9), v9).stuck);
  EXPECT_FALSE(collide(linear_law(3500, -0.003, 0, 0.9), v9 * (1 + 1e-9)).stuck);
}

TEST(Capture, NonlinearByOdeint) {
  Law l = linear_law(3500, -0.003, 0, 1.0);
  l.n = 1.5;
  l.chi = 1.5;
  l.k1 = 1000 / std::sqrt(1e-5);
  l.k2 = 3.5 * l.k1;
  const double vc = capture_velocity(l, 1e-8);
  EXPECT_GT(vc, 0);
  EXPECT_TRUE(collide(l, vc).stuck);
  EXPECT_FALSE(collide(l, vc * (1 + 1e-7)).stuck);
  // e = 1 closed loop: at v_c the returned energy vanishes, E_in - D(delta_max) = 0, with
  // delta_max from E_in = f0 d + k1 d^2.5/2.5 (solved here by bisection) and D in closed form.
  const double Ein = 0.5 * l.mass_star * vc * vc;
  double lo = 0, hi = 1e-3;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (l.f0 * mid + l.k1 * std::pow(mid, 2.5) / 2.5 < Ein ? lo : hi) = mid;
  }
  EXPECT_NEAR(cycle_dissipation(l, lo), Ein, 1e-6 * Ein);
}
