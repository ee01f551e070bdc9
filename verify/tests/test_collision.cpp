// verify collision: the oracle's own result passes; a plain DEM code (first order at the
// contact edges) passes with its dt and fails without it; the dt bound of the documented study
// holds on fresh samples and tracks the error of a plastic contact over a factor 16 in dt; a
// wrong law fails even with the dt allowance, also where the restitution is small (issue 21).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "demkit/oracles/capture.hpp"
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

// The constants C_e, C_tc, C_d (about twice the maxima of the documented study, seed 2024) bound
// fresh samples (other seeds) of plain DEM collisions: n = 1 (exact oracle, ~0.2 s) and all
// laws of the study, n = 1.5 and chi != n included (odeint, ~1 s).
TEST(VerifyCollision, DtBoundHoldsOnAFreshSample) {
  const CollisionTolerance tol;
  const auto r = run_dt_study(400, 10, 99, 0.2, /*n_one_only=*/true);
  std::printf("fresh sample n = 1: %zu collisions, ratios e %.3g tc %.3g dmax %.3g (C: %g %g %g)\n",
              r.collisions, r.max_ratio_e, r.max_ratio_tc, r.max_ratio_d, tol.c_e, tol.c_tc,
              tol.c_d);
  EXPECT_GE(r.collisions, 2800u);  // two schemes per sample
  EXPECT_LE(r.max_ratio_e, tol.c_e);
  EXPECT_LE(r.max_ratio_tc, tol.c_tc);
  EXPECT_LE(r.max_ratio_d, tol.c_d);
  // spurious captures only of barely separating pairs (e_o ~ 0.01), scored as e = 0 in
  // max_ratio_e above
  EXPECT_LE(r.stuck_mismatch, 10u);
  const auto a = run_dt_study(150, 10, 7, 0.2, /*n_one_only=*/false);
  std::printf("fresh sample, all laws: %zu collisions, ratios e %.3g tc %.3g dmax %.3g\n",
              a.collisions, a.max_ratio_e, a.max_ratio_tc, a.max_ratio_d);
  EXPECT_GE(a.collisions, 700u);
  EXPECT_LE(a.max_ratio_e, tol.c_e);
  EXPECT_LE(a.max_ratio_tc, tol.c_tc);
  EXPECT_LE(a.max_ratio_d, tol.c_d);
  EXPECT_LE(a.stuck_mismatch, 10u);
}

// Issue 21, item 3: k1 = 1 kN/m, k2 = 3.5 kN/m, e = 0.4, no adhesion, v0 = 0.1 m/s, dt = 1e-7 s
// (the oracle's segments: 1 160 steps on the k1 and k2 lines, 3 240 drifting across the plateau).
// The restitution, 0.0082, is what the plateau's viscous loss leaves of a rebound at s_e = 0.30:
// the former absolute bound C Omega dt = 0.0048 let 0.005 and 0.0114 (+-39 %) pass.
TEST(VerifyCollision, PlasticContactSmallRestitutionIsJudgedRelativeToItsRebound) {
  const auto l = law(3500, 0, 0, 0.4);
  const double v0 = 0.1, dt = 1e-7;
  const auto good = judge_collision(l, {v0, 0.0082, std::nullopt, std::nullopt, dt});
  ASSERT_TRUE(good.pass);
  const double e_o = good.oracle.restitution;
  // the oracle's e against a converged plain DEM run (first order: 1e-6 at dt = 1e-9)
  EXPECT_NEAR(plain_dem_collision(l, v0, 1e-9, 0.5).restitution, e_o, 3e-6);
  EXPECT_NEAR(e_o, 0.0082, 1e-4);  // the (and SPEC §1's "about 0.008") number
  // s_e is at least e_o plus the plateau's viscous loss beta_n lambda_p dmax / (m* v0), exact for
  // the k2 line's end at delta_p = lambda_p dmax, and below the elastic k2 rebound 1
  const double beta = oracles::damping_coefficient(l);
  const double loss = beta * (1 - 1000.0 / 3500) * good.oracle.max_overlap / (l.mass_star * v0);
  EXPECT_GT(good.scales.e_scale, e_o + loss);
  EXPECT_LT(good.scales.e_scale, 1.0);
  for (double wrong : {0.005, 0.0114}) {
    const auto v = judge_collision(l, {v0, wrong, std::nullopt, std::nullopt, dt});
    EXPECT_FALSE(v.pass) << wrong;
    EXPECT_FALSE(v.checks[0].pass) << wrong;
    EXPECT_LT(v.checks[0].tol, 0.5 * std::abs(wrong - e_o)) << "the bound is not marginal";
  }
  // a real loop at that dt: plain DEM (both schemes) at 8 touch phases (|de| up to 1.04e-4)
  // passes on all three quantities, and so does LIGGGHTS 3.8's 0.008106
  // (cases/peers/liggghts/report.md, this law)
  for (Scheme scheme : {Scheme::verlet_half_step, Scheme::verlet_predicted})
    for (int k = 0; k < 8; ++k) {
      const auto p = plain_dem_collision(l, v0, dt, (k + 0.5) / 8, scheme);
      ASSERT_FALSE(p.stuck);
      // a real discretisation error, not round-off: ~1e-4 on v(n+1/2), 3e-6..6e-6 predicted
      EXPECT_GT(std::abs(p.restitution - e_o), 1e-6);
      const auto v = judge_collision(l, {v0, p.restitution, p.contact_time, p.max_overlap, dt});
      EXPECT_TRUE(v.pass) << scheme_name(scheme) << ", phase " << k;
    }
  EXPECT_TRUE(judge_collision(l, {v0, 0.008106, std::nullopt, std::nullopt, dt}).pass);
}

// The bound follows the measured error, not just its order of magnitude: over a factor 16 in dt
// the worst plain-DEM |de| over 16 phases of the plastic example and of its limit_force variant
// (first order, systematic) stays between 0.1 and 1 theta_e (C_e = 3: never loose by more than
// 30x, never failing). An adhesive elastic contact whose e_o = 0.014 is what the kadh branch
// leaves of a rebound at 0.50 has a second-order error amplified by s_e/e_o (the
// (s_e^2/e_o)(omega dt)^2 term; without the amplification the study's plain DEM captures it at
// 7.8 theta_e) that jumps with the phase of the exit in a step: there only the upper bound.
TEST(VerifyCollision, BoundTracksThePlainDemErrorOverDt) {
  auto limited = law(3500, 0, 0, 0.4);
  limited.limit_force = true;
  const struct {
    oracles::Law l;
    double v0, dt;
    bool systematic;
  } cases[] = {{law(3500, 0, 0, 0.4), 0.1, 4e-7, true},
               {limited, 0.1, 4e-7, true},
               {law(4010.16, 0, 497.036, 1.0), 0.756, 1e-6, false}};
  for (const auto& c : cases)
    for (double dt : {c.dt, c.dt / 4, c.dt / 16}) {
      const auto s = plain_dem_sample(c.l, c.v0, dt, 16);
      std::printf("k2 %g kadh %g limit %d dt %.3g: max |de| %.3g, theta_e %.3g, ratio %.3f\n",
                  c.l.k2, c.l.kadh, int(c.l.limit_force), dt, s.max_de, s.theta_e,
                  s.max_de / s.theta_e);
      EXPECT_EQ(s.stuck, 0u);
      if (c.systematic) {
        EXPECT_GT(s.max_de / s.theta_e, 0.1);
      }
      EXPECT_LT(s.max_de / s.theta_e, 1.0);
    }
}

// The stuck/rebound flip near the capture velocity (e = 1: closed form v_c) passes within
// C_capture Omega dt v0 of v_c, with a note, and fails well away from it.
TEST(VerifyCollision, CaptureVelocityBand) {
  const auto l = law(3500, -0.003, 0, 1.0);
  const double vc = *oracles::capture_velocity_closed_form(l);
  const double dt = 1e-7;
  const double v0 = vc * 1.001;  // rebounds in the oracle, with a small e
  auto v = judge_collision(l, {v0, 0.0, std::nullopt, std::nullopt, dt});
  ASSERT_FALSE(v.oracle.stuck);
  ASSERT_LT(0.001, v.theta);  // inside the band |v0 - v_c| <= Omega dt v0
  EXPECT_TRUE(v.pass);
  ASSERT_FALSE(v.notes.empty());
  EXPECT_NE(v.notes.back().find("capture velocity"), std::string::npos);
  v = judge_collision(l, {2 * vc, 0.0, std::nullopt, std::nullopt, dt});
  EXPECT_FALSE(v.oracle.stuck);
  EXPECT_FALSE(v.pass);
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
