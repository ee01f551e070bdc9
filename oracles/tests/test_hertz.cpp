// Hertz closed form and the damped Hertz–Mindlin wall impact (SPEC §4, §8).
#include <gtest/gtest.h>

#include <cmath>

#include "demkit/oracles/closed_forms.hpp"

using namespace demkit::oracles;

namespace {

// Paper wall contact: G_p = 1e7 Pa (SPEC [choice]), nu_p = 0.3, G_w = 1e10 Pa, nu_w = 0.25;
// particle d = 1 mm, rho = 10 000 kg/m^3 (m = rho pi d^3/6).
double paper_E_star() {
  return effective_youngs_modulus(youngs_modulus(1e7, 0.3), 0.3, youngs_modulus(1e10, 0.25), 0.25);
}
constexpr double kR = 0.5e-3;
const double kMass = 10000 * 3.14159265358979323846 * 1e-9 / 6;

// Independent quadrature of I = int_0^1 (1 - u^(5/2))^(-1/2) du with u = 1 - s^2 (removes the
// end singularity), composite Simpson.
double hertz_integral_numeric() {
  const int N = 20000;
  auto f = [](double s) {
    if (s == 0) return 2.0 / std::sqrt(2.5);  // limit of 2 s / sqrt(1 - (1 - s^2)^2.5)
    const double u = 1 - s * s;
    return 2 * s / std::sqrt(1 - std::pow(u, 2.5));
  };
  double acc = f(0) + f(1);
  for (int i = 1; i < N; ++i)
    acc += (i % 2 ? 4 : 2) * f(static_cast<double>(i) / N);
  return acc / (3.0 * N);
}

}  // namespace

TEST(Hertz, ContactTimeCoefficient) {
  const double c = hertz_contact_time_coefficient();
  EXPECT_NEAR(c, 2.87, 0.005);  // SPEC §8: "tc ~ 2.87 (...)^(1/5)" to 3 digits
  EXPECT_NEAR(c, 2.0 * std::pow(15.0 / 16.0, 0.4) * hertz_integral_numeric(), 1e-10);
  EXPECT_NEAR(c, 2.8682656992, 1e-9);
}

TEST(Hertz, ClosedFormScaling) {
  const double E = paper_E_star();
  const auto h = hertz_impact(E, kR, kMass, 0.5);
  EXPECT_NEAR(h.contact_time,
              hertz_contact_time_coefficient() * std::pow(kMass * kMass / (kR * E * E * 0.5), 0.2),
              1e-15);
  EXPECT_NEAR(h.max_overlap, std::pow(15 * kMass * 0.25 / (16 * E * std::sqrt(kR)), 0.4), 1e-18);
  EXPECT_NEAR(h.max_force, 4.0 / 3.0 * E * std::sqrt(kR) * std::pow(h.max_overlap, 1.5), 1e-14);
  // energy: m v^2/2 = (2/5) K x_max^(5/2) = (2/5) F_max x_max
  EXPECT_NEAR(0.5 * kMass * 0.25, 0.4 * h.max_force * h.max_overlap, 1e-20);
}

TEST(Hertz, UndampedOdeintMatchesClosedForm) {
  for (double E : {paper_E_star(), 1e8, 7e10}) {
    for (double v0 : {0.01, 0.5, 3.0}) {
      const auto h = hertz_impact(E, kR, kMass, v0);
      const auto r = hertz_mindlin_collision(E, kR, kMass, 1.0, v0);
      ASSERT_FALSE(r.stuck);
      EXPECT_NEAR(r.restitution, 1.0, 1e-10);
      EXPECT_NEAR(r.contact_time, h.contact_time, 1e-9 * h.contact_time);
      EXPECT_NEAR(r.max_overlap, h.max_overlap, 1e-9 * h.max_overlap);
      EXPECT_NEAR(r.max_force, h.max_force, 1e-9 * h.max_force);
    }
  }
}

// The x^(1/4) dashpot makes the damped problem self-similar in v0 (see hertz.cpp): the
// restitution does not depend on v0 and t_c scales as v0^(-1/5). Observed (and reproduced with
// scipy DOP853): the restitution equals the input e to about 1e-12 for e in [0.05, 0.99].
TEST(Hertz, DampedSelfSimilarAndRestitutionIsE) {
  const double E = paper_E_star();
  for (double e : {0.05, 0.1, 0.4, 0.7, 0.9, 0.99}) {
    SCOPED_TRACE(e);
    const auto a = hertz_mindlin_collision(E, kR, kMass, e, 0.05);
    const auto b = hertz_mindlin_collision(E, kR, kMass, e, 2.0);
    ASSERT_FALSE(a.stuck);
    ASSERT_FALSE(b.stuck);
    EXPECT_NEAR(a.restitution, b.restitution, 1e-10);
    EXPECT_NEAR(a.restitution, e, 1e-9);
    EXPECT_NEAR(b.contact_time / a.contact_time, std::pow(2.0 / 0.05, -0.2), 1e-10);
    EXPECT_NEAR(b.max_overlap / a.max_overlap, std::pow(2.0 / 0.05, 0.8), 1e-9);
    // damping shortens the approach: less overlap than undamped
    EXPECT_LT(a.max_overlap, hertz_impact(E, kR, kMass, 0.05).max_overlap);
  }
}

TEST(Hertz, Trajectory) {
  CollisionOptions o;
  o.want_trajectory = true;
  o.samples = 64;
  const auto r = hertz_mindlin_collision(paper_E_star(), kR, kMass, 0.4, 0.5, o);
  ASSERT_EQ(r.trajectory.size(), 64u);
  EXPECT_NEAR(r.trajectory.front()[0], 0.0, 1e-15);
  EXPECT_NEAR(r.trajectory.front()[1], 0.5, 1e-9);
  EXPECT_NEAR(r.trajectory.back()[1], -0.4 * 0.5, 1e-9);
  for (const auto& s : r.trajectory) {
    EXPECT_LE(s[0], r.max_overlap * (1 + 1e-12));
    EXPECT_LE(s[2], r.max_force * (1 + 1e-12));
  }
}

TEST(Hertz, EffectiveModuli) {
  EXPECT_DOUBLE_EQ(youngs_modulus(1e7, 0.3), 2.6e7);
  const double Es = effective_youngs_modulus(2.6e7, 0.3, 2.5e10, 0.25);
  EXPECT_NEAR(Es, 1.0 / (0.91 / 2.6e7 + 0.9375 / 2.5e10), 1e-6);
  EXPECT_NEAR(effective_shear_modulus(1e7, 0.3, 1e10, 0.25), 1.0 / (1.7 / 1e7 + 1.75 / 1e10), 1e-6);
}
