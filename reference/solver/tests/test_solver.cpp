// Whole-solver tests against closed forms and conservation laws, plus determinism (1 vs 2
// threads) and checkpoint/restart, both bitwise.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "reference/solver/builder.hpp"
#include "reference/solver/solver.hpp"
#include "reference/solver/tests/test_laws.hpp"

using namespace demkit::ref;
using V3 = Eigen::Vector3d;

namespace {

using test_laws::law;

// Spheres (or paired clumps) on a jittered lattice inside a cylinder of radius 7.5 mm above a
// floor, falling under gravity; adhesive EEPA with friction and rolling.
DemSystem falling_bed(int n, bool clumps, unsigned seed) {
  DemSystem s;
  set_uniform_law(s, law(3500, -0.003, 0.4, 0.5, 0.001));
  s.gravity = V3(0, 0, -9.81);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  const double pitch = 1.6e-3;
  int placed = 0;
  const Clump pair = paired_particle();
  for (int layer = 0; placed < n; ++layer)
    for (int a = -4; a <= 4 && placed < n; ++a)
      for (int b = -4; b <= 4 && placed < n; ++b) {
        const V3 x(a * pitch + 1e-4 * u(rng), b * pitch + 1e-4 * u(rng), 1e-3 + layer * pitch);
        if (std::hypot(x.x(), x.y()) > 6.5e-3) continue;
        const V3 v(0.3 * u(rng), 0.3 * u(rng), -0.1 + 0.3 * u(rng));
        if (clumps)
          add_clump_body(
              s, pair, x,
              Eigen::Quaterniond(Eigen::AngleAxisd(3 * u(rng), V3(u(rng), u(rng), 1).normalized())),
              0, v);
        else
          add_sphere_body(s, x, 0.5e-3, 1e4, 0, v);
        ++placed;
      }
  HertzMindlinParams hm;
  hm.e = 0.4;
  hm.mu_wall = 0.1;
  add_wall(s, WallGeometry::plane(V3::Zero(), V3(0, 0, 1)), hm, "floor");
  hm.mu_wall = 0;
  add_wall(s, WallGeometry::cylinder_inside(V3::Zero(), V3(0, 0, 1), 7.5e-3), hm, "side");
  s.dt = 2e-6;
  return s;
}

bool same_bits(const Solver& a, const Solver& b) {
  const auto& A = a.system().bodies;
  const auto& B = b.system().bodies;
  for (std::size_t i = 0; i < A.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      if (A.position[i][c] != B.position[i][c] || A.velocity[i][c] != B.velocity[i][c] ||
          A.omega[i][c] != B.omega[i][c])
        return false;
    }
    if (A.orientation[i].coeffs() != B.orientation[i].coeffs()) return false;
  }
  return true;
}

}  // namespace

TEST(Solver, HeadOnLinearCollisionRestitution) {
  // Two spheres, m* = 2.618e-6 kg, k = 1 kN/m, e = 0.4: restitution exactly e in the continuum.
  // Without event handling the last in-contact step carries the dashpot impulse beta v dt / m*
  // for a fraction of a step: |error| <= 2 zeta omega dt e ~ 2.2e-3 at dt = 0.01 sqrt(m*/k).
  DemSystem s;
  set_uniform_law(s, law());
  add_sphere_body(s, V3(-0.5e-3 - 1e-9, 0, 0), 0.5e-3, 1e4, 0, V3(0.05, 0, 0));
  add_sphere_body(s, V3(0.5e-3 + 1e-9, 0, 0), 0.5e-3, 1e4, 0, V3(-0.05, 0, 0));
  const double mstar = 0.5 * s.bodies.mass[0];
  s.dt = 0.01 * std::sqrt(mstar / 1000);
  Solver solver(std::move(s));
  solver.run(static_cast<std::uint64_t>(4e-4 / solver.system().dt));
  const auto& b = solver.system().bodies;
  const double e = (b.velocity[1].x() - b.velocity[0].x()) / 0.1;
  EXPECT_NEAR(e, 0.4, 2.2e-3);
  EXPECT_EQ(solver.sphere_contacts(), 0u);
}

TEST(Solver, LinearMomentumConservedWithoutWallsOrGravity) {
  auto s = falling_bed(150, false, 7);
  s.gravity.setZero();
  s.walls = WallSet{};
  // converge the bodies so they collide
  for (std::size_t i = 0; i < s.bodies.size(); ++i)
    s.bodies.velocity[i] = -20.0 * s.bodies.position[i] + V3(0, 0, 0.06);
  Solver solver(std::move(s));
  auto momentum = [&] {
    V3 p = V3::Zero();
    double scale = 0;
    for (std::size_t i = 0; i < solver.system().bodies.size(); ++i) {
      p += solver.system().bodies.mass[i] * solver.system().bodies.velocity[i];
      scale += solver.system().bodies.mass[i] * solver.system().bodies.velocity[i].norm();
    }
    return std::pair{p, scale};
  };
  const auto [p0, scale] = momentum();
  solver.run(3000);
  EXPECT_GT(solver.neighbor_builds(), 1u);
  const auto [p1, unused] = momentum();
  // pair forces are applied as +F / -F from one slot: conservation to round-off
  EXPECT_LT((p1 - p0).norm(), 1e-12 * scale);
}

TEST(Solver, BitwiseIdenticalForOneAndTwoThreads) {
  for (bool clumps : {false, true}) {
    // min_parallel = 0: the two-thread run really splits every loop, however small
    Solver one(falling_bed(120, clumps, 3), SolverOptions{1, -1, 0});
    Solver two(falling_bed(120, clumps, 3), SolverOptions{2, -1, 0});
    one.run(1500);
    two.run(1500);
    EXPECT_GT(one.sphere_contacts(), 20u) << "the test must exercise contacts";
    EXPECT_TRUE(same_bits(one, two)) << (clumps ? "clumps" : "spheres");
  }
}

// A small bed, where moving the cut of the bodies between two threads can make a quarter of the
// pairs shared: such a cut is not taken (the slots the solver would fall back to need lists only a
// neighbour build makes), and the bits stay the one-thread ones whatever was asked for.
TEST(Solver, ACutThatSharesTooManyPairsIsNotTaken) {
  for (bool clumps : {false, true}) {
    Solver one(falling_bed(120, clumps, 3), SolverOptions{1, -1, 0});
    SolverOptions opt{2, -1, 0};
    opt.rebalance_every = 0;
    Solver two(falling_bed(120, clumps, 3), opt);
    one.run(1500);
    for (int k = 0; k < 15; ++k) {
      two.run(100);
      if (!two.owner_sums()) continue;
      const std::vector<std::size_t> before = two.body_cut();
      // thread 0 a hundred times slower, then thread 1: cuts near either end
      two.recut_bodies(k % 2 ? std::vector<double>{1.0, 100.0} : std::vector<double>{100.0, 1.0});
      EXPECT_TRUE(two.owner_sums()) << "step " << two.steps();
      if (two.body_cut() == before) continue;
      EXPECT_EQ(two.body_cut().size(), 3u);
    }
    EXPECT_TRUE(same_bits(one, two)) << (clumps ? "clumps" : "spheres");
  }
}

TEST(Solver, CheckpointRestartReproducesBitwise) {
  for (bool clumps : {false, true}) {
    Solver straight(falling_bed(100, clumps, 5));
    straight.run(3000);
    Solver first(falling_bed(100, clumps, 5));
    first.run(1500);
    std::stringstream buf;
    first.save_checkpoint(buf);
    Solver resumed(falling_bed(100, clumps, 5));
    resumed.load_checkpoint(buf);
    EXPECT_EQ(resumed.steps(), 1500u);
    resumed.run(1500);
    EXPECT_GT(straight.sphere_contacts(), 10u);
    EXPECT_TRUE(same_bits(straight, resumed)) << (clumps ? "clumps" : "spheres");
    EXPECT_EQ(straight.time(), resumed.time());
  }
}

TEST(Solver, SpecialisesOnWhatTheSceneHolds) {
  DemSystem s;
  set_uniform_law(s, law());
  add_sphere_body(s, V3::Zero(), 0.5e-3, 1e4);
  s.dt = 1e-6;
  EXPECT_EQ(Solver(s).features().name(), "spheres");
  set_uniform_law(s, law(3500, -0.003, 0.4, 0.5, 0.001));
  EXPECT_EQ(Solver(s).features().name(), "spheres+tangential+rolling+adhesion");
  add_clump_body(s, paired_particle(), V3(0, 0, 5e-3));
  EXPECT_EQ(Solver(s).features().name(), "clumps+tangential+rolling+adhesion");
}

TEST(Solver, HertzMindlinPairHeadOnImpactMatchesHertz) {
  // Two identical glass spheres (G = 20 GPa, nu = 0.2, R = 10 mm, rho = 2800) at 10 m/s each,
  // through the Hertz–Mindlin pair law with e = 1: R* = R/2, m* = m/2, E* = E/(2 (1 - nu^2)).
  // Hertz: delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), F_max = (4/3) E* sqrt(R*)
  // delta_max^1.5, t_c = 2.86782 (m*^2 / (R* E*^2 v))^(1/5), v the approach speed. Then e = 0.5:
  // restitution e.
  const double G = 2e10, nu = 0.2, R = 0.01, rho = 2800, v = 20;
  const double E = 2 * G * (1 + nu), Es = E / (2 * (1 - nu * nu)), Rs = R / 2;
  for (double e : {1.0, 0.5}) {
    DemSystem s;
    set_uniform_law(s, law());
    set_hertz_mindlin_pair(s, 0, 0, G, nu, 0.0, e);
    add_sphere_body(s, V3(-R - 1e-9, 0, 0), R, rho, 0, V3(0.5 * v, 0, 0));
    add_sphere_body(s, V3(R + 1e-9, 0, 0), R, rho, 0, V3(-0.5 * v, 0, 0));
    const double ms = 0.5 * s.bodies.mass[0];
    const double dmax = std::pow(15 * ms * v * v / (16 * Es * std::sqrt(Rs)), 0.4);
    const double fmax = 4.0 / 3.0 * Es * std::sqrt(Rs) * std::pow(dmax, 1.5);
    const double tc = 2.86782 * std::pow(ms * ms / (Rs * Es * Es * v), 0.2);
    s.dt = tc / 4000;
    Solver solver(std::move(s));
    EXPECT_EQ(solver.features().name(), "spheres+hertz_mindlin");
    double d_seen = 0, f_seen = 0;
    std::uint64_t in_contact = 0;
    const auto steps = static_cast<std::uint64_t>(1.5 * tc / solver.system().dt);
    for (std::uint64_t k = 0; k < steps; ++k) {
      solver.step();
      const auto& b = solver.system().bodies;
      const double d = 2 * R - (b.position[1] - b.position[0]).norm();
      if (d > 0) ++in_contact;
      d_seen = std::max(d_seen, d);
      f_seen = std::max(f_seen, solver.body_force()[0].norm());
    }
    const auto& b = solver.system().bodies;
    const double rest = (b.velocity[1].x() - b.velocity[0].x()) / v;
    EXPECT_EQ(solver.sphere_contacts(), 0u);
    if (e == 1.0) {
      EXPECT_NEAR(d_seen, dmax, 1e-4 * dmax);
      EXPECT_NEAR(f_seen, fmax, 1e-4 * fmax);
      EXPECT_NEAR(static_cast<double>(in_contact) * solver.system().dt, tc, 1e-3 * tc);
      EXPECT_NEAR(rest, 1.0, 1e-6);
    } else {
      EXPECT_LT(d_seen, dmax);
      EXPECT_NEAR(rest, e, 5e-3);
    }
  }
}
