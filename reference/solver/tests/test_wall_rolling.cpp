// Wall rolling friction on a clump (SPEC §3 on a wall, the arm fixed by issue 7): a paired
// particle lying on a frictionless Hertz–Mindlin platen, spinning about the vertical axis. Each
// sphere carries m g / 2 at the static Hertz overlap delta0 and its contact point lies at
// R = sqrt(a^2 + (r - delta0)^2) from the centre of mass (a = half the centre distance), so the
// couple is the constant mu_r m g R along -omega_hat and the spin falls linearly,
//     omega(t) = omega0 - mu_r m g R t / I3   (I3: moment about the vertical axis),
// until the no-reversal cap stops it at zero. The arm r - delta (the lone-sphere arm, what the
// solver used for clump spheres before) would give a deceleration 10.6 % smaller.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "reference/solver/builder.hpp"
#include "reference/solver/solver.hpp"

using namespace demkit::ref;
using V3 = Eigen::Vector3d;

TEST(WallRolling, SpinningPairedParticleDeceleratesWithTheTrueArm) {
  const double r = 0.5e-3, a = 0.25e-3, g = 9.81, mu_r = 0.05, omega0 = 10.0, dt = 1e-6;
  HertzMindlinParams hm;  // SPEC §4 defaults: Gp 1e7, nu 0.3, Gw 1e10, nu_w 0.25
  hm.e = 0.4;
  hm.mu_wall = 0.0;  // frictionless: the contact points slide freely, only the couple acts
  const WallLaw platen = make_wall_law(hm, false, mu_r);
  DemSystem s;
  EepaParams none;
  none.k1 = none.k2 = 1000;
  set_uniform_law(s, none);
  const Clump pair = paired_particle(2 * r, 2 * a, 1e4);
  const double m = pair.mass, I3 = pair.principal_moments.z();
  // Static Hertz overlap of each sphere under m g / 2: (4/3) E* sqrt(r) delta^1.5 = m g / 2.
  const double delta0 = std::pow(3 * m * g / (8 * platen.hm.E_star * std::sqrt(r)), 2.0 / 3.0);
  const Eigen::Quaterniond lying(Eigen::AngleAxisd(std::numbers::pi / 2, V3::UnitX()));
  add_clump_body(s, pair, V3(0, 0, r - delta0), lying, 0, V3::Zero(), V3(0, 0, omega0));
  add_wall(s, WallGeometry::plane(V3::Zero(), V3(0, 0, 1)), platen, "platen");
  s.gravity = V3(0, 0, -g);
  s.dt = dt;
  Solver solver(std::move(s));
  const double R = std::hypot(a, r - delta0);
  const double alpha = mu_r * m * g * R / I3;
  const std::uint64_t steps = 3000;  // 3 ms, about half of the stopping time
  solver.run(steps);
  const V3 w = solver.system().bodies.omega[0];
  const double t = static_cast<double>(steps) * dt;
  // The couple is constant and velocity Verlet integrates a constant torque exactly: round-off
  // only (the vertical force balance is exact to ~1e-15 at the static overlap).
  EXPECT_NEAR((omega0 - w.z()) / (alpha * t), 1.0, 1e-9);
  EXPECT_LT(std::hypot(w.x(), w.y()), 1e-9 * omega0);
  EXPECT_EQ(solver.system().walls.load[0].contacts, 2u);
  // Past the stopping time the cap lands the spin on zero instead of reversing it.
  solver.run(static_cast<std::uint64_t>(1.5 * omega0 / alpha / dt));
  EXPECT_LT(solver.system().bodies.omega[0].norm(), 1e-6 * alpha * dt)
      << "spin left after the stop: " << solver.system().bodies.omega[0].transpose();
}
