// reference/scene: the JSON loader's rules and errors, the generator, the runner's programs and
// outputs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "reference/io/vtk.hpp"
#include "reference/scene/scene.hpp"
#include "reference/scene/scene_run.hpp"

using namespace demkit::ref;
using namespace demkit::ref::scene;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

json law(double k1 = 1000, double k2 = 1000, double e = 0.4) {
  return {{"k1", k1}, {"k2", k2}, {"f0", 0}, {"kadh", 0}, {"e", e}};
}

// Two spheres d = 1 mm, rho = 1e4 approaching head-on at 0.1 m/s.
json two_spheres() {
  return {{"dt", 2e-7},
          {"duration", 4e-4},
          {"materials", {{"default", law()}}},
          {"bodies",
           {{{"name", "a"},
             {"sphere", {{"radius", 5e-4}}},
             {"density", 1e4},
             {"position", {-5.00001e-4, 0, 0}},
             {"velocity", {0.05, 0, 0}}},
            {{"name", "b"},
             {"sphere", {{"radius", 5e-4}}},
             {"density", 1e4},
             {"position", {5.00001e-4, 0, 0}},
             {"velocity", {-0.05, 0, 0}}}}}};
}

std::string error_of(const json& j) {
  try {
    load_scene(j, "t.json: scene");
  } catch (const demkit::input::InputError& e) {
    return e.what();
  }
  return "";
}

std::string tmpdir(const std::string& name) {
  const fs::path p = fs::path(DEMKIT_TMP) / "scene_tests" / name;
  fs::remove_all(p);
  return p.string();
}

}  // namespace

TEST(SceneLoader, LoadsAValidScene) {
  const Scene s = load_scene(two_spheres(), "t.json: scene");
  EXPECT_EQ(s.system.bodies.size(), 2u);
  EXPECT_EQ(s.steps, 2000u);
  EXPECT_EQ(*s.find_body("b"), 1u);
  EXPECT_EQ(*s.find_body("0"), 0u);
  EXPECT_FALSE(s.find_body("c"));
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_DOUBLE_EQ(s.system.bodies.mass[0], 4.0 / 3.0 * M_PI * 1.25e-10 * 1e4);
}

TEST(SceneLoader, UnknownKeysAreErrorsNamingTheField) {
  json j = two_spheres();
  j["gravty"] = {0, 0, -9.81};
  // named with the nearest key the reader knows (input/near_name)
  EXPECT_EQ(error_of(j), "t.json: scene.gravty: unknown key (did you mean 'gravity'?)");
  j = two_spheres();
  j["bodies"][1]["colour"] = "red";
  EXPECT_EQ(error_of(j), "t.json: scene.bodies[1].colour: unknown key");
  j = two_spheres();
  j["materials"]["default"]["k3"] = 1;
  EXPECT_EQ(error_of(j), "t.json: scene.materials.default.k3: unknown key");
}

TEST(SceneLoader, RefusesAnUnstableTimeStepAndNamesTheRule) {
  // m*_min = m/2 = 2.618e-6 kg, k = 1000 N/m: sqrt(2 m*/k) = 7.24e-5 s.
  json j = two_spheres();
  j["dt"] = 8e-5;
  const std::string e = error_of(j);
  EXPECT_NE(e.find("t.json: scene.dt: dt = 8e-05 s is unstable"), std::string::npos) << e;
  EXPECT_NE(e.find("sqrt(2 m*_min / k_max) = 7.23"), std::string::npos) << e;
  EXPECT_NE(e.find("materials.default"), std::string::npos) << e;
  j = two_spheres();
  j.erase("dt");
  j["dt_factor"] = 1.1;  // 1.1 sqrt(m/k) > sqrt(2 (m/2)/k)
  EXPECT_NE(error_of(j).find("scene.dt_factor: dt = "), std::string::npos);
  // a time step between 0.3 sqrt(m/k) = 2.2e-5 s and the limit loads with a warning
  j = two_spheres();
  j["dt"] = 3e-5;
  const Scene s = load_scene(j, "t.json: scene");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("scene.dt: dt = 3e-05 s exceeds 0.3 sqrt(m_min / k_max)"),
            std::string::npos);
  // dt and dt_factor together
  j["dt_factor"] = 0.1;
  EXPECT_NE(error_of(j).find("give either dt (s) or dt_factor"), std::string::npos);
}

TEST(SceneLoader, DtFactorIsRelativeToSqrtMOverK2) {
  json j = two_spheres();
  j.erase("dt");
  j["dt_factor"] = 0.05;
  j["materials"]["default"] = law(1000, 3500);
  const Scene s = load_scene(j, "t.json: scene");
  EXPECT_DOUBLE_EQ(s.system.dt, 0.05 * std::sqrt(s.system.bodies.mass[0] / 3500));
  LoadOptions o;
  o.dt_scale = 2;
  EXPECT_DOUBLE_EQ(load_scene(j, "s", o).system.dt, 2 * s.system.dt);
  EXPECT_EQ(load_scene(j, "s", o).steps, (s.steps + 1) / 2);
}

// kadh > k2: the adhesive branch is the stiffer one, so dt_factor scales sqrt(m/kadh) (the
// uniaxial reader's rule too); kadh <= k2 leaves SPEC's sqrt(m/k2).
TEST(SceneLoader, DtFactorTakesTheStiffestBranchWhereKadhExceedsK2) {
  json j = two_spheres();
  j.erase("dt");
  j["dt_factor"] = 0.1;
  json l = law(1000, 10000);
  l["kadh"] = 100000;
  j["materials"]["default"] = l;
  const Scene s = load_scene(j, "t.json: scene");
  EXPECT_DOUBLE_EQ(s.system.dt, 0.1 * std::sqrt(s.system.bodies.mass[0] / 100000));
  l["kadh"] = 5000;
  j["materials"]["default"] = l;
  EXPECT_DOUBLE_EQ(load_scene(j, "t.json: scene").system.dt,
                   0.1 * std::sqrt(s.system.bodies.mass[0] / 10000));
}

TEST(SceneLoader, OtherErrors) {
  json j = two_spheres();
  j["materials"] = {{"types", 2}, {"pairs", {{{"types", {0, 0}}, {"law", law()}}}}};
  EXPECT_NE(error_of(j).find("scene.materials.pairs: no law for types (0, 1)"), std::string::npos);
  j = two_spheres();
  j["bodies"][0]["density"] = -1;
  EXPECT_EQ(error_of(j), "t.json: scene.bodies[0].density: must be > 0 (got -1)");
  j = two_spheres();
  j["bodies"][1]["name"] = "a";
  EXPECT_NE(error_of(j).find("duplicate body name"), std::string::npos);
  j = two_spheres();
  j["walls"] = {{{"plane", {{"point", {0, 0, -1e-3}}, {"normal", {0, 0, 1}}}},
                 {"law", {{"hertz_mindlin", {{"e", 0.5}}}}},
                 {"program", {{{"move", {0, 0, 1e-3}}, {"until", {{"stress", 1e3}}}}}}}};
  EXPECT_NE(error_of(j).find("scene.walls[0].program: "),
            std::string::npos);  // stress needs an area
  j["walls"][0]["area"] = 1e-4;
  EXPECT_EQ(error_of(j), "");
  j = two_spheres();
  j["steps"] = 10;
  EXPECT_NE(error_of(j).find("exactly one of duration (s) and steps"), std::string::npos);
}

TEST(SceneLoader, GeneratorPlacesNonOverlappingBodiesDeterministically) {
  json gen = {{"count", 60}, {"clump", "pair"}, {"density", 1e4}};
  gen["region"]["cylinder"] = {
      {"base", {0, 0, -1e-3}}, {"axis", {0, 0, 1}}, {"radius", 4e-3}, {"height", 14e-3}};
  json big = {{"name", "big"},
              {"sphere", {{"radius", 2e-3}}},
              {"density", 1e4},
              {"position", {0, 0, 5e-3}}};
  json floor = {{"name", "floor"}, {"plane", {{"point", {0, 0, 0}}, {"normal", {0, 0, 1}}}}};
  floor["law"]["hertz_mindlin"] = {{"e", 0.4}};
  json j = {{"dt_factor", 0.1}, {"steps", 1}};
  j["materials"]["default"] = law(1000, 3500);
  j["templates"]["pair"]["paired_particle"] = {{"diameter", 1e-3}, {"centre_distance", 5e-4}};
  j["walls"] = json::array({floor});
  j["bodies"] = json::array({big, {{"generate", gen}}});
  const Scene a = load_scene(j, "g");
  ASSERT_EQ(a.system.bodies.size(), 61u);
  const auto& B = a.system.bodies;
  const double rb = 0.75e-3;
  for (std::size_t i = 1; i < B.size(); ++i) {
    EXPECT_GE(B.position[i].z(), rb - 1e-15);  // keeps off the floor
    EXPECT_LE(std::hypot(B.position[i].x(), B.position[i].y()), 4e-3 - rb + 1e-15);
    EXPECT_GE((B.position[i] - B.position[0]).norm(), 2e-3 + rb);  // clear of the explicit body
    for (std::size_t k = 1; k < i; ++k)
      EXPECT_GE((B.position[i] - B.position[k]).norm(), 2 * rb);
  }
  const Scene b = load_scene(j, "g");
  for (std::size_t i = 0; i < B.size(); ++i) {
    EXPECT_EQ(B.position[i], b.system.bodies.position[i]);
    EXPECT_EQ(B.orientation[i].coeffs(), b.system.bodies.orientation[i].coeffs());
  }
  LoadOptions o;
  o.seed = 2;
  EXPECT_NE(load_scene(j, "g", o).system.bodies.position[1], B.position[1]);
  // a region too small for the count
  j["bodies"][1]["generate"]["count"] = 5000;
  j["bodies"][1]["generate"]["max_attempts"] = 20000;
  EXPECT_NE(error_of(j).find("attempts (region too small"), std::string::npos);
}

TEST(SceneRun, HeadOnCollisionRestitution) {
  SceneRun run(load_scene(two_spheres(), "t"));
  run.run();
  const auto& B = run.system().bodies;
  EXPECT_NEAR((B.velocity[1].x() - B.velocity[0].x()) / 0.1, 0.4, 3e-3);
}

TEST(SceneRun, FixedBodyFollowsItsProgramAndOutputsAreWritten) {
  json j = two_spheres();
  j["bodies"][1] = {{"name", "plate"},
                    {"fixed", true},
                    {"position", {5e-3, 0, 0}},
                    {"clump",
                     {{"spheres",
                       {{{"centre", {0, 0, 0}}, {"radius", 5e-4}},
                        {{"centre", {0, 1e-3, 0}}, {"radius", 5e-4}}}}}},
                    {"program",
                     {{{"move", {0, 0, 1}}, {"for", 1e-4}},
                      {{"hold", 1e-4}},
                      {{"move", {0, 0, -1}}, {"for", 1e-4}}}}};
  j["outputs"] = {{"csv",
                   {{"file", "s.csv"},
                    {"every", 100},
                    {"columns", {"t", "body:plate.z", "body:a.x", "coordination"}}}},
                  {"vtk", {{"prefix", "vtk/snap"}, {"every", 1000}}}};
  const std::string dir = tmpdir("outputs");
  SceneRun run(load_scene(j, "t"), dir);
  run.run();
  EXPECT_NEAR(run.system().bodies.position[1].z(), 1e-4 - 1e-4, 1e-12);  // up 0.1 mm, hold, down
  run.finish();
  std::ifstream in(dir + "/s.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t,body:plate.z,body:a.x,coordination");
  int rows = 0;
  for (std::string l; std::getline(in, l);)
    ++rows;
  EXPECT_EQ(rows, 21);  // steps 0, 100, ..., 2000
  EXPECT_TRUE(fs::exists(dir + "/vtk/snap_000000000.vtk"));
  EXPECT_TRUE(fs::exists(dir + "/vtk/snap_000002000.vtk"));
  EXPECT_TRUE(fs::exists(dir + "/vtk/snap.vtk.series"));
  const auto v = io::read_vtk_spheres(dir + "/vtk/snap_000002000.vtk");
  EXPECT_EQ(v.position.size(), 3u);
  EXPECT_EQ(v.body[2], 1);
  // unknown output column
  j["outputs"]["csv"]["columns"] = {"t", "body:plate.q"};
  EXPECT_NE(error_of(j).find("scene.outputs.csv.columns[1]: \"body:plate.q\""), std::string::npos);
}

TEST(SceneLoader, HertzMindlinPairLaw) {
  json j = two_spheres();
  j["materials"] = {{"pairs",
                     {{{"types", {0, 0}},
                       {"hertz_mindlin", {{"G", 1e7}, {"nu", 0.3}, {"mu", 0.2}, {"e", 0.5}}}}}}};
  const Scene s = load_scene(j, "t.json: scene");
  ASSERT_TRUE(s.system.pair_is_hertz_mindlin(0, 0));
  const double E = 2e7 * 1.3;
  EXPECT_NEAR(s.system.pair_law[0].hm.E_star, E / (2 * (1 - 0.09)), 1e-6);
  EXPECT_NEAR(s.system.pair_law[0].hm.G_star, 1e7 / (2 * 1.7), 1e-6);
  EXPECT_EQ(s.system.pair_law[0].hm.mu_wall, 0.2);
  EXPECT_EQ(Solver(s.system).features().name(), "spheres+tangential+hertz_mindlin");
  j["materials"]["pairs"][0]["hertz_mindlin"]["mu_wall"] = 0.1;
  EXPECT_NE(error_of(j).find("scene.materials.pairs[0].hertz_mindlin"), std::string::npos);
  j["materials"]["pairs"][0]["hertz_mindlin"].erase("mu_wall");
  j["materials"]["pairs"][0]["law"] = law();
  EXPECT_NE(error_of(j).find("give exactly one of law (EEPA) and hertz_mindlin"),
            std::string::npos);
}

// Issue 8: a one-sided disk gives no contact for a centre behind it, so a generator that checked
// only wall contacts placed bodies straddling a platen inside its region. Every sphere of every
// generated body must keep clear of the plate on both sides (and of its rim).
TEST(SceneLoader, GeneratorKeepsEverySphereClearOfBothSidesOfADisk) {
  json gen = {{"count", 70}, {"clump", "pair"}, {"density", 1e4}};
  gen["region"]["box"] = {{"min", {-4e-3, -4e-3, 0}}, {"max", {4e-3, 4e-3, 8e-3}}};
  json plate = {{"name", "plate"},
                {"disk", {{"centre", {0, 0, 4e-3}}, {"normal", {0, 0, -1}}, {"radius", 3e-3}}}};
  plate["law"]["hertz_mindlin"] = {{"e", 0.4}};
  json j = {{"dt_factor", 0.1}, {"steps", 1}};
  j["materials"]["default"] = law(1000, 3500);
  j["templates"]["pair"]["paired_particle"] = {{"diameter", 1e-3}, {"centre_distance", 5e-4}};
  j["walls"] = json::array({plate});
  j["bodies"] = json::array({{{"generate", gen}}});
  const Scene s = load_scene(j, "g");
  ASSERT_EQ(s.system.bodies.size(), 70u);
  const auto& S = s.system.spheres;
  const Eigen::Vector3d c(0, 0, 4e-3), n(0, 0, -1);
  std::size_t near_plane = 0;
  for (std::size_t i = 0; i < S.size(); ++i) {
    const Eigen::Vector3d rel = S.position[i] - c;
    const double d = rel.dot(n), rho = (rel - d * n).norm();
    const double dist = rho <= 3e-3 ? std::abs(d) : std::hypot(d, rho - 3e-3);
    EXPECT_GE(dist, S.radius[i]) << "sphere " << i << " of body " << S.body[i]
                                 << " cuts the plate (d = " << d << ", rho = " << rho << ")";
    if (std::abs(d) < 1e-3) ++near_plane;
  }
  // The region is dense enough that bodies do sit beside the plate's plane (past its rim).
  EXPECT_GT(near_plane, 0u);
}
