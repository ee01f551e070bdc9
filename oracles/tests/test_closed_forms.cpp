// Closed forms of SPEC §8: linear spring–dashpot, Walton–Braun, cycle dissipation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "demkit/oracles/closed_forms.hpp"
#include "demkit/oracles/path.hpp"

using namespace demkit::oracles;

TEST(ClosedForms, LinearDampingRatio) {
  EXPECT_EQ(linear_damping_ratio(1.0), 0.0);
  for (double e : {0.05, 0.1, 0.4, 0.9, 0.999}) {
    const double z = linear_damping_ratio(e);
    // inverse relation: e = exp(-pi zeta / sqrt(1 - zeta^2))
    EXPECT_NEAR(std::exp(-std::numbers::pi * z / std::sqrt(1 - z * z)), e, 1e-15 * 10);
  }
  EXPECT_NEAR(linear_damping_ratio(0.4), 0.27999799333504, 1e-13);
}

TEST(ClosedForms, LinearContactTimeMustHold) {
  // k = 1000 N/m, m* = 2.618e-6 kg, e = 0.4: t_c = 1.6744e-4 s (SPEC-derived must-hold number)
  const double tc = linear_contact_time(1000, 2.618e-6, 0.4);
  EXPECT_NEAR(tc, 1.6744e-4, 0.5e-8);
  EXPECT_NEAR(tc, 1.67441534729516e-4, 1e-17);
  // undamped: pi sqrt(m/k)
  EXPECT_NEAR(linear_contact_time(1000, 2.618e-6, 1.0), std::numbers::pi * std::sqrt(2.618e-9),
              1e-18);
}

TEST(ClosedForms, LinearImpact) {
  const auto r = linear_impact(1000, 2.618e-6, 0.4, 0.1);
  EXPECT_NEAR(r.restitution, 0.4, 1e-15);
  EXPECT_NEAR(r.contact_time, 1.6744e-4, 0.5e-8);
  EXPECT_NEAR(r.max_overlap, 3.5153e-6, 0.5e-10);
  EXPECT_NEAR(r.max_overlap, 3.51529884943887e-06, 1e-19);
  // e = 1: x_max = v0 sqrt(m/k), F_max = k x_max
  const auto u = linear_impact(1000, 2.618e-6, 1.0, 0.1);
  EXPECT_NEAR(u.max_overlap, 0.1 * std::sqrt(2.618e-9), 1e-19);
  EXPECT_NEAR(u.max_force, 1000 * u.max_overlap, 1e-15);
  EXPECT_NEAR(u.restitution, 1.0, 1e-15);
  // heavy damping (zeta > 1/2): the force is largest at first touch, beta v0
  const auto h = linear_impact(1000, 2.618e-6, 0.1, 0.1);
  EXPECT_GT(linear_damping_ratio(0.1), 0.5);
  Law l;
  l.k1 = 1000;
  l.k2 = 1000;
  l.e = 0.1;
  l.mass_star = 2.618e-6;
  EXPECT_NEAR(h.max_force, damping_coefficient(l) * 0.1, 1e-16);
}

TEST(ClosedForms, WaltonBraun) {
  EXPECT_NEAR(walton_braun_restitution(1000, 3500), std::sqrt(1.0 / 3.5), 1e-16);
  EXPECT_EQ(walton_braun_restitution(1000, 1000), 1.0);
}

namespace {
// Independent check: trapezoid integral of f_hys along a path oracle load/unload cycle.
double cycle_area_numeric(const Law& l, double dm, int N) {
  std::vector<double> d;
  for (int i = 1; i <= N; ++i)
    d.push_back(dm * i / N);
  for (int i = N - 1; i >= 1; --i)
    d.push_back(dm * i / N);
  d.push_back(1e-300);  // last contact point before separation
  const auto p = path_oracle(l, d);
  double w = 0, prev_d = 0, prev_f = l.f0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    w += 0.5 * (p[i].f_hys + prev_f) * (d[i] - prev_d);  // loading adds, unloading subtracts
    prev_d = d[i];
    prev_f = p[i].f_hys;
  }
  return w;
}
}  // namespace

TEST(ClosedForms, CycleDissipationLinear) {
  Law l;
  l.k1 = 1000;
  l.k2 = 3500;
  // f0 = kadh = 0: D = (k1 d^2/2)(1 - k1/k2)
  EXPECT_NEAR(cycle_dissipation(l, 1e-5), 0.5 * 1000 * 1e-10 * (1 - 1 / 3.5), 1e-22);
  l.f0 = -0.003;
  l.kadh = 500;
  EXPECT_NEAR(cycle_dissipation(l, 1e-5), cycle_area_numeric(l, 1e-5, 20000), 1e-13);
  l.k2 = 1000;
  EXPECT_NEAR(cycle_dissipation(l, 1e-5), 0.0, 1e-22);  // elastic: nothing enclosed
}

TEST(ClosedForms, CycleDissipationNonlinear) {
  Law l;
  l.k1 = 1;
  l.k2 = 4;
  l.f0 = -0.002;
  l.kadh = 0.3;
  for (double n : {0.7, 1.0, 1.5, 2.0}) {
    for (double chi : {1.0, 1.2, 1.5}) {
      l.n = n;
      l.chi = chi;
      SCOPED_TRACE(n * 100 + chi);
      const double D = cycle_dissipation(l, 0.8);
      EXPECT_GT(D, 0);
      // trapezoid error ~ h^2 (kinks at the switches); 20 000 points -> ~1e-9 relative
      EXPECT_NEAR(D, cycle_area_numeric(l, 0.8, 40000), 2e-8 * D);
    }
  }
}
