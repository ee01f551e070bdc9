// Tangential spring, projection, dashpot and sliding rule (SPEC §2).
#include <gtest/gtest.h>

#include "reference/contact/tangential.hpp"

using namespace demkit::ref;
using Eigen::Vector3d;

TEST(Tangential, SticksThenSlides) {
  TangentialState s;
  const Vector3d nrm(0, 0, 1), vt(0.01, 0, 0);
  const double kt = 285.714, dt = 1e-6, fct = 1e-6;
  for (int i = 1; i <= 100; ++i) {
    const auto r = tangential_force(kt, 0.0, fct, s, nrm, vt, dt);
    const double spring = kt * 0.01 * dt * i;
    if (spring <= fct) {
      EXPECT_NEAR(r.f_t.x(), -spring, 1e-18);
      EXPECT_FALSE(r.sliding);
    } else {
      EXPECT_NEAR(r.f_t.x(), -fct, 1e-18);
      EXPECT_TRUE(r.sliding);
    }
  }
}

TEST(Tangential, DashpotOnlyWhileSticking) {
  TangentialState s;
  const Vector3d nrm(0, 0, 1), vt(0.02, 0, 0);
  auto r = tangential_force(100, 1e-4, 1.0, s, nrm, vt, 1e-6);
  EXPECT_NEAR(r.f_t.x(), -100 * 0.02 * 1e-6 - 1e-4 * 0.02, 1e-15);
  r = tangential_force(100, 1e-4, 1e-7, s, nrm, vt, 1e-6);
  EXPECT_TRUE(r.sliding);
  EXPECT_NEAR(r.f_t.norm(), 1e-7, 1e-20);
}

TEST(Tangential, ProjectionKeepsMagnitudeAndTangency) {
  TangentialState s;
  s.f_ts = Vector3d(3e-4, 0, 0);
  const Vector3d nrm = Vector3d(0.1, 0, 1).normalized();
  const auto r = tangential_force(100, 0, 1.0, s, nrm, Vector3d::Zero(), 1e-6);
  EXPECT_NEAR(r.f_t.norm(), 3e-4, 1e-18);
  EXPECT_NEAR(r.f_t.dot(nrm), 0, 1e-18);
}
