// Hertz–Mindlin wall law against its SPEC §4 formulas.
#include <gtest/gtest.h>

#include <cmath>

#include "reference/contact/hertz_mindlin.hpp"

using namespace demkit::ref;

TEST(HertzMindlin, EffectiveModuliAndForces) {
  HertzMindlinParams p;  // paper values: Gp = 1e7, nu 0.3; wall 1e10, 0.25
  p.e = 0.5;
  p.mu_wall = 0.1;
  const auto c = make_hertz_mindlin_coeffs(p);
  const double Ep = 2e7 * 1.3, Ew = 2e10 * 1.25;
  EXPECT_NEAR(c.E_star, 1 / ((1 - 0.09) / Ep + (1 - 0.0625) / Ew), 1e-6);
  EXPECT_NEAR(c.G_star, 1 / (1.7 / 1e7 + 1.75 / 1e10), 1e-6);
  const double R = 5e-4, m = 5.236e-6, d = 1e-6, v = 0.1;
  const auto hn = hertz_normal(c, R, m, d, v);
  EXPECT_NEAR(hn.f_elastic, 4.0 / 3.0 * c.E_star * std::sqrt(R * d) * d, 1e-15);
  const double beta = std::log(0.5) / std::sqrt(std::log(0.5) * std::log(0.5) + M_PI * M_PI);
  const double Sn = 2 * c.E_star * std::sqrt(R * d);
  EXPECT_NEAR(hn.f_damp, -2 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(Sn * m) * v, 1e-15);
  EXPECT_GT(hn.f_damp, 0);  // approaching: repulsive
  TangentialState s;
  const Eigen::Vector3d nrm(0, 0, 1), vt(1e-3, 0, 0);
  const auto t = hertz_mindlin_tangential(c, hn, m, s, nrm, vt, 1e-7);
  const double St = 8 * c.G_star * std::sqrt(R * d);
  EXPECT_NEAR(t.f_t.x(),
              -St * 1e-3 * 1e-7 -
                  2 * std::sqrt(5.0 / 6.0) * std::abs(beta) * std::sqrt(St * m) * 1e-3,
              1e-15);
  // Cap at mu_wall * elastic force
  s.f_ts = Eigen::Vector3d(1.0, 0, 0);
  const auto t2 = hertz_mindlin_tangential(c, hn, m, s, nrm, vt, 1e-7);
  EXPECT_TRUE(t2.sliding);
  EXPECT_NEAR(t2.f_t.norm(), 0.1 * hn.f_elastic, 1e-15);
}
