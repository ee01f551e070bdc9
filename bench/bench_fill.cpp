// Rainfall fill for the scaling beds (bench/scaling.py): runs a scene JSON whose bodies come from a
// `generate` block (random sequential addition in a region, then fall and settle under gravity,
// reference/scene) and writes the settled spheres as the bed CSV the throughput runs read
// (id,x,y,z,diameter,density, like ../shared/scenes/settled-bed-4407.csv).
//
// The spheres are written along a space-filling curve (Morton order of cells one diameter wide,
// z the most significant axis), as a sorted scene file would be: the solver sums contacts in
// the order of the spheres' numbers, so their numbering decides its memory locality and whether
// two threads can each sum their own half (owner mode; performance-notes.md). The order is
// recorded as "order": "morton" in the printed JSON.
//
// The fill runs with a neighbour skin of 0.3 mm (the solver's default, 0.1 d, would rebuild the
// list every few steps while the spheres fall); the skin does not change the physics.
//
//   bench_fill SCENE.json OUT.csv      prints {"spheres", "steps", "dt", "seconds",
//   "kinetic_energy",
//                                      "max_speed", "max_z"} on stdout
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <numeric>
#include <vector>

#include "reference/scene/scene.hpp"
#include "reference/scene/scene_run.hpp"

using namespace demkit::ref;

namespace {

// Spreads the low 21 bits of v to every third bit.
std::uint64_t spread3(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffull;
  v = (v | v << 16) & 0x1f0000ff0000ffull;
  v = (v | v << 8) & 0x100f00f00f00f00full;
  v = (v | v << 4) & 0x10c30c30c30c30c3ull;
  v = (v | v << 2) & 0x1249249249249249ull;
  return v;
}

// Sphere indices in Morton order of their cells (z, then y, then x bits, z most significant);
// ties keep the fill's order.
std::vector<std::size_t> morton_order(const DemSystem& s) {
  const std::size_t n = s.spheres.size();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  double cell = 0;
  for (std::size_t i = 0; i < n; ++i) {
    lo = lo.cwiseMin(s.spheres.position[i]);
    cell = std::max(cell, 2 * s.spheres.radius[i]);
  }
  std::vector<std::uint64_t> code(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d c = (s.spheres.position[i] - lo) / cell;
    code[i] = spread3(static_cast<std::uint64_t>(c.x())) |
              spread3(static_cast<std::uint64_t>(c.y())) << 1 |
              spread3(static_cast<std::uint64_t>(c.z())) << 2;
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return code[a] < code[b]; });
  return order;
}

}  // namespace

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
      const std::vector<std::size_t> order = morton_order(s);
      for (std::size_t id = 0; id < order.size(); ++id) {
        const std::size_t i = order[id];
        const auto b = s.spheres.body[i];
        const double r = s.spheres.radius[i];
        const double rho = s.bodies.mass[b] / (4.0 / 3.0 * std::numbers::pi * r * r * r);
        const auto& x = s.spheres.position[i];
        std::snprintf(line, sizeof line, "%zu,%.17g,%.17g,%.17g,%.17g,%.17g\n", id + 1, x.x(),
                      x.y(), x.z(), 2 * r, rho);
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
    j["order"] = "morton";
    std::cout << j.dump() << "\n";
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_fill: %s\n", e.what());
    return 2;
  }
  return 0;
}
