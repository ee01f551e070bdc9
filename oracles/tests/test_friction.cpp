// Tangential stick–slip and rolling spin-down closed forms (SPEC §2, §3).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "demkit/oracles/closed_forms.hpp"
#include "demkit/oracles/path.hpp"

using namespace demkit::oracles;

namespace {
Law law() {  // the ESKAL set with kadh = 500 N/m
  return {
      .k1 = 1000, .k2 = 3500, .f0 = -0.003, .kadh = 500, .chi = 1, .e = 0.4, .mass_star = 2.618e-6};
}
}  // namespace

TEST(Friction, LimitNames) {
  EXPECT_STREQ(friction_limit_name(FrictionLimit::eq13), "eq13");
  EXPECT_STREQ(friction_limit_name(FrictionLimit::total_normal), "total-normal");
  EXPECT_STREQ(friction_limit_name(FrictionLimit::positive_normal), "positive-normal");
}

TEST(Friction, StickSlipOnVirginBranch) {
  const Law l = law();
  const double d = 1e-5, mu = 0.5, kt = 2.0 / 7.0 * 1000;
  const double fh = -0.003 + 1000 * d;  // virgin loading to d
  const auto a = stick_slip(l, kt, mu, fh, d, FrictionLimit::eq13);
  // eq13: mu |f_hys + kadh d - f0| = mu (k1 d + kadh d)
  EXPECT_NEAR(a.limit, mu * (1000 * d + 500 * d), 1e-16);
  EXPECT_NEAR(a.slip_onset, a.limit / kt, 1e-20);
  EXPECT_EQ(a.sliding_force, a.limit);
  const auto b = stick_slip(l, kt, mu, fh, d, FrictionLimit::total_normal);
  EXPECT_NEAR(b.limit, mu * std::abs(fh), 1e-16);  // f_n = f_hys at rest
  EXPECT_GT(a.limit, b.limit);                     // the adhesive terms enlarge the eq13 limit
  // force along the displacement: spring, then constant sliding force
  EXPECT_NEAR(stick_slip_force(a, kt, 0.5 * a.slip_onset), -0.5 * a.limit, 1e-16);
  EXPECT_NEAR(stick_slip_force(a, kt, a.slip_onset), -a.limit, 1e-16);
  EXPECT_EQ(stick_slip_force(a, kt, 3 * a.slip_onset), -a.limit);
  EXPECT_EQ(stick_slip_force(a, kt, -3 * a.slip_onset), a.limit);
  // dashpot while sticking only
  const double bt = tangential_damping_coefficient(l, kt);
  EXPECT_NEAR(bt,
              std::sqrt(4 * 2.618e-6 * kt / (1 + std::pow(std::numbers::pi / std::log(0.4), 2))),
              1e-18);
  EXPECT_NEAR(stick_slip_force(a, kt, 0.5 * a.slip_onset, bt, 0.01), -(0.5 * a.limit + bt * 0.01),
              1e-16);
  EXPECT_EQ(stick_slip_force(a, kt, 2 * a.slip_onset, bt, 0.01), -a.limit);
}

TEST(Friction, Eq13LimitVanishesOnAdhesiveBranch) {
  const Law l = law();
  PathState s;
  path_step(l, s, 1e-5);
  const auto p = path_step(l, s, 1e-6);  // deep unload: adhesive branch
  ASSERT_EQ(p.branch, Branch::adhesive);
  const auto a = stick_slip(l, 285.7, 0.5, p.f_hys, 1e-6, FrictionLimit::eq13);
  EXPECT_NEAR(a.limit, 0.0, 1e-18);
  EXPECT_NEAR(a.slip_onset, 0.0, 1e-18);
  const auto b = stick_slip(l, 285.7, 0.5, p.f_hys, 1e-6, FrictionLimit::total_normal);
  EXPECT_NEAR(b.limit, 0.5 * std::abs(p.f_hys), 1e-18);
  EXPECT_GT(b.limit, 0);
  // positive-normal: a contact in net tension (f_n = f_hys < 0 at rest) has no friction
  const auto c = stick_slip(l, 285.7, 0.5, p.f_hys, 1e-6, FrictionLimit::positive_normal);
  EXPECT_EQ(c.limit, 0.0);
  EXPECT_EQ(c.slip_onset, 0.0);
}

// positive-normal on a compressive contact is the total-normal limit mu f_n; on the unloading
// line in tension (SPEC §1: f_n = f0 + k2 (delta - delta_p) < 0, delta_p = (1 - k1/k2) delta_max)
// it is 0 where eq13 keeps mu (k2 (delta - delta_p) + kadh delta) > 0.
TEST(Friction, PositiveNormalLimit) {
  const Law l = law();
  const double mu = 0.5, kt = 285.7;
  const double fh = -0.003 + 1000 * 1e-5;  // virgin loading to 10 um: 7 mN
  EXPECT_NEAR(stick_slip(l, kt, mu, fh, 1e-5, FrictionLimit::positive_normal).limit, mu * fh,
              1e-16);
  PathState s;
  path_step(l, s, 1e-5);
  const auto p = path_step(l, s, 7.5e-6);
  ASSERT_EQ(p.branch, Branch::unload);
  const double dp = (1 - 1000.0 / 3500.0) * 1e-5;
  EXPECT_NEAR(p.f_hys, -0.003 + 3500 * (7.5e-6 - dp), 1e-15);
  ASSERT_LT(p.f_hys, 0);
  EXPECT_EQ(stick_slip(l, kt, mu, p.f_hys, 7.5e-6, FrictionLimit::positive_normal).limit, 0.0);
  EXPECT_NEAR(stick_slip(l, kt, mu, p.f_hys, 7.5e-6, FrictionLimit::eq13).limit,
              mu * (3500 * (7.5e-6 - dp) + 500 * 7.5e-6), 1e-15);
}

TEST(Friction, RollingSpinDown) {
  const double I = 2.0 / 5.0 * 5.236e-6 * 0.25e-6, w0 = 30.0, fh = 0.01, R = 0.5e-3, mur = 0.001;
  const auto r = rolling_spin_down(mur, fh, R, I, w0);
  EXPECT_NEAR(r.torque, mur * fh * R, 1e-22);
  EXPECT_NEAR(r.time_to_rest, I * w0 / (mur * fh * R), 1e-12 * r.time_to_rest);
  EXPECT_NEAR(r.angle_to_rest, 0.5 * w0 * r.time_to_rest, 1e-12 * r.angle_to_rest);
  EXPECT_NEAR(r.spin(0.5 * r.time_to_rest), 0.5 * w0, 1e-12);
  EXPECT_EQ(r.spin(r.time_to_rest), 0.0);
  EXPECT_EQ(r.spin(10 * r.time_to_rest), 0.0);            // the torque never reverses the spin
  const auto n = rolling_spin_down(mur, -fh, R, I, -w0);  // |f_hys|, sign of w0 kept
  EXPECT_NEAR(n.time_to_rest, r.time_to_rest, 1e-15);
  EXPECT_NEAR(n.spin(0.25 * n.time_to_rest), -0.75 * w0, 1e-12);
  const auto z = rolling_spin_down(mur, 0.0, R, I, w0);
  EXPECT_TRUE(std::isinf(z.time_to_rest));
  EXPECT_EQ(z.spin(1.0), w0);
  EXPECT_EQ(rolling_spin_down(mur, fh, R, I, 0.0).spin(0.0), 0.0);
}
