// A NaN appearing in a run (issue 10 item 4): the solver stops with a NumericalError whose
// message names the step, the body and its contact, instead of running on with NaN or printing
// NaN quantities. Here the NaN is not injected: it grows out of a time step far above the
// stability limit of a sphere held between two linear planes (a linear oscillator that cannot
// escape: velocity Verlet at omega dt = 4 multiplies the excursion by about 14 per step, so the
// state overflows to inf, then inf - inf gives NaN, after a few hundred steps).
//
// Before the fix the inf displacement triggered a neighbour rebuild and NeighborList::build threw
// std::invalid_argument before the solver's check ran (an internal error, exit 3, in the CLI):
// now the rebuild trigger checks the positions first and the step stops with the NumericalError.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "reference/scene/scene.hpp"
#include "reference/scene/scene_run.hpp"
#include "reference/solver/numerical_error.hpp"

using namespace demkit::ref;
using namespace demkit::ref::scene;
using nlohmann::json;

namespace {
constexpr double kR = 5e-4, kRho = 1e4, kK = 1000, kOverlap = 1e-5;
const double kMass = 4.0 / 3.0 * 3.14159265358979323846 * kR * kR * kR * kRho;

json ball(const std::string& name, double x, double z, double rho = kRho) {
  return {{"name", name},
          {"sphere", {{"radius", kR}}},
          {"density", rho},
          {"position", {x, 0, z}},
          {"velocity", {0, 0, 0}}};
}
json linear_platen(const std::string& name, double z, double nz) {
  const json law = {{"k1", kK}, {"k2", kK}, {"f0", 0}, {"kadh", 0}, {"e", 1.0}};
  return {{"name", name},
          {"plane", {{"point", {0, 0, z}}, {"normal", {0, 0, nz}}}},
          {"law", {{"linear", law}}}};
}
bool finite(const DemSystem& s, std::size_t b) {
  return s.bodies.position[b].allFinite() && s.bodies.velocity[b].allFinite() &&
         s.bodies.omega[b].allFinite();
}
}  // namespace

TEST(HardNan, DivergingRunStopsNamingStepBodyAndContact) {
  // Two spheres 10 mm apart between the planes, pressed by 1e-5 m below the top one: body 0 is
  // 100 times heavier (omega dt = 0.4, stable) and stays finite; body 1 diverges.
  const json j = {
      {"dt_factor", 0.1},
      {"steps", 100000},
      {"bodies", {ball("heavy", 0.01, kR, 100 * kRho), ball("light", 0, kR)}},
      {"walls", {linear_platen("floor", 0, 1), linear_platen("lid", 2 * kR - kOverlap, -1)}}};
  Scene s = load_scene(j, "nan.json: scene");
  const double omega = std::sqrt(kK / kMass);
  s.system.dt = 4 / omega;  // twice the stability limit 2/omega (the loader would refuse it)
  SceneRun run(std::move(s));
  std::uint64_t first_bad = 0;  // first step after which body 1 is not finite (seen from here)
  std::uint64_t last_ok = 0;    // the last step that returned
  try {
    while (!run.done()) {
      run.step();
      last_ok = run.solver().steps();
      ASSERT_TRUE(finite(run.system(), 0)) << "omega dt = 0.4 is stable";
      if (first_bad == 0 && !finite(run.system(), 1)) first_bad = last_ok;
    }
    FAIL() << "the run diverged without a NumericalError";
  } catch (const NumericalError& e) {
    const std::string m = e.what();
    // The periodic check runs every 64 steps (SolverOptions::finite_check_every); an infinite
    // position stops the run earlier, in the step whose neighbour rebuild it triggers. So the
    // error comes in the step the state stopped being finite, or later but at the latest at the
    // first periodic check after it.
    const std::uint64_t check = 64;
    const std::uint64_t earliest = first_bad == 0 ? last_ok + 1 : first_bad;
    EXPECT_GE(e.step, earliest) << m;
    EXPECT_LE(e.step, (earliest + check - 1) / check * check) << m;
    EXPECT_GT(e.step, 64u) << "growth from 1e-5 m to overflow takes a few hundred steps: " << m;
    EXPECT_LT(e.step, 2000u) << m;
    EXPECT_EQ(e.body, 1u) << m;
    EXPECT_NE(m.find("non-finite state at step " + std::to_string(e.step)), std::string::npos) << m;
    EXPECT_NE(m.find("finite at step " + std::to_string((e.step - 1) / check * check)),
              std::string::npos)
        << m;
    EXPECT_NE(m.find("body 1 "), std::string::npos) << m;
    EXPECT_NE(m.find("contact: sphere 1 with wall"), std::string::npos) << m;
    EXPECT_NE(m.find("time step above the stability limit"), std::string::npos) << m;
  }
}
