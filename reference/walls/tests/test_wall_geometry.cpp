// Wall geometry against hand-computed contacts (wall_geometry.hpp conventions).
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "reference/walls/wall_geometry.hpp"

using namespace demkit::ref;
using Eigen::Vector3d;

namespace {
const Vector3d kVw(0.01, -0.02, 0.03);

void expect_vec(const Vector3d& a, const Vector3d& b, double tol = 1e-14) {
  EXPECT_NEAR(a.x(), b.x(), tol);
  EXPECT_NEAR(a.y(), b.y(), tol);
  EXPECT_NEAR(a.z(), b.z(), tol);
}

// Every contact obeys x - point = (r - delta) normal with a unit normal.
void expect_consistent(const WallContact& c, const Vector3d& x, double r) {
  ASSERT_TRUE(c.touching);
  EXPECT_GT(c.delta, 0.0);
  EXPECT_NEAR(c.normal.norm(), 1.0, 1e-14);
  expect_vec(x - c.point, (r - c.delta) * c.normal, 1e-14);
  expect_vec(c.wall_velocity, kVw, 0.0);
}

// The contact of the sphere (x, r) with g: consistent, of feature f and overlap delta (1e-14).
WallContact expect_contact(const WallGeometry& g, const Vector3d& x, double r, WallFeature f,
                           double delta) {
  const WallContact c = wall_contact(g, kVw, x, r);
  expect_consistent(c, x, r);
  EXPECT_EQ(c.feature, f);
  EXPECT_NEAR(c.delta, delta, 1e-14);
  return c;
}
}  // namespace

TEST(WallGeometry, PlaneFaceAndHalfSpace) {
  const auto g = WallGeometry::plane(Vector3d(0, 0, 1), Vector3d(0, 0, 2));  // normalised
  {
    const auto c = expect_contact(g, Vector3d(0.3, 0.2, 1.4), 0.5, WallFeature::face, 0.1);
    expect_vec(c.normal, Vector3d(0, 0, 1));
    expect_vec(c.point, Vector3d(0.3, 0.2, 1.0));
  }
  EXPECT_FALSE(wall_contact(g, kVw, Vector3d(0, 0, 1.5), 0.5).touching);  // d == r: just touching
  EXPECT_FALSE(wall_contact(g, kVw, Vector3d(5, 7, 2.0), 0.5).touching);
  {  // centre behind the plane: solid half-space, pushed back along +n
    const Vector3d x(0, 0, 0.8);
    const auto c = wall_contact(g, kVw, x, 0.5);
    expect_consistent(c, x, 0.5);
    EXPECT_NEAR(c.delta, 0.7, 1e-14);
    expect_vec(c.normal, Vector3d(0, 0, 1));
  }
  {  // tilted plane through the origin, n = (1,1,0)/sqrt2
    const auto t = WallGeometry::plane(Vector3d::Zero(), Vector3d(1, 1, 0));
    const Vector3d x(0.5, 0.2, 3.0);
    const auto c = wall_contact(t, kVw, x, 0.6);
    expect_consistent(c, x, 0.6);
    EXPECT_NEAR(c.delta, 0.6 - 0.7 / std::sqrt(2.0), 1e-14);
    expect_vec(c.point, Vector3d(0.15, -0.15, 3.0));
  }
}

TEST(WallGeometry, DiskFaceRimAndBack) {
  const auto g = WallGeometry::disk(Vector3d::Zero(), Vector3d(0, 0, 1), 1.0);
  {
    const auto c = expect_contact(g, Vector3d(0.5, 0, 0.3), 0.4, WallFeature::face, 0.1);
    expect_vec(c.point, Vector3d(0.5, 0, 0));
  }
  {  // projection outside the radius: contact with the edge circle at (1,0,0)
    const auto c =
        expect_contact(g, Vector3d(1.2, 0, 0.1), 0.3, WallFeature::rim, 0.3 - std::sqrt(0.05));
    expect_vec(c.point, Vector3d(1, 0, 0));
    expect_vec(c.normal, Vector3d(0.2, 0, 0.1) / std::sqrt(0.05));
  }
  {  // diagonal rim point
    const Vector3d x(0.9, 0.9, 0.05);
    const auto c = wall_contact(g, kVw, x, 0.6);
    expect_consistent(c, x, 0.6);
    EXPECT_EQ(c.feature, WallFeature::rim);
    const double s = 1 / std::sqrt(2.0);
    expect_vec(c.point, Vector3d(s, s, 0));
    EXPECT_NEAR(c.delta, 0.6 - std::sqrt(2 * (0.9 - s) * (0.9 - s) + 0.0025), 1e-14);
  }
  EXPECT_FALSE(wall_contact(g, kVw, Vector3d(1.4, 0, 0.1), 0.3).touching);   // beyond the rim
  EXPECT_FALSE(wall_contact(g, kVw, Vector3d(0.5, 0, -0.1), 0.4).touching);  // behind the plate
  EXPECT_FALSE(wall_contact(g, kVw, Vector3d(0.5, 0, 0.0), 0.4).touching);   // centre in plane
  EXPECT_FALSE(wall_contact(g, kVw, Vector3d(0.5, 0, 0.4), 0.4).touching);   // d == r
}

TEST(WallGeometry, DiskRimIsContinuousWithFace) {
  // Tilted, off-origin disk: at the radius the face and rim formulas must agree.
  const Vector3d n = Vector3d(0.2, -0.3, 1.0).normalized();
  const auto g = WallGeometry::disk(Vector3d(0.1, 0.2, 0.3), n, 0.75);
  const Vector3d u = n.unitOrthogonal();
  const double d = 0.05, r = 0.08;
  const auto in = wall_contact(g, kVw, g.point + (0.75 - 1e-9) * u + d * n, r);
  const auto out = wall_contact(g, kVw, g.point + (0.75 + 1e-9) * u + d * n, r);
  ASSERT_TRUE(in.touching && out.touching);
  EXPECT_EQ(in.feature, WallFeature::face);
  EXPECT_EQ(out.feature, WallFeature::rim);
  EXPECT_NEAR(in.delta, out.delta, 1e-12);
  expect_vec(in.normal, out.normal, 1e-7);
  expect_vec(in.point, out.point, 1e-8);
}

TEST(WallGeometry, CylinderInside) {
  const auto g = WallGeometry::cylinder_inside(Vector3d::Zero(), Vector3d(0, 0, 1), 1.0, 0.0, 2.0);
  EXPECT_FALSE(wall_contact(g, kVw, Vector3d(0.1, 0, 1), 0.5).touching);  // near the axis
  EXPECT_FALSE(wall_contact(g, kVw, Vector3d(0, 0, 1), 0.5).touching);    // on the axis
  EXPECT_FALSE(wall_contact(g, kVw, Vector3d(0, 0, 1), 2.0).touching);    // degenerate: none
  EXPECT_FALSE(wall_contact(g, kVw, Vector3d(0.6, 0, 1), 0.4).touching);  // gap == r
  {
    const auto c = expect_contact(g, Vector3d(0.7, 0, 1), 0.4, WallFeature::face, 0.1);
    expect_vec(c.normal, Vector3d(-1, 0, 0));
    expect_vec(c.point, Vector3d(1, 0, 1));
  }
  {
    const Vector3d x(0, -0.8, 0.5);
    const auto c = wall_contact(g, kVw, x, 0.25);
    expect_consistent(c, x, 0.25);
    EXPECT_NEAR(c.delta, 0.05, 1e-14);
    expect_vec(c.normal, Vector3d(0, 1, 0));
  }
  {  // escaped centre inside the z-range: still pushed back towards the axis
    const Vector3d x(1.1, 0, 1);
    const auto c = wall_contact(g, kVw, x, 0.4);
    expect_consistent(c, x, 0.4);
    EXPECT_NEAR(c.delta, 0.5, 1e-14);
    expect_vec(c.normal, Vector3d(-1, 0, 0));
  }
  {  // above zmax: edge circle at (1,0,2)
    const auto c =
        expect_contact(g, Vector3d(0.8, 0, 2.1), 0.3, WallFeature::rim, 0.3 - std::sqrt(0.05));
    expect_vec(c.normal, Vector3d(-0.2, 0, 0.1) / std::sqrt(0.05));
    expect_vec(c.point, Vector3d(1, 0, 2));
  }
  {  // below zmin: edge circle at (1,0,0)
    const Vector3d x(0.8, 0, -0.1);
    const auto c = wall_contact(g, kVw, x, 0.3);
    expect_consistent(c, x, 0.3);
    expect_vec(c.normal, Vector3d(-0.2, 0, -0.1) / std::sqrt(0.05));
  }
  EXPECT_FALSE(wall_contact(g, kVw, Vector3d(0.5, 0, 2.1), 0.3).touching);  // clear of the edge
  EXPECT_FALSE(wall_contact(g, kVw, Vector3d(1.1, 0, 2.1), 0.3).touching);  // outside, past end
  EXPECT_FALSE(wall_contact(g, kVw, Vector3d(0.7, 0, 2.5), 0.4).touching);  // far above

  // Continuity across zmax for a centre inside the tube.
  const auto a = wall_contact(g, kVw, Vector3d(0.9, 0, 2.0 - 1e-10), 0.2);
  const auto b = wall_contact(g, kVw, Vector3d(0.9, 0, 2.0 + 1e-10), 0.2);
  ASSERT_TRUE(a.touching && b.touching);
  EXPECT_NEAR(a.delta, b.delta, 1e-12);
  expect_vec(a.normal, b.normal, 1e-8);

  // Unbounded cylinder: no end.
  const auto inf = WallGeometry::cylinder_inside(Vector3d::Zero(), Vector3d(0, 0, 1), 1.0);
  EXPECT_TRUE(wall_contact(inf, kVw, Vector3d(0.7, 0, 100), 0.4).touching);

  // The z-range is relative to the axis point (moves with the wall).
  const auto moved = WallGeometry::cylinder_inside(Vector3d(0, 0, 5), Vector3d(0, 0, 1), 1.0, 0, 2);
  EXPECT_FALSE(wall_contact(moved, kVw, Vector3d(0.7, 0, 1), 0.4).touching);
  EXPECT_TRUE(wall_contact(moved, kVw, Vector3d(0.7, 0, 6), 0.4).touching);
}

TEST(WallGeometry, CylinderTiltedAxis) {
  const Vector3d k = Vector3d(1, 1, 0).normalized();
  const auto g = WallGeometry::cylinder_inside(Vector3d(1, 2, 3), k, 0.5);
  const Vector3d radial = Vector3d(0, 0, 1);  // perpendicular to k
  const Vector3d x = g.point + 3.0 * k + 0.45 * radial;
  const auto c = wall_contact(g, kVw, x, 0.1);
  expect_consistent(c, x, 0.1);
  EXPECT_NEAR(c.delta, 0.05, 1e-14);
  expect_vec(c.normal, -radial);
}
