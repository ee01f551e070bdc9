// Hard cases, continued: long runs at rest (1e6 steps), an elastic frictionless bed, a contact
// with tangential motion only, spin stopped exactly by rolling friction, a body leaving.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "cases/hard/hard_scene.hpp"
#include "reference/scene/scene_run.hpp"

using namespace demkit::ref;
using namespace demkit::ref::scene;
using namespace demkit::hard_test;

// ---- a sphere resting on a platen for 1e6 steps -------------------------------------------------
// Started at the closed-form static overlap: velocity Verlet has the equilibrium as a fixed point,
// so only round-off moves it. Bounds: the height stays within 1e-9 delta_s of the start (1e6
// steps of round-off of the force balance, ~1e-16 each), the sphere never leaves the platen (no
// chatter), its kinetic energy stays below 1e-12 of m g delta_s, x and y stay exactly 0.
TEST(HardLong, SphereRestsOnPlatenForAMillionSteps) {
  const double ds = hertz_static_overlap();
  const json j = {{"dt_factor", 0.1},
                  {"steps", 1000000},
                  {"gravity", {0, 0, -kG}},
                  {"bodies", {sphere("s", V3(0, 0, kR - ds))}},
                  {"walls", {platen({{"hertz_mindlin", paper_wall(0.4, 0.1)}})}}};
  SceneRun run(load(j));
  double dz = 0, ke = 0;
  bool left = false;
  run.run([&](const SceneRun& r) {
    const auto& B = r.system().bodies;
    dz = std::max(dz, std::abs(B.position[0].z() - (kR - ds)));
    ke = std::max(ke, 0.5 * kMass * B.velocity[0].squaredNorm());
    left = left || B.position[0].z() >= kR;
  });
  const auto& B = run.system().bodies;
  EXPECT_LT(dz, 1e-9 * ds) << "creep";
  EXPECT_FALSE(left) << "chatter: the sphere left the platen";
  EXPECT_LT(ke, 1e-12 * kMass * kG * ds);
  EXPECT_EQ(B.position[0].x(), 0.0);
  EXPECT_EQ(B.position[0].y(), 0.0);
  EXPECT_EQ(B.omega[0].norm(), 0.0);
}

// ---- an adhesive pair at rest for 1e6 steps ---------------------------------------------------
// ESKAL set (k1 = 1 kN/m, k2 = 3.5 kN/m, f0 = -3 mN, e = 0.4, mu = 0.5, mu_r = 0.001), started at
// rest at the virgin-loading equilibrium delta0 = |f0|/k1, where f_hys = 0: the first step moves
// the plastic overlap onto the k2 line through that point, which is still in equilibrium. Bounds as
// above (1e-9 delta0 for the overlap, no separation, KE < 1e-12 |f0| delta0), the spins stay
// exactly 0 (the rolling torque has no direction at zero spin) and the centre of mass is fixed.
TEST(HardLong, AdhesivePairRestsForAMillionSteps) {
  const double f0 = -0.003, k1 = 1000, d0 = -f0 / k1;
  const json law = {{"k1", k1}, {"k2", 3500}, {"f0", f0},     {"kadh", 0},
                    {"e", 0.4}, {"mu", 0.5},  {"mu_r", 0.001}};
  const json j = {
      {"dt_factor", 0.1},
      {"steps", 1000000},
      {"materials", {{"default", law}}},
      {"bodies", {sphere("a", V3(-(kR - d0 / 2), 0, 0)), sphere("b", V3(kR - d0 / 2, 0, 0))}}};
  SceneRun run(load(j));
  double dd = 0, ke = 0, com = 0;
  bool apart = false;
  run.run([&](const SceneRun& r) {
    const auto& B = r.system().bodies;
    const double d = 2 * kR - (B.position[1] - B.position[0]).norm();
    dd = std::max(dd, std::abs(d - d0));
    apart = apart || d <= 0;
    ke = std::max(ke, 0.5 * kMass * (B.velocity[0].squaredNorm() + B.velocity[1].squaredNorm()));
    com = std::max(com, (0.5 * (B.position[0] + B.position[1])).norm());
  });
  const auto& B = run.system().bodies;
  EXPECT_LT(dd, 1e-9 * d0) << "creep of the overlap";
  EXPECT_FALSE(apart);
  EXPECT_LT(ke, 1e-12 * -f0 * d0);
  EXPECT_LT(com, 1e-18) << "the centre of mass moves only by round-off";
  EXPECT_EQ(B.omega[0].norm(), 0.0);
  EXPECT_EQ(B.omega[1].norm(), 0.0);
}

// ---- an elastic frictionless bed --------------------------------------------------------------
// 27 spheres rain into a box of linear walls (k = 1 kN/m) under gravity, linear pair law k = 1
// kN/m, e = 1, mu = 0: the total energy (kinetic + gravity + the springs' k delta^2/2 of pairs and
// walls) is conserved by the dynamics. Velocity Verlet keeps it within an O((omega dt)^2) band plus
// the error of contacts that start and end inside a step, both O((omega dt)^2) with omega =
// sqrt(k/m*), m* = m/2: at dt = 0.05 sqrt(m/k), (omega dt)^2 = 5e-3. Bound: |E - E0| < (omega dt)^2
// E0 over the 1e6 steps, and the mean over the last tenth within the same of the mean over the
// first tenth (no secular drift). Measured (this machine): 1.2e-3 and 5.8e-4.
TEST(HardLong, ElasticFrictionlessBedEnergy) {
  const double k = 1000, L = 3e-3;
  const json lin = {{"linear", {{"k1", k}, {"k2", k}, {"f0", 0}, {"kadh", 0}, {"e", 1}}}};
  auto wall = [&](const std::string& n, V3 p, V3 nn) {
    return json{{"name", n},
                {"plane", {{"point", {p.x(), p.y(), p.z()}}, {"normal", {nn.x(), nn.y(), nn.z()}}}},
                {"law", lin}};
  };
  const json j = {
      {"dt_factor", 0.05},
      {"steps", 1000000},
      {"gravity", {0, 0, -kG}},
      {"seed", 7},
      {"materials", {{"default", {{"k1", k}, {"k2", k}, {"f0", 0}, {"kadh", 0}, {"e", 1}}}}},
      {"bodies",
       {{{"generate",
          {{"count", 27},
           {"sphere", {{"radius", kR}}},
           {"density", kRho},
           {"region", {{"box", {{"min", {-L, -L, 0}}, {"max", {L, L, 4 * L}}}}}}}}}}},
      {"walls",
       {wall("floor", V3(0, 0, 0), V3(0, 0, 1)), wall("x0", V3(-L, 0, 0), V3(1, 0, 0)),
        wall("x1", V3(L, 0, 0), V3(-1, 0, 0)), wall("y0", V3(0, -L, 0), V3(0, 1, 0)),
        wall("y1", V3(0, L, 0), V3(0, -1, 0))}}};
  SceneRun run(load(j));
  auto energy = [&](const SceneRun& r) {
    const auto& sys = r.system();
    const auto& S = sys.spheres;
    double e = r.solver().kinetic_energy() + r.solver().potential_energy();
    for (std::uint32_t a = 0; a < S.size(); ++a) {
      for (std::uint32_t b = a + 1; b < S.size(); ++b) {
        const double d = S.radius[a] + S.radius[b] - (S.position[a] - S.position[b]).norm();
        if (d > 0) e += 0.5 * k * d * d;
      }
      for (std::size_t w = 0; w < sys.walls.size(); ++w) {
        const auto c = sys.walls.contact(w, S.position[a], S.radius[a]);
        if (c.touching) e += 0.5 * k * c.delta * c.delta;
      }
    }
    return e;
  };
  const double e0 = energy(run);
  double worst = 0, first = 0, last = 0;
  std::uint64_t n = 0;
  const std::uint64_t every = 1000, total = run.total_steps();
  run.run([&](const SceneRun& r) {
    if (r.solver().steps() % every) return;
    const double e = energy(r);
    worst = std::max(worst, std::abs(e - e0));
    if (r.solver().steps() <= total / 10) first += e, ++n;
    if (r.solver().steps() > total - total / 10) last += e;
  });
  first /= static_cast<double>(n);
  last /= static_cast<double>(n);
  std::printf("bed: e0 %.6g J, max |E - e0| / e0 = %.3g, (last tenth - first tenth) / e0 = %.3g\n",
              e0, worst / e0, (last - first) / e0);
  const double band = 2 * 0.05 * 0.05;  // (omega dt)^2 = (dt_factor sqrt(2))^2
  EXPECT_LT(worst, band * std::abs(e0)) << "e0 = " << e0;
  EXPECT_LT(std::abs(last - first), band * std::abs(e0));
  RecordProperty("max_rel_energy_error", std::to_string(worst / std::abs(e0)));
}

// ---- a contact with tangential motion only ----------------------------------------------------
// A sphere at the static overlap on the paper's Hertz–Mindlin platen (mu_wall = 0.1) slides at
// v0 = 5 cm/s without spin; friction mu m g decelerates it and spins it up until it rolls:
// v_final = v0 / (1 + I / (m a^2)), a = R - delta_s the lever (closed form, no normal motion).
// Bound: 1e-3 v_final (one step of the sliding deceleration mu g dt is 1e-6 of v0; the Mindlin
// spring's transient after sticking, amplitude mu g / omega_t ~ 1e-4 v0, has decayed by 50 ms).
TEST(HardLong, SlidingSphereStartsRollingAtTheClosedFormSpeed) {
  const double ds = hertz_static_overlap(), v0 = 0.05, a = kR - ds;
  const json j = {{"dt_factor", 0.1},
                  {"duration", 0.05},
                  {"gravity", {0, 0, -kG}},
                  {"bodies", {sphere("s", V3(0, 0, kR - ds), V3(v0, 0, 0))}},
                  {"walls", {platen({{"hertz_mindlin", paper_wall(0.4, 0.1)}})}}};
  SceneRun run(load(j));
  run.run();
  const auto& B = run.system().bodies;
  const double vf = v0 / (1 + kInertia / (kMass * a * a));  // 5/7 v0 for a -> R
  EXPECT_NEAR(B.velocity[0].x(), vf, 1e-3 * vf);
  EXPECT_NEAR(B.omega[0].y() * a, vf, 1e-3 * vf) << "rolling: v = omega a";
  EXPECT_NEAR(B.position[0].z(), kR - ds, 1e-6 * ds) << "no normal motion";
}

// ---- spin exactly zero under rolling friction -------------------------------------------------
// A sphere at rest on the platen spins about the normal (no slip at the contact point); the
// wall's rolling friction mu_r = 0.05 applies mu_r F a, F = m g, a = R - delta_s, until the spin
// is exactly 0 (SPEC §3: never reversed), at t_rest = I w0 / (mu_r m g a) to one step; then it
// stays exactly 0.
TEST(HardLong, RollingFrictionStopsSpinExactly) {
  const double ds = hertz_static_overlap(), w0 = 20, a = kR - ds, mu_r = 0.05;
  const json j = {{"dt_factor", 0.1},
                  {"duration", 0.05},
                  {"gravity", {0, 0, -kG}},
                  {"bodies", {sphere("s", V3(0, 0, kR - ds), V3::Zero(), V3(0, 0, w0))}},
                  {"walls", {platen({{"hertz_mindlin", paper_wall(0.4, 0.1)}}, mu_r)}}};
  SceneRun run(load(j));
  const double t_rest = kInertia * w0 / (mu_r * kMass * kG * a), dt = run.system().dt;
  ASSERT_LT(t_rest, 0.5 * 0.05);
  double t_zero = -1;
  bool reversed = false, restarted = false;
  double w_half = -1;
  run.run([&](const SceneRun& r) {
    const V3& w = r.system().bodies.omega[0];
    if (w_half < 0 && r.solver().time() >= 0.5 * t_rest) {
      w_half = w.z();
      EXPECT_NEAR(w_half, w0 - w0 / t_rest * r.solver().time(), 1e-9 * w0)
          << "constant resisting torque mu_r m g a";
    }
    reversed = reversed || w.z() < 0;
    if (t_zero < 0 && w.norm() == 0) t_zero = r.solver().time();
    restarted = restarted || (t_zero >= 0 && w.norm() != 0);
  });
  EXPECT_FALSE(reversed);
  EXPECT_FALSE(restarted) << "the spin must stay exactly zero once stopped";
  ASSERT_GE(t_zero, 0) << "never exactly zero; final spin "
                       << run.system().bodies.omega[0].transpose();
  // The spin falls linearly at the closed-form rate (checked to 1e-9 here at t_rest / 2) and then
  // reaches exactly 0 after a short tail: the cap I |omega_pred| / dt is applied in velocity
  // Verlet's two half-kicks, so the last steps shrink the spin geometrically instead of zeroing it
  // (measured: 58 steps). Bound: from one step before t_rest to 100 steps after.
  EXPECT_GT(t_zero, t_rest - 1.5 * dt);
  EXPECT_LT(t_zero, t_rest + 100 * dt);
}

// ---- a body leaving the domain ----------------------------------------------------------------
// The kit has no bounded domain: a body that flies away at 1 km/s (here 25 m in the run) must not
// disturb the others. Ten spheres fall on a floor; with and without an eleventh that leaves, their
// states are bitwise identical, and the leaver follows the ballistic closed form.
TEST(HardLong, BodyLeavingDoesNotDisturbTheOthers) {
  auto scene = [&](bool leaver) {
    json bodies = json::array();
    for (int i = 0; i < 10; ++i) {
      std::string name = "s";  // (name += , not "s" + ...: GCC 12 -Wrestrict false positive)
      name += std::to_string(i);
      bodies.push_back(
          sphere(name, V3(1.1e-3 * (i % 3), 1.1e-3 * (i / 3 % 3), kR + 1e-3 * (1 + i))));
    }
    if (leaver) bodies.push_back(sphere("away", V3(-5e-3, 0, 5e-3), V3(-1000, 0, 0)));
    // dt fixed: a 1 km/s body raises the reference impact speed of the automatic dt rule.
    return json{{"dt", 2e-6},
                {"duration", 0.025},
                {"gravity", {0, 0, -kG}},
                {"seed", 1},
                {"materials",
                 {{"default",
                   {{"k1", 1000}, {"k2", 3500}, {"f0", 0}, {"kadh", 0}, {"e", 0.4}, {"mu", 0.5}}}}},
                {"bodies", bodies},
                {"walls", {platen({{"hertz_mindlin", paper_wall(0.4, 0.1)}})}}};
  };
  SceneRun with(load(scene(true))), without(load(scene(false)));
  ASSERT_EQ(with.system().dt, without.system().dt);
  with.run();
  without.run();
  const auto &A = with.system().bodies, &B = without.system().bodies;
  for (std::size_t i = 0; i < 10; ++i) {
    EXPECT_EQ(A.position[i], B.position[i]) << i;
    EXPECT_EQ(A.velocity[i], B.velocity[i]) << i;
  }
  const double t = with.solver().time();
  EXPECT_NEAR(A.position[10].x(), -5e-3 - 1000 * t, 1e-9 * 1000 * t);
  EXPECT_NEAR(A.position[10].z(), 5e-3 - 0.5 * kG * t * t, 1e-9);
}
