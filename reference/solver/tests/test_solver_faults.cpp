// Targeted solver tests (issue 10 item 9): each one aims at a single-line fault that the kit's
// other tests let through, and compares the solver with a closed form. The fault each test
// catches is named in its comment (each was seeded by hand once and seen to fail the test).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "reference/body/clump.hpp"
#include "reference/solver/builder.hpp"
#include "reference/solver/solver.hpp"
#include "reference/solver/tests/test_laws.hpp"

using namespace demkit::ref;
using V3 = Eigen::Vector3d;

namespace {

constexpr double kR = 0.5e-3, kRho = 1e4;
const double kMass = kRho * 4.0 / 3.0 * std::numbers::pi * kR * kR * kR;
const double kInertia = 0.4 * kMass * kR * kR;

EepaParams law(double k2, double e, double mu, double mu_r = 0) {
  return test_laws::law(k2, 0, e, mu, mu_r);
}

// SPEC §1 dashpot coefficient sqrt(4 m k / (1 + (pi / ln e)^2)), written out.
double beta(double k, double e, double m) {
  const double q = std::numbers::pi / std::log(e);
  return std::sqrt(4 * m * k / (1 + q * q));
}

void hold_still(DemSystem& s) {
  auto& b = s.bodies;
  for (std::size_t i = 0; i < b.size(); ++i) {
    b.velocity[i].setZero();
    b.omega[i].setZero();
    b.angular_momentum_body[i].setZero();
  }
}

}  // namespace

// Faults: the solver keeping the tangential spring, or the plastic overlap, of a pair that
// separated (the kernels' own reset is tested elsewhere; this is the solver's).
TEST(SolverFaults, ContactHistoryEndsWhenAPairSeparates) {
  DemSystem s;
  set_uniform_law(s, law(3500, 0.4, 0.5));
  const double d1 = 2e-5, d2 = 5e-6;  // first overlap; second, below lambda_p d1 = 1.43e-5
  add_sphere_body(s, V3::Zero(), kR, kRho, 0, V3(0, 0.01, 0));  // slides along y: spring builds
  add_sphere_body(s, V3(2 * kR - d1, 0, 0), kR, kRho);
  s.dt = 1e-7;
  Solver solver(std::move(s));
  solver.run(50);
  const std::size_t builds = solver.neighbor_builds();
  ASSERT_NE(solver.body_force()[0].y(), 0.0) << "the tangential spring must be loaded";
  // Separate (a gap of 1 um, the pair stays listed), then touch again at rest with d2.
  auto& b = solver.system().bodies;
  b.position[0].setZero();
  b.position[1] = V3(2 * kR + 1e-6, 0, 0);
  hold_still(solver.system());
  solver.step();
  EXPECT_EQ(solver.sphere_contacts(), 0u);
  b.position[0].setZero();
  b.position[1] = V3(2 * kR - d2, 0, 0);
  hold_still(solver.system());
  solver.step();
  ASSERT_EQ(solver.neighbor_builds(), builds) << "a rebuild would hide a stale history";
  // A new contact: virgin loading k1 d2 (no plastic overlap), no tangential force (no spring, no
  // relative motion). The normal points from body 1 to body 0 (-x).
  const V3 F = solver.body_force()[0];
  EXPECT_NEAR(F.x() / (-1000 * d2), 1.0, 1e-9);
  EXPECT_LT(std::abs(F.y()) + std::abs(F.z()), 1e-12 * std::abs(F.x()));
}

// Fault: the lever of a wall contact taken as r instead of r - delta (contact point on the wall
// surface). A spinning sphere pressed 0.1 r into a linear frictional wall: at the first force
// evaluation the contact point slides at (r - delta) w, the spring and dashpot give
// F_x = (kt dt + beta_t) (r - delta) w and the torque about the centre is -(r - delta) F_x.
TEST(SolverFaults, LinearWallLeverIsRadiusMinusOverlap) {
  const double delta = 5e-5, w = 10, dt = 1e-7, kt = 2000.0 / 7;
  DemSystem s;
  set_uniform_law(s, law(1000, 0.4, 0.5));
  add_sphere_body(s, V3(0, 0, kR - delta), kR, kRho, 0, V3::Zero(), V3(0, w, 0));
  add_linear_wall(s, WallGeometry::plane(V3::Zero(), V3(0, 0, 1)), law(1000, 0.4, 0.5), "floor");
  s.dt = dt;
  const Solver solver(std::move(s));
  const double a = kR - delta;
  const double Fx = (kt * dt + beta(kt, 0.4, kMass)) * a * w;
  EXPECT_NEAR(solver.body_force()[0].x() / Fx, 1.0, 1e-12);
  EXPECT_NEAR(solver.body_force()[0].z() / (1000 * delta), 1.0, 1e-12);
  EXPECT_NEAR(solver.body_torque()[0].y() / (-a * Fx), 1.0, 1e-12);
}

// Fault: the contact point of a clump pair taken on sphere j's surface (r_j) instead of the
// middle of the overlap (r_j - delta/2). Sphere 0 spins about z against sphere 1 at rest, an
// overlap of 0.2 r: the contact point slides at (r - delta/2) w along y, so
// F_y = -(kt dt + beta_t(m*)) (r - delta/2) w. With a far clump in the scene the solver runs its
// clump kernel; without it the sphere kernel; both must give the closed form.
TEST(SolverFaults, PairContactPointIsTheMiddleOfTheOverlap) {
  const double delta = 1e-4, w = 10, dt = 1e-7, kt = 2000.0 / 7;
  for (bool clumps : {true, false}) {
    DemSystem s;
    set_uniform_law(s, law(1000, 0.4, 0.5));
    add_sphere_body(s, V3::Zero(), kR, kRho, 0, V3::Zero(), V3(0, 0, w));
    add_sphere_body(s, V3(2 * kR - delta, 0, 0), kR, kRho);
    if (clumps) add_clump_body(s, paired_particle(), V3(0.02, 0, 0));
    s.dt = dt;
    const Solver solver(std::move(s));
    ASSERT_EQ(solver.features().clumps, clumps);
    const double wz = solver.system().bodies.omega[0].z();
    const double a = kR - 0.5 * delta;
    const double Fy = -(kt * dt + beta(kt, 0.4, 0.5 * kMass)) * a * wz;
    EXPECT_NEAR(solver.body_force()[0].y() / Fy, 1.0, 1e-12) << (clumps ? "clumps" : "spheres");
    EXPECT_NEAR(solver.body_torque()[0].z() / (a * Fy), 1.0, 1e-12)
        << (clumps ? "clumps" : "spheres");
  }
}

// Fault: the dashpots' predicted spin without its half-kick (w(t+dt/2) where the velocity is
// predicted to t + dt). A sphere rolling from rest on a sticky linear floor under a tilted
// gravity (20 degrees): once the spring's transient has decayed (damping rate ~7e3 /s) it rolls
// without slip, v_x = (r - delta) w_y, with the closed-form acceleration
// g sin / (1 + I / (m (r - delta)^2)). A spin predicted half a step behind the velocity leaves a
// slip velocity of dt/2 times the acceleration (1.2e-6 m/s here).
TEST(SolverFaults, RollingWithoutSlipNeedsThePredictedSpin) {
  const double th = 20 * std::numbers::pi / 180, g = 9.81, dt = 1e-6, k = 1000;
  DemSystem s;
  set_uniform_law(s, law(1000, 0.4, 10));
  const double delta = kMass * g * std::cos(th) / k;  // static overlap of the linear floor
  add_sphere_body(s, V3(0, 0, kR - delta), kR, kRho);
  add_linear_wall(s, WallGeometry::plane(V3::Zero(), V3(0, 0, 1)), law(1000, 0.4, 10), "floor");
  s.gravity = V3(g * std::sin(th), 0, -g * std::cos(th));
  s.dt = dt;
  Solver solver(std::move(s));
  solver.run(10000);  // 10 ms
  const auto& b = solver.system().bodies;
  const double a = kR - delta;
  const double acc = g * std::sin(th) / (1 + kInertia / (kMass * a * a));
  const double v1 = b.velocity[0].x(), t1 = solver.time();
  const double slip = v1 - a * b.omega[0].y();
  EXPECT_LT(std::abs(slip), 1e-3 * 0.5 * dt * acc) << "slip velocity " << slip;
  solver.run(1000);
  // The acceleration over the last ms against the closed form (round-off: 1e-9).
  EXPECT_NEAR((b.velocity[0].x() - v1) / (solver.time() - t1) / acc, 1.0, 1e-9);
}

// Fault: the wall-motion trigger of the wall candidate lists at a full skin instead of half a
// skin (the lists hold the spheres within two skins; the invariant that keeps every touching
// sphere listed allows a wall half a skin of travel between builds). A wall moving 10 skins
// towards a still sphere rebuilds them every half skin: 20 times, plus the initial build.
TEST(SolverFaults, WallCandidatesRebuiltEveryHalfSkinOfWallTravel) {
  DemSystem s;
  set_uniform_law(s, law(1000, 0.4, 0.5));
  add_sphere_body(s, V3::Zero(), kR, kRho);
  HertzMindlinParams hm;
  hm.e = 0.4;
  const std::size_t w =
      add_wall(s, WallGeometry::plane(V3(0, 0, -5e-3), V3(0, 0, 1)), hm, "platen");
  s.walls.set_program(w, {MotionSegment::forever(V3(0, 0, 0.1))});
  s.dt = 1e-6;
  SolverOptions opt;
  opt.skin = 1e-4;
  Solver solver(std::move(s), opt);
  const std::size_t first = solver.wall_list_builds();
  solver.run(10000);  // 1 mm = 10 skins of travel
  EXPECT_EQ(solver.neighbor_builds(), 1u);
  const std::size_t builds = solver.wall_list_builds() - first;
  EXPECT_GE(builds, 19u);
  EXPECT_LE(builds, 20u);
}

// Fault: rolling friction from the total normal force f_n instead of f_hys (SPEC §3). Sphere 0
// approaches sphere 1 fast (the dashpot force is 1.5 f_hys) spinning about the normal: the only
// torque is the rolling couple -mu_r k1 delta (r - delta/2) w_hat.
TEST(SolverFaults, RollingTorqueUsesTheHysteresisForce) {
  const double delta = 2e-5, w = 100, mu_r = 0.1;
  DemSystem s;
  set_uniform_law(s, law(1000, 0.1, 0, mu_r));
  add_sphere_body(s, V3::Zero(), kR, kRho, 0, V3(0.5, 0, 0), V3(w, 0, 0));
  add_sphere_body(s, V3(2 * kR - delta, 0, 0), kR, kRho);
  s.dt = 1e-7;
  const Solver solver(std::move(s));
  const double f_hys = 1000 * delta;
  ASSERT_GT(std::abs(solver.body_force()[0].x()), 2 * f_hys) << "the dashpot must matter";
  const V3 T = solver.body_torque()[0];
  EXPECT_NEAR(T.x() / (-mu_r * f_hys * (kR - 0.5 * delta)), 1.0, 1e-12);
  EXPECT_EQ(T.y(), 0.0);
  EXPECT_EQ(T.z(), 0.0);
}

// Fault: the clump inertia without the parallel-axis shift to the centre of mass. Two disjoint
// spheres of radii 0.5 and 0.3, centres 1 apart: axial moment sum 2/5 m_k r_k^2, transverse
// moment sum (2/5 m_k r_k^2 + m_k d_k^2), d_k the distance of centre k from the centre of mass.
// (The paired particle is symmetric about the mean of its centres, so it cannot see this fault.)
TEST(SolverFaults, ClumpInertiaIsAboutTheCentreOfMass) {
  const std::vector<V3> c = {V3::Zero(), V3(1, 0, 0)};
  const std::vector<double> r = {0.5, 0.3};
  const Clump clump = Clump::from_spheres(c, r, 2.0);
  double m = 0, mx = 0, axial = 0;
  std::vector<double> mk;
  for (std::size_t k = 0; k < 2; ++k) {
    mk.push_back(2.0 * 4.0 / 3.0 * std::numbers::pi * r[k] * r[k] * r[k]);
    m += mk[k];
    mx += mk[k] * c[k].x();
    axial += 0.4 * mk[k] * r[k] * r[k];
  }
  const double xc = mx / m;
  double transverse = axial;
  for (std::size_t k = 0; k < 2; ++k)
    transverse += mk[k] * (c[k].x() - xc) * (c[k].x() - xc);
  EXPECT_NEAR(clump.mass / m, 1.0, 1e-13);
  EXPECT_NEAR(clump.principal_moments(0) / axial, 1.0, 1e-12);
  EXPECT_NEAR(clump.principal_moments(1) / transverse, 1.0, 1e-12);
  EXPECT_NEAR(clump.principal_moments(2) / transverse, 1.0, 1e-12);
  // The body sits at its centre of mass: the offsets' mass-weighted mean is zero.
  EXPECT_LT((mk[0] * clump.offsets[0] + mk[1] * clump.offsets[1]).norm(), 1e-14 * m);
}
