// Hard numerical cases (issue 10 item 4) that need their own checks: each runs the reference
// solver through the scene loader and asserts against a closed form, an oracle or a stated bound
// (written next to it with its reason), or checks the refusal message.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <string>

#include "cases/hard/hard_scene.hpp"
#include "demkit/oracles/collision.hpp"
#include "reference/scene/scene_run.hpp"

using namespace demkit::ref;
using namespace demkit::ref::scene;
using namespace demkit::hard_test;

// ---- f0 = -1 N on milligram bodies ------------------------------------------------------------
// Two 1 mg spheres (rho = 1e4, R = 0.29 mm) touch at 1 um/s; the pull-off force -1 N accelerates
// them at 1e6 m/s^2 into an adhesive elasto-plastic contact (k1 = 10 kN/m, k2 = 100 kN/m, e = 0.5)
// where they come to rest. Truth: oracles::collide integrated through the stuck contact to the
// same time (its overlap at 2 ms); momentum stays zero.
TEST(Hard, PullOffOneNewtonOnMilligramBodies) {
  const double m = 1e-6, r = std::cbrt(3 * m / (4 * std::numbers::pi * kRho));
  const json law = {{"k1", 1e4}, {"k2", 1e5}, {"f0", -1.0}, {"kadh", 0}, {"e", 0.5}};
  auto run = [&](double dt_factor) {
    json j = {{"dt_factor", dt_factor},
              {"duration", 2e-3},
              {"materials", {{"default", law}}},
              {"bodies",
               {sphere("a", V3(-r, 0, 0), V3(0.5e-6, 0, 0), V3::Zero(), r),
                sphere("b", V3(r, 0, 0), V3(-0.5e-6, 0, 0), V3::Zero(), r)}}};
    SceneRun sr(load(j));
    double pmax = 0;
    sr.run([&](const SceneRun& s) {
      const auto& B = s.system().bodies;
      pmax = std::max(pmax, (B.mass[0] * B.velocity[0] + B.mass[1] * B.velocity[1]).norm());
    });
    const auto& B = sr.system().bodies;
    EXPECT_LT(pmax, 1e-18)
        << "momentum: the pair forces are equal and opposite (round-off of m v ~ 1e-6 kg m/s)";
    EXPECT_TRUE(std::isfinite(B.position[0].x()));
    return 2 * r - (B.position[1] - B.position[0]).norm();
  };
  demkit::oracles::Law ol;
  ol.k1 = 1e4;
  ol.k2 = 1e5;
  ol.f0 = -1;
  ol.e = 0.5;
  ol.mass_star = m / 2;
  demkit::oracles::CollisionOptions oo;
  oo.stop_when_stuck = false;
  oo.t_end = 2e-3;
  oo.want_trajectory = true;
  oo.samples = 2;
  const auto c = demkit::oracles::collide(ol, 1e-6, oo);
  ASSERT_TRUE(c.stuck);
  const double truth = c.trajectory.back()[0];
  const double d1 = run(0.1), d2 = run(0.05);
  // dt-derived: the error halves with dt (first order: the peak of the first loading, which sets
  // delta_p, is missed by O(dt)), so the error at 0.05 is about half that at 0.1; allow 0.7.
  EXPECT_LT(std::abs(d2 - truth), 0.7 * std::abs(d1 - truth) + 1e-12 * truth);
  EXPECT_LT(std::abs(d1 - truth), 1e-2 * truth)
      << "settled overlap " << d1 << " vs oracle " << truth;
}

// ---- an overlap beyond a radius at the start ---------------------------------------------------
TEST(Hard, OverlapBeyondARadiusAtStartIsRefused) {
  json j = {{"dt_factor", 0.1},
            {"duration", 1e-3},
            {"materials", {{"default", linear_law(1000, 0.4)}}},
            {"bodies", {sphere("a", V3(-1e-4, 0, 0)), sphere("b", V3(1e-4, 0, 0))}}};
  const std::string e = refusal(j);
  EXPECT_NE(e.find("bodies: body \"a\" and body \"b\" overlap by 0.0008 m at the start, more than "
                   "the smaller sphere radius 0.0005 m"),
            std::string::npos)
      << e;
  // json::array: a braced list of one json is that json itself under clang (array under gcc)
  j["bodies"] = json::array({sphere("a", V3(0, 0, -1e-4))});
  j["walls"] = json::array({platen({{"linear", linear_law(1000, 0.4)}})});
  const std::string w = refusal(j);
  EXPECT_NE(w.find("body \"a\" overlaps walls[0] (platen) linear by 0.0006 m at the start, more "
                   "than its sphere radius 0.0005 m"),
            std::string::npos)
      << w;
  // an overlap below the radius is a (hard but legal) start: accepted
  j["bodies"] = json::array({sphere("a", V3(0, 0, 4e-4))});
  EXPECT_EQ(refusal(j), "");
}

// ---- dt swept across the stability limit ------------------------------------------------------
// A contact held at equilibrium oscillates with a small amplitude; velocity Verlet is stable for
// omega dt < 2. The sweep bisects dt between stable (max excursion < 50 x the initial amplitude
// over 4000 steps) and unstable, and compares the critical dt with 2/omega; the loader's refusal
// (dt_unstable) must lie below it and its warning below that.
namespace {
struct Sweep {
  double dt_critical, dt_unstable, dt_warn;
};
Sweep sweep(const json& base, double two_over_omega,
            const std::function<double(const DemSystem&)>& excursion, double a0) {
  const Scene s0 = load(base);
  auto stable = [&](double dt) {
    Scene s = load(base);
    s.system.dt = dt;
    s.steps = 4000;
    SceneRun run(std::move(s));
    double worst = 0;
    while (!run.done()) {
      run.step();
      const double x = excursion(run.system());
      if (!std::isfinite(x) || std::abs(x) > 50 * a0) return false;
      worst = std::max(worst, std::abs(x));
    }
    return true;
  };
  double lo = 0.8 * two_over_omega, hi = 1.2 * two_over_omega;
  EXPECT_TRUE(stable(lo));
  EXPECT_FALSE(stable(hi));
  while (hi - lo > 1e-4 * two_over_omega) {
    const double mid = 0.5 * (lo + hi);
    (stable(mid) ? lo : hi) = mid;
  }
  return {0.5 * (lo + hi), s0.dt_info.dt_unstable, s0.dt_info.dt_warn};
}
}  // namespace

TEST(Hard, StabilityLimitLinearWall) {
  const double k = 1000, ds = kMass * kG / k, a0 = 0.01 * ds, omega = std::sqrt(k / kMass);
  const json j = {{"dt_factor", 0.1},
                  {"steps", 10},
                  {"gravity", {0, 0, -kG}},
                  {"bodies", {sphere("s", V3(0, 0, kR - ds), V3(0, 0, a0 * omega))}},
                  {"walls", {platen({{"linear", linear_law(k, 1.0)}})}}};
  const auto r = sweep(
      j, 2 / omega, [&](const DemSystem& s) { return s.bodies.position[0].z() - (kR - ds); }, a0);
  EXPECT_NEAR(r.dt_critical, 2 / omega, 0.01 * 2 / omega) << "velocity Verlet: omega dt_c = 2";
  EXPECT_LT(r.dt_unstable, r.dt_critical);
  EXPECT_LT(r.dt_warn, r.dt_unstable);
  RecordProperty("dt_critical_over_2_omega", std::to_string(r.dt_critical * omega / 2));
}

TEST(Hard, StabilityLimitEepaPairHeldByPullOff) {
  // EEPA with f0 = -3 mN, k1 = k2 = 1 kN/m, no dashpot: at rest at delta0 = |f0|/k1 the pair is
  // a linear oscillator of m* = m/2 (the adhesive branch is never reached with k1 = k2).
  const double k = 1000, f0 = -0.003, d0 = -f0 / k, ms = kMass / 2, omega = std::sqrt(k / ms);
  const double a0 = 0.01 * d0, v = a0 * omega;
  const json j = {{"dt_factor", 0.1},
                  {"steps", 10},
                  {"materials", {{"default", linear_law(k, 1.0, f0)}}},
                  {"bodies",
                   {sphere("a", V3(-(kR - d0 / 2), 0, 0), V3(0.5 * v, 0, 0)),
                    sphere("b", V3(kR - d0 / 2, 0, 0), V3(-0.5 * v, 0, 0))}}};
  const auto r = sweep(
      j, 2 / omega,
      [&](const DemSystem& s) {
        return 2 * kR - (s.bodies.position[1] - s.bodies.position[0]).norm() - d0;
      },
      a0);
  EXPECT_NEAR(r.dt_critical, 2 / omega, 0.01 * 2 / omega);
  EXPECT_LT(r.dt_unstable, r.dt_critical);
  EXPECT_LT(r.dt_warn, r.dt_unstable);
}

TEST(Hard, StabilityLimitHertzWall) {
  // Sphere at rest on the paper's Hertz wall: k = dF/d delta = 2 E* sqrt(R delta_s).
  const double ds = hertz_static_overlap(), k = 2 * paper_wall_E_star() * std::sqrt(kR * ds),
               omega = std::sqrt(k / kMass);
  const double a0 = 1e-3 * ds;
  const json j = {{"dt_factor", 0.1},
                  {"steps", 10},
                  {"gravity", {0, 0, -kG}},
                  {"bodies", {sphere("s", V3(0, 0, kR - ds), V3(0, 0, a0 * omega))}},
                  {"walls", {platen({{"hertz_mindlin", paper_wall(1.0, 0.0)}})}}};
  const auto r = sweep(
      j, 2 / omega, [&](const DemSystem& s) { return s.bodies.position[0].z() - (kR - ds); }, a0);
  EXPECT_NEAR(r.dt_critical, 2 / omega, 0.02 * 2 / omega) << "linearised at the static overlap";
  EXPECT_LT(r.dt_unstable, r.dt_critical) << "the refusal rule must refuse every unstable dt";
  EXPECT_LT(r.dt_warn, r.dt_unstable);
}
