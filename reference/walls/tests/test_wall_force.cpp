// Particle–wall Hertz–Mindlin force: kinematics, and dynamics integrated with velocity Verlet
// through the WallSet step loop (the order documented in wall_set.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "reference/walls/wall_set.hpp"

using namespace demkit::ref;
using Eigen::Vector3d;

namespace {

// The paper's particle scale: d = 1 mm, rho = 1e4 kg/m^3.
constexpr double kR = 5e-4;
const double kMass = 1e4 * 4.0 / 3.0 * M_PI * kR * kR * kR;
const double kInertia = 0.4 * kMass * kR * kR;

WallLaw law(double e, double mu = 0.0, bool clamp_tension = false, double mu_r = 0.0) {
  HertzMindlinParams p;  // Gp 1e7, nu 0.3, Gw 1e10, nuw 0.25 (SPEC §4)
  p.e = e;
  p.mu_wall = mu;
  return make_wall_law(p, clamp_tension, mu_r);
}

struct Ball {
  Vector3d x, v, w = Vector3d::Zero();
  Vector3d F = Vector3d::Zero(), T = Vector3d::Zero();
  std::vector<TangentialState> hist = {};
};

void compute_forces(WallSet& walls, Ball& b, const Vector3d& g, double dt) {
  walls.begin_step();
  b.F = kMass * g;
  b.T.setZero();
  b.hist.resize(walls.size());
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const WallContact c = walls.contact(w, b.x, kR);
    const WallForce f = wall_contact_force(walls.law[w], kMass, kR, c, b.v, b.w, b.hist[w], dt);
    if (!c.touching) continue;
    b.F += f.force;
    b.T += f.torque;
    walls.add_contact(w, f);
  }
}

// One velocity-Verlet step (forces see the half-step velocity, as in reference/integrate).
void step(WallSet& walls, Ball& b, const Vector3d& g, double dt) {
  b.v += 0.5 * dt / kMass * b.F;
  b.w += 0.5 * dt / kInertia * b.T;
  b.x += dt * b.v;
  walls.step_motion(dt);
  compute_forces(walls, b, g, dt);
  b.v += 0.5 * dt / kMass * b.F;
  b.w += 0.5 * dt / kInertia * b.T;
}

}  // namespace

TEST(WallForce, KinematicsAndTorque) {
  const auto c = law(0.5, 0.1);
  const auto g = WallGeometry::plane(Vector3d::Zero(), Vector3d(0, 0, 1));
  const Vector3d vw(0.01, 0.0, 0.002);
  const Vector3d x(0, 0, kR - 1e-6);
  const WallContact gc = wall_contact(g, vw, x, kR);
  ASSERT_TRUE(gc.touching);
  const Vector3d v(0.02, 0.0, -0.01), w(0, 5.0, 0);
  TangentialState h;
  const WallForce f = wall_contact_force(c, kMass, kR, gc, v, w, h, 1e-7);
  // Sphere velocity at the contact point: v + w x (-(R - delta) z); relative to the wall.
  const Vector3d arm(0, 0, -(kR - 1e-6));
  const Vector3d vrel = v + w.cross(arm) - vw;
  const HertzNormal hn = hertz_normal(c.hm, kR, kMass, 1e-6, -vrel.z());
  EXPECT_NEAR(f.f_n, hn.f_n, 1e-15);
  EXPECT_NEAR(f.f_hys, hn.f_elastic, 1e-15);
  EXPECT_NEAR(f.force.z(), hn.f_n, 1e-15);
  EXPECT_GT(hn.f_damp, 0.0);  // approaching: the dashpot repels
  EXPECT_GT(f.f_n, f.f_hys);
  const double St = 8 * c.hm.G_star * std::sqrt(kR * 1e-6);
  const double vt = vrel.x();
  EXPECT_NEAR(f.force.x(), -St * vt * 1e-7 - c.hm.damping * std::sqrt(St * kMass) * vt, 1e-15);
  EXPECT_EQ(f.force.y(), 0.0);
  const Vector3d T = arm.cross(Vector3d(f.force.x(), 0, 0));
  EXPECT_NEAR((f.torque - T).norm(), 0.0, 1e-20);
  // Leaving the contact resets the history.
  EXPECT_NE(h.f_ts.norm(), 0.0);
  const WallForce none = wall_contact_force(c, kMass, kR, WallContact{}, v, w, h, 1e-7);
  EXPECT_EQ(none.force, Vector3d::Zero());
  EXPECT_EQ(h.f_ts, Vector3d::Zero());
}

TEST(WallForce, ClampTensionAndRollingHook) {
  const auto c = law(0.3);
  const auto g = WallGeometry::plane(Vector3d::Zero(), Vector3d(0, 0, 1));
  const WallContact gc = wall_contact(g, Vector3d::Zero(), Vector3d(0, 0, kR - 1e-9), kR);
  TangentialState h;
  const Vector3d leaving(0, 0, 0.1);
  const WallForce lit = wall_contact_force(c, kMass, kR, gc, leaving, Vector3d::Zero(), h, 1e-7);
  EXPECT_LT(lit.f_n, 0.0);  // viscous tension of a fast separating contact (literal SPEC §4)
  const WallLaw clamped = law(0.3, 0.0, true, 0.01);
  const Vector3d spin(0, 0, -3.0);
  const WallForce cl = wall_contact_force(clamped, kMass, kR, gc, leaving, spin, h, 1e-7);
  EXPECT_EQ(cl.f_n, 0.0);
  EXPECT_EQ(cl.force.z(), 0.0);
  // Rolling couple -mu_r |F_el| (R - delta) omega_hat (the spin here is normal: no Mindlin part).
  EXPECT_NEAR(cl.torque.z(), 0.01 * cl.f_hys * (kR - 1e-9), 1e-22);
  // The arm and the no-reversal cap are the caller's: a clump's arm, and a cap below the couple.
  const WallForce arm = wall_contact_force(clamped, kMass, kR, gc, leaving, spin, h, 1e-7, 2e-3);
  EXPECT_NEAR(arm.torque.z(), 0.01 * arm.f_hys * 2e-3, 1e-22);
  const WallForce capped =
      wall_contact_force(clamped, kMass, kR, gc, leaving, spin, h, 1e-7, 2e-3, 1e-13);
  EXPECT_NEAR(capped.torque.z(), 1e-13, 1e-25);  // the couple alone would be 5.4e-13
}

TEST(WallForce, SphereRestsAtStaticHertzOverlap) {
  // Sphere released touching a plane under gravity, damped (e = 0.3) until at rest:
  // delta = (3 m g / (4 E* sqrt R))^(2/3).
  WallSet walls;
  const auto bottom =
      walls.add(WallGeometry::plane(Vector3d::Zero(), Vector3d(0, 0, 1)), law(0.3, 0.1), "bottom");
  const Vector3d g(0, 0, -9.81);
  const double dt = 1e-7;
  Ball b{Vector3d(0, 0, kR), Vector3d::Zero()};
  compute_forces(walls, b, g, dt);
  for (int i = 0; i < 80000; ++i)
    step(walls, b, g, dt);  // 8 ms ~ 12 periods of 0.64 ms
  const double E = walls.law[bottom].hm.E_star;
  const double expected = std::pow(3 * kMass * 9.81 / (4 * E * std::sqrt(kR)), 2.0 / 3.0);
  const double delta = kR - b.x.z();
  // Tolerance 1e-8 (measured 2e-10): the velocity-Verlet fixed point is exact; what remains is
  // the decayed transient (damping ratio ~0.33 over ~12 periods).
  EXPECT_NEAR(delta / expected, 1.0, 1e-8) << "delta " << delta << " expected " << expected;
  EXPECT_LT(std::abs(b.v.z()), 1e-9);
  EXPECT_NEAR(walls.normal_load(bottom), kMass * 9.81, 1e-6 * kMass * 9.81);
  EXPECT_EQ(walls.load[bottom].contacts, 1u);
}

TEST(WallForce, ElasticBounceKeepsSpeed) {
  // e = 1, no gravity: the rebound speed equals the approach speed (Hertz force is continuous at
  // delta = 0, velocity Verlet is symplectic; error O(dt^2)). Frictional platen, normal impact.
  WallSet walls;
  walls.add(WallGeometry::plane(Vector3d::Zero(), Vector3d(0, 0, 1)), law(1.0, 0.1));
  const double v0 = 0.1, dt = 2e-8;  // contact time ~1.7e-4 s: ~8000 steps in contact
  Ball b{Vector3d(0, 0, kR + 1e-6), Vector3d(0, 0, -v0)};
  const Vector3d g = Vector3d::Zero();
  compute_forces(walls, b, g, dt);
  bool touched = false;
  for (int i = 0; i < 200000; ++i) {
    step(walls, b, g, dt);
    touched = touched || walls.load[0].contacts > 0;
    if (touched && b.x.z() > kR + 1e-6) break;
  }
  ASSERT_TRUE(touched);
  EXPECT_NEAR(b.v.norm() / v0, 1.0, 1e-8);  // measured 1.5e-11 at this dt
  EXPECT_GT(b.v.z(), 0.0);
}

TEST(WallForce, ObliqueFrictionlessBounceOnMovingDisk) {
  // A frictionless platen rising at u hits a sphere moving at (vx, 0, -vz): in the wall frame an
  // elastic reflection, so the sphere leaves with (vx, 0, vz + 2u) and no spin.
  WallSet walls;
  const auto disk = walls.add(WallGeometry::disk(Vector3d(0, 0, -2e-6), Vector3d(0, 0, 1), 5e-3),
                              law(1.0, 0.0), "platen");
  const double u = 0.02, vx = 0.03, vz = 0.05, dt = 2e-8;
  walls.set_program(disk, {MotionSegment::forever(Vector3d(0, 0, u))});
  Ball b{Vector3d(0, 0, kR), Vector3d(vx, 0, -vz)};
  const Vector3d g = Vector3d::Zero();
  compute_forces(walls, b, g, dt);
  bool touched = false;
  for (int i = 0; i < 400000; ++i) {
    step(walls, b, g, dt);
    touched = touched || walls.load[disk].contacts > 0;
    if (touched && walls.load[disk].contacts == 0) break;
  }
  ASSERT_TRUE(touched);
  EXPECT_NEAR(b.v.x(), vx, 1e-12);
  EXPECT_NEAR(b.v.z() / (vz + 2 * u), 1.0, 1e-8);  // measured 2e-11 at this dt
  EXPECT_EQ(b.w, Vector3d::Zero());
}
