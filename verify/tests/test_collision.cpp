// verify collision: the oracle's own result passes; a plain DEM code (first order at the
// contact edges) passes with its dt and fails without it; the dt bound of the documented study
// holds on a fresh sample; a wrong law fails even with the dt allowance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "demkit/oracles/closed_forms.hpp"
#include "demkit/oracles/collision.hpp"
#include "verify/collision_check.hpp"
#include "verify/dt_study.hpp"
#include "verify/plain_dem.hpp"

using namespace demkit;
using namespace demkit::verify;

namespace {

oracles::Law law(double k2, double f0, double kadh, double e) {  // k1 = 1000 N/m, paper m*
  return {.k1 = 1000, .k2 = k2, .f0 = f0, .kadh = kadh, .e = e, .mass_star = 2.618e-6};
}

}  // namespace

TEST(VerifyCollision, ClosedFormLinearImpactPassesWithoutDt) {
  const auto l = law(1000, 0, 0, 0.4);
  const auto c =
      oracles::linear_impact(1000, 2.618e-6, 0.4, 0.1);  // README: 0.4, 1.6744e-4 s, 3.5153e-6 m
  EXPECT_NEAR(c.contact_time, 1.6744e-4, 1e-8);
  const auto v =
      judge_collision(l, {0.1, c.restitution, c.contact_time, c.max_overlap, std::nullopt});
  EXPECT_TRUE(v.pass);
  EXPECT_EQ(v.theta, 0.0);
  ASSERT_EQ(v.checks.size(), 3u);
  const auto w = judge_collision(l, {0.1, 0.41, c.contact_time, c.max_overlap, std::nullopt});
  EXPECT_FALSE(w.pass);
  EXPECT_FALSE(w.checks[0].pass);
}

TEST(VerifyCollision, PlainDemPassesWithItsDtAndFailsWithout) {
  const auto l = law(3500, -0.001, 100, 0.9);  // rebounds above v_c = 0.192 m/s: e = 0.3166 at 0.5
  const double v0 = 0.5, dt = 2e-7;
  const auto p = plain_dem_collision(l, v0, dt, 0.37);
  ASSERT_FALSE(p.stuck);
  const CollisionClaim c{v0, p.restitution, p.contact_time, p.max_overlap, dt};
  const auto v = judge_collision(l, c);
  EXPECT_TRUE(v.pass);
  // Omega = sqrt(k2/m*) + beta/m* + |f0|/(m* v0), by hand (kadh < k2)
  const double beta = oracles::damping_coefficient(l);
  EXPECT_NEAR(v.rate, std::sqrt(3500 / 2.618e-6) + beta / 2.618e-6 + 0.001 / (2.618e-6 * v0), 1e-6);
  auto exact = c;
  exact.dt.reset();
  EXPECT_FALSE(judge_collision(l, exact).pass);  // a first-order result is not an exact one
}

TEST(VerifyCollision, WrongLawFailsDespiteTheDtAllowance) {
  const auto l = law(3500, 0, 0, 1.0);  // Walton-Braun: e = sqrt(k1/k2) = 0.5345
  const double v0 = 0.2, dt = 1e-8;
  auto wrong = l;
  wrong.k2 = 3000;  // a code that unloads on 3 kN/m: e = 0.577
  const auto p = plain_dem_collision(wrong, v0, dt, 0.5);
  const auto v = judge_collision(l, {v0, p.restitution, p.contact_time, p.max_overlap, dt});
  EXPECT_NEAR(v.oracle.restitution, std::sqrt(1000.0 / 3500.0), 1e-12);
  EXPECT_FALSE(v.pass);
  EXPECT_FALSE(v.checks[0].pass);
}

TEST(VerifyCollision, CapturedPairs) {
  const auto l = law(3500, -0.003, 500, 0.4);  // the LIGGGHTS peer's captured set at 0.1 m/s
  auto v = judge_collision(l, {0.1, 0.0, std::nullopt, std::nullopt, 1e-7});
  EXPECT_TRUE(v.oracle.stuck);
  EXPECT_TRUE(v.pass);
  v = judge_collision(l, {0.1, 0.3, std::nullopt, std::nullopt, 1e-7});
  EXPECT_FALSE(v.pass);
}

// The constants C_e, C_tc, C_d (about twice the maxima of the documented study, seed 2024)
// bound a fresh sample (another seed, n = 1: exact oracle, ~0.1 s) of plain DEM collisions.
TEST(VerifyCollision, DtBoundHoldsOnAFreshSample) {
  const CollisionTolerance tol;
  const auto r = run_dt_study(400, 10, 99, 0.2, /*n_one_only=*/true);  // ~0.1 s
  std::printf("fresh sample: %zu collisions, ratios e %.3g tc %.3g dmax %.3g (C: %g %g %g)\n",
              r.collisions, r.max_ratio_e, r.max_ratio_tc, r.max_ratio_d, tol.c_e, tol.c_tc,
              tol.c_d);
  EXPECT_GE(r.collisions, 1400u);
  EXPECT_LE(r.max_ratio_e, tol.c_e);
  EXPECT_LE(r.max_ratio_tc, tol.c_tc);
  EXPECT_LE(r.max_ratio_d, tol.c_d);
  // spurious captures only of barely separating pairs (viscous tension on the plateau, e ~ 5e-4),
  // scored as e = 0 in max_ratio_e above
  EXPECT_LE(r.stuck_mismatch, 10u);
}

// The plain DEM code is first order where the force jumps at the contact edges (f0 here): over
// a factor 16 in dt the phase-averaged restitution error drops by 16^p with p between 0.65 and
// 1.35 (second order would be 256). The decrease is irregular from one dt to the next: the end
// of the contact falls at a phase that depends on tc/dt.
TEST(VerifyCollision, PlainDemIsFirstOrderWithAPullOff) {
  const auto l = law(1000, -0.002, 0, 1.0);
  for (double v0 : {0.2, 1.0}) {
    const double e = oracles::collide(l, v0).restitution;
    auto mean_err = [&](double dt) {
      double s = 0;
      for (int k = 1; k <= 200; ++k)
        s += std::abs(plain_dem_collision(l, v0, dt, (k - 0.5) / 200).restitution - e);
      return s / 200;
    };
    const double dt = 1.6e-6;
    const double p = std::log(mean_err(dt) / mean_err(dt / 16)) / std::log(16.0);
    std::printf("v0 %g: phase-averaged |de| at dt %.3g and dt/16: observed order %.3f\n", v0, dt,
                p);
    EXPECT_GT(p, 0.65);
    EXPECT_LT(p, 1.35);
  }
}
