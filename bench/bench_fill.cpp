// Rainfall fill for the scaling beds (bench/scaling.py): runs a scene JSON whose bodies come from a
// `generate` block (random sequential addition in a region, then fall and settle under gravity,
// reference/scene) and writes the settled spheres as the bed CSV the throughput runs read
// (id,x,y,z,diameter,density, like ../shared/scenes/settled-bed-4407.csv).
//
// The fill runs with a neighbour skin of 0.3 mm (the solver's default, 0.1 d, would rebuild the
// list every few steps while the spheres fall); the skin does not change the physics.
//
//   bench_fill SCENE.json OUT.csv      prints {"spheres", "steps", "dt", "seconds",
//   "kinetic_energy",
//                                      "max_speed", "max_z"} on stdout
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "reference/scene/scene.hpp"
#include "reference/scene/scene_run.hpp"

using namespace demkit::ref;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: bench_fill SCENE.json OUT.csv\n");
    return 2;
  }
  try {
    auto sc = scene::load_scene_file(argv[1]);
    sc.solver.skin = 3e-4;
    scene::SceneRun run(std::move(sc));
    const auto t0 = std::chrono::steady_clock::now();
    run.run();
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const DemSystem& s = run.system();
    const std::string tmp = std::string(argv[2]) + ".tmp";
    {
      std::ofstream out(tmp);
      out << "id,x,y,z,diameter,density\n";
      char line[256];
      for (std::size_t i = 0; i < s.spheres.size(); ++i) {
        const auto b = s.spheres.body[i];
        const double r = s.spheres.radius[i];
        const double rho = s.bodies.mass[b] / (4.0 / 3.0 * std::numbers::pi * r * r * r);
        const auto& x = s.spheres.position[i];
        std::snprintf(line, sizeof line, "%zu,%.17g,%.17g,%.17g,%.17g,%.17g\n", i + 1, x.x(), x.y(),
                      x.z(), 2 * r, rho);
        out << line;
      }
      if (!out) throw std::runtime_error(tmp + ": write failed");
    }
    std::filesystem::rename(tmp, argv[2]);
    double vmax = 0, zmax = 0;
    for (const auto& v : s.bodies.velocity)
      vmax = std::max(vmax, v.norm());
    for (const auto& x : s.spheres.position)
      zmax = std::max(zmax, x.z());
    nlohmann::json j;
    j["spheres"] = s.spheres.size();
    j["steps"] = run.solver().steps();
    j["dt"] = s.dt;
    j["seconds"] = secs;
    j["kinetic_energy"] = run.solver().kinetic_energy();
    j["max_speed"] = vmax;
    j["max_z"] = zmax;
    std::cout << j.dump() << "\n";
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_fill: %s\n", e.what());
    return 2;
  }
  return 0;
}
