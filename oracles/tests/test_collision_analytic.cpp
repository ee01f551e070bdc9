// The exact n = 1 collision oracle.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "demkit/oracles/closed_forms.hpp"
#include "demkit/oracles/collision.hpp"
#include "test_laws.hpp"

using namespace demkit::oracles;
using namespace demkit::oracles::test;

namespace {}  // namespace

// Must hold (issue): k1 = k2 = 1000 N/m, f0 = kadh = 0, e = 0.4, m* = 2.618e-6 kg, v0 = 0.1 m/s.
TEST(CollisionAnalytic, MustHoldLinearElastic) {
  for (const auto& r : {collide_analytic(linear_law(1000, 0, 0, 0.4), 0.1),
                        collide(linear_law(1000, 0, 0, 0.4), 0.1)}) {
    ASSERT_FALSE(r.stuck);
    EXPECT_NEAR(r.restitution, 0.4, 1e-12);
    EXPECT_NEAR(r.contact_time, 1.6744e-4, 0.5e-8);  // to the printed digits
    EXPECT_NEAR(r.max_overlap, 3.5153e-6, 0.5e-10);  // to the printed digits
  }
}

TEST(CollisionAnalytic, LinearElasticRestitutionIsEForAllE) {
  for (double e : {0.01, 0.05, 0.1, 0.25, 0.4, 0.6, 0.8, 0.9, 0.99, 1.0}) {
    for (double v0 : {1e-3, 0.1, 10.0}) {
      SCOPED_TRACE(e);
      const auto r = collide_analytic(linear_law(1000, 0, 0, e), v0);
      const auto c = linear_impact(1000, kMassStar, e, v0);
      ASSERT_FALSE(r.stuck);
      EXPECT_NEAR(r.restitution, e, 1e-12);
      EXPECT_NEAR(r.contact_time, linear_contact_time(1000, kMassStar, e), 1e-12 * r.contact_time);
      EXPECT_NEAR(r.max_overlap, c.max_overlap, 1e-12 * c.max_overlap);
      EXPECT_NEAR(r.max_force, c.max_force, 1e-12 * c.max_force);
    }
  }
}

TEST(CollisionAnalytic, WaltonBraun) {
  for (double k2 : {1000.0, 1250.0, 3500.0, 10000.0, 100000.0}) {
    const auto r = collide_analytic(linear_law(k2, 0, 0, 1.0), 0.1);
    ASSERT_FALSE(r.stuck);
    EXPECT_NEAR(r.restitution, walton_braun_restitution(1000, k2), 1e-13);
    // undamped loading to v0 sqrt(m/k1); force k1 delta_max
    EXPECT_NEAR(r.max_overlap, 0.1 * std::sqrt(kMassStar / 1000), 1e-19);
    EXPECT_NEAR(r.max_force, 1000 * r.max_overlap, 1e-15);
  }
}

// SPEC §1: k1 = 1 kN/m, k2 = 3.5 kN/m, e = 0.4, f0 = kadh = 0: restitution "about 0.008" without
// limit_force and "about 0.30" with it. Precise values (independent of v0 and m*, since the
// problem is then homogeneous in delta; cross-checked with scipy solve_ivp):
//   without limit_force 0.0082006491157353   (viscous tension on the plastic plateau)
//   with    limit_force 0.29618050303216     (free flight once f_n would turn attractive)
TEST(CollisionAnalytic, SpecPlasticRestitutionVariants) {
  for (double v0 : {0.01, 0.1, 1.0}) {
    const auto a = collide_analytic(linear_law(3500, 0, 0, 0.4, false), v0);
    const auto b = collide_analytic(linear_law(3500, 0, 0, 0.4, true), v0);
    ASSERT_FALSE(a.stuck);
    ASSERT_FALSE(b.stuck);
    EXPECT_NEAR(a.restitution, 0.0082006491157353, 1e-14);
    EXPECT_NEAR(b.restitution, 0.29618050303216, 1e-13);
    EXPECT_EQ(branch_sequence(a), "load unload adhesive");
    EXPECT_EQ(branch_sequence(b), "load unload unload* adhesive*");
    // same approach (the clamp only acts on the way out): same switch time to unloading
    EXPECT_EQ(a.segments[1].t_begin, b.segments[1].t_begin);
    // with the clamp the bodies fly free before the plateau: they leave sooner
    EXPECT_LT(b.contact_time, a.contact_time);
    // both variants share the approach: same maximum overlap and force
    EXPECT_EQ(a.max_overlap, b.max_overlap);
  }
}

TEST(CollisionAnalytic, ThrowsForNonLinearExponents) {
  Law l = linear_law(3500, 0, 0, 0.4);
  l.n = 1.5;
  l.chi = 1.5;
  EXPECT_THROW(collide_analytic(l, 0.1), std::invalid_argument);
  l.n = 1;
  l.chi = 1.2;
  EXPECT_THROW(collide_analytic(l, 0.1), std::invalid_argument);
  EXPECT_THROW(collide_analytic(linear_law(3500, 0, 0, 0.4), -1.0), std::invalid_argument);
  Law nm = linear_law(3500, 0, 0, 0.4);
  nm.mass_star = 0;
  EXPECT_THROW(collide_analytic(nm, 0.1), std::invalid_argument);
}

TEST(CollisionAnalytic, StuckCollision) {
  // Strong adhesion: the bodies turn back inside the contact.
  const auto r = collide_analytic(linear_law(3500, -0.05, 500, 0.4), 0.1);
  EXPECT_TRUE(r.stuck);
  EXPECT_TRUE(std::isnan(r.restitution));
  EXPECT_TRUE(std::isnan(r.contact_time));
  EXPECT_GT(r.max_overlap, 0);
  EXPECT_GT(r.max_force, 0);
  // Plateau creep that never reaches delta = 0 (f0 = kadh = 0, viscous tension, heavy damping):
  // stuck by the time bound, the last segment is the adhesive plateau.
  const auto p = collide_analytic(linear_law(100000, 0, 0, 0.1), 0.1);
  EXPECT_TRUE(p.stuck);
  EXPECT_EQ(p.segments.back().branch, Branch::adhesive);
  EXPECT_NEAR(p.end_time, collision_time_bound(linear_law(100000, 0, 0, 0.1), 0.1), 1e-12);
}

TEST(CollisionAnalytic, AdhesiveSequenceAndPullOff) {
  // f0 < 0, kadh > 0, fast enough to separate: load, unload, adhesive; attractive force at the
  // end of contact (f_hys -> f0 as delta -> 0).
  // (capture velocity 1.8167 m/s, see test_capture.cpp)
  const Law l = linear_law(3500, -0.003, 500, 1.0);
  const double v0 = 3.0;
  const auto r = collide_analytic(l, v0);
  ASSERT_FALSE(r.stuck);
  EXPECT_EQ(branch_sequence(r), "load unload adhesive");
  // e = 1: energy balance  m v_end^2/2 = m v0^2/2 - D(delta_max)
  const double D = cycle_dissipation(l, r.max_overlap);
  EXPECT_NEAR(r.restitution, std::sqrt(1 - D / (0.5 * kMassStar * v0 * v0)), 1e-12);
  // delta_max from  m v0^2/2 = f0 d + k1 d^2/2
  const double dm = (0.003 + std::sqrt(0.003 * 0.003 + 1000 * kMassStar * v0 * v0)) / 1000;
  EXPECT_NEAR(r.max_overlap, dm, 1e-12 * dm);
}

TEST(CollisionAnalytic, Trajectory) {
  CollisionOptions o;
  o.want_trajectory = true;
  o.samples = 101;
  const Law l = linear_law(3500, -0.003, 100, 0.9);  // capture velocity 0.576 m/s
  const auto r = collide_analytic(l, 2.0, o);
  ASSERT_FALSE(r.stuck);
  ASSERT_EQ(r.trajectory.size(), 101u);
  ASSERT_EQ(r.trajectory_time.size(), 101u);
  EXPECT_EQ(r.trajectory_time.front(), 0.0);
  EXPECT_EQ(r.trajectory_time.back(), r.contact_time);
  EXPECT_EQ(r.trajectory.front()[0], 0.0);
  EXPECT_EQ(r.trajectory.front()[1], 2.0);
  EXPECT_NEAR(r.trajectory.front()[2], -0.003 + damping_coefficient(l) * 2.0, 1e-15);
  EXPECT_NEAR(r.trajectory.back()[0], 0.0, 1e-18);
  EXPECT_NEAR(r.trajectory.back()[1], -r.restitution * 2.0, 1e-12);
  for (const auto& s : r.trajectory) {
    EXPECT_LE(s[0], r.max_overlap * (1 + 1e-14));
    EXPECT_LE(s[2], r.max_force * (1 + 1e-14));
  }
  // not requested: empty
  EXPECT_TRUE(collide_analytic(l, 2.0).trajectory.empty());
}

TEST(CollisionAnalytic, SegmentsTileTheContact) {
  const auto r = collide_analytic(linear_law(3500, 0, 0, 0.4, true), 0.1);
  ASSERT_FALSE(r.segments.empty());
  EXPECT_EQ(r.segments.front().t_begin, 0.0);
  for (std::size_t i = 1; i < r.segments.size(); ++i)
    EXPECT_EQ(r.segments[i].t_begin, r.segments[i - 1].t_end);
  EXPECT_EQ(r.segments.back().t_end, r.contact_time);
}
