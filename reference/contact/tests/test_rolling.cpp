// Rolling torque direction, magnitude and its no-reversal cap (SPEC §3).
#include <gtest/gtest.h>

#include "reference/contact/rolling.hpp"

using namespace demkit::ref;
using Eigen::Vector3d;

TEST(Rolling, OpposesSpinWithConstantMagnitude) {
  const Vector3d w(0, 3, 4);
  const auto t = rolling_torque(0.001, -0.02, 5e-4, w, 1e30);
  EXPECT_NEAR(t.norm(), 0.001 * 0.02 * 5e-4, 1e-20);
  EXPECT_NEAR(t.dot(w) / (t.norm() * w.norm()), -1.0, 1e-15);
  EXPECT_EQ(rolling_torque(0.001, 0.02, 5e-4, Vector3d::Zero(), 1e30).norm(), 0.0);
}

TEST(Rolling, NeverReversesSpinInOneStep) {
  // A sphere spinning down under the rolling torque with explicit Euler spin updates: the spin
  // reaches exactly zero and stays there; it never changes sign.
  const double I = 2.0 / 5.0 * 5.236e-6 * 2.5e-7, dt = 1e-6;
  Vector3d w(0, 0, 2.0);
  bool reached_zero = false;
  for (int i = 0; i < 200000; ++i) {
    const auto tau = rolling_torque(0.5, 0.02, 5e-4, w, rolling_stop_torque(I, w.norm(), dt));
    w += tau * dt / I;
    ASSERT_GE(w.z(), 0.0);
    if (w.z() == 0.0) reached_zero = true;
  }
  EXPECT_TRUE(reached_zero);
  EXPECT_EQ(w.z(), 0.0);
}
