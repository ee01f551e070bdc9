// The two collision oracles agree wherever both apply (n = chi = 1): the exact piecewise
// solution and the Boost.Odeint integration with event location.
//
// Sweep (issue): e in {0.1, 0.4, 0.9, 1}, k2/k1 in {1, 3.5, 100}, f0 in {0, -0.003, -0.05} N,
// kadh in {0, 500, 1e5} N/m, limit_force off/on, v0 in {0.01, 0.03, 0.1, 0.3, 1} m/s, with
// k1 = 1000 N/m and m* = 2.618e-6 kg: 1080 collisions. Both must agree on stuck/not; where not
// stuck, restitution, contact time, maximum overlap and maximum force agree to 1e-9 (relative),
// and so do the branch sequence and every switch time. Where stuck, the maxima reached before
// the turn agree too. (Observed when written: 775 stuck, worst relative differences 1.6e-11
// restitution, 3.6e-13 contact time, 4e-15 overlap, 5e-15 force.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "demkit/oracles/collision.hpp"
#include "test_laws.hpp"

using namespace demkit::oracles;
using namespace demkit::oracles::test;

namespace {

double rel(double a, double b) {
  const double s = std::max(std::abs(a), std::abs(b));
  return s == 0 ? 0.0 : std::abs(a - b) / s;
}

}  // namespace

TEST(CollisionSweep, AnalyticAgreesWithOdeint) {
  int n = 0, stuck = 0;
  double worst[4] = {0, 0, 0, 0};
  for (double e : {0.1, 0.4, 0.9, 1.0})
    for (double r : {1.0, 3.5, 100.0})
      for (double f0 : {0.0, -0.003, -0.05})
        for (double kadh : {0.0, 500.0, 1e5})
          for (bool lim : {false, true})
            for (double v0 : {0.01, 0.03, 0.1, 0.3, 1.0}) {
              const Law l = linear_law(1000 * r, f0, kadh, e, lim);
              char tag[160];
              std::snprintf(tag, sizeof tag, "e=%g k2/k1=%g f0=%g kadh=%g limit=%d v0=%g", e, r, f0,
                            kadh, lim ? 1 : 0, v0);
              SCOPED_TRACE(tag);
              const auto a = collide_analytic(l, v0);
              const auto o = collide_odeint(l, v0);
              ++n;
              ASSERT_EQ(a.stuck, o.stuck);
              EXPECT_LT(rel(a.max_overlap, o.max_overlap), 1e-9);
              EXPECT_LT(rel(a.max_force, o.max_force), 1e-9);
              if (a.stuck) {
                ++stuck;
                continue;
              }
              const double q[4] = {
                  rel(a.restitution, o.restitution), rel(a.contact_time, o.contact_time),
                  rel(a.max_overlap, o.max_overlap), rel(a.max_force, o.max_force)};
              EXPECT_LT(q[0], 1e-9);
              EXPECT_LT(q[1], 1e-9);
              for (int i = 0; i < 4; ++i)
                worst[i] = std::max(worst[i], q[i]);
              ASSERT_EQ(a.segments.size(), o.segments.size());
              for (std::size_t i = 0; i < a.segments.size(); ++i) {
                EXPECT_EQ(a.segments[i].branch, o.segments[i].branch);
                EXPECT_EQ(a.segments[i].clamped, o.segments[i].clamped);
                EXPECT_NEAR(a.segments[i].t_end, o.segments[i].t_end, 1e-9 * a.contact_time);
              }
            }
  EXPECT_EQ(n, 1080);
  EXPECT_GT(stuck, 0);
  EXPECT_LT(stuck, n);
  std::printf("[ sweep    ] %d collisions, %d stuck; worst rel. diff: restitution %.2g, contact "
              "time %.2g, max overlap %.2g, max force %.2g\n",
              n, stuck, worst[0], worst[1], worst[2], worst[3]);
}
