// demkit bench bed --scene FILE.csv --steps N [--threads T] [--law hooke|eepa|eskal] [--radius R]
// The throughput scene of ../shared/scenes/README.md: spheres at rest from the CSV, a floor at
// z = 0 and a cylinder of radius 7.5 mm around the z axis, g = 9.81 m/s^2 along -z, dt = 1e-6 s.
//   hooke: linear spring k = 1000 N/m, kt = 2/7 k, damping for e = 0.4, mu = 0.5, the same law on
//          the floor and the cylinder (what LAMMPS gran/hooke/history + fix wall/gran run);
//   eepa:  the calibrated ESKAL set (k2 = 3.5 kN/m, f0 = -3 mN, mu_r = 0.001) between spheres,
//          Hertz–Mindlin walls with the paper's values;
//   eskal: EEPA n = 1, k1 = 1 kN/m, k2 = 3.5 kN/m, f0 = -3 mN, kadh = 0, e = 0.4, mu = 0.5 with
//          kt = k1 and |ft| <= mu |fn| (what LIGGGHTS edinburgh/stiffness does), linear walls
//          k = 1000 N/m, kt = k1 (the peer comparison of bench/peers.py).
// --radius: the cylinder's radius (default 7.5 mm; the scaling beds of bench/scaling.py are wider).
// Prints one JSON object (sphere_steps_per_second, steps, threads, contacts_per_sphere, ...).
#include <chrono>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli/commands.hpp"
#include "input/csv.hpp"
#include "reference/solver/builder.hpp"
#include "reference/solver/solver.hpp"

namespace demkit::cli {
namespace {

ref::EepaParams hooke() {
  ref::EepaParams p;
  p.k1 = p.k2 = 1000;
  p.e = 0.4;
  p.kt = 2.0 / 7.0 * 1000;
  p.mu = 0.5;
  return p;
}

ref::EepaParams eskal(bool wall) {
  auto p = hooke();
  p.kt = 1000;
  p.friction_limit = ref::FrictionLimit::total_normal;
  if (!wall) {
    p.k2 = 3500;
    p.f0 = -0.003;
  }
  return p;
}

ref::DemSystem bed_scene(const std::string& csv, const std::string& law, double radius) {
  const auto t = input::read_csv(csv, {"id", "x", "y", "z", "diameter", "density"}, {});
  ref::DemSystem s;
  if (law == "hooke") {
    ref::set_uniform_law(s, hooke());
  } else if (law == "eskal") {
    ref::set_uniform_law(s, eskal(false));
  } else {
    auto p = hooke();
    p.k2 = 3500;
    p.f0 = -0.003;
    p.mu_r = 0.001;
    ref::set_uniform_law(s, p);
  }
  const auto& X = t.columns[t.column("x")];
  const auto& Y = t.columns[t.column("y")];
  const auto& Z = t.columns[t.column("z")];
  const auto& D = t.columns[t.column("diameter")];
  const auto& R = t.columns[t.column("density")];
  for (std::size_t i = 0; i < t.rows(); ++i) {
    if (!(D[i] > 0) || !(R[i] > 0))
      throw input::InputError(csv + ":" + std::to_string(t.line[i]) +
                              ": diameter and density must be > 0");
    ref::add_sphere_body(s, Eigen::Vector3d(X[i], Y[i], Z[i]), 0.5 * D[i], R[i]);
  }
  const auto floor = ref::WallGeometry::plane(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1));
  const auto side =
      ref::WallGeometry::cylinder_inside(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1), radius);
  if (law == "hooke" || law == "eskal") {
    ref::add_linear_wall(s, floor, law == "hooke" ? hooke() : eskal(true), "floor");
    ref::add_linear_wall(s, side, law == "hooke" ? hooke() : eskal(true), "side");
  } else {
    ref::HertzMindlinParams hm;
    hm.e = 0.4;
    hm.mu_wall = 0.1;
    ref::add_wall(s, floor, hm, "floor");
    hm.mu_wall = 0;
    ref::add_wall(s, side, hm, "side");
  }
  s.gravity = Eigen::Vector3d(0, 0, -9.81);
  s.dt = 1e-6;
  return s;
}

}  // namespace

void add_bench_commands(CLI::App& app, Action& action) {
  auto* bench = app.add_subcommand("bench", "Throughput benchmarks of the reference solver");
  bench->require_subcommand(1);
  auto* bed =
      bench->add_subcommand("bed", "The shared settled-bed scene (../shared/scenes/README.md)");
  static std::string scene, law = "hooke";
  static long long steps = 20000;
  static double radius = 7.5e-3;
  static int threads = 1;
  static std::string simd = "best";
  bed->add_option("--scene", scene, "CSV: id,x,y,z,diameter,density")->required();
  bed->add_option("--steps", steps, "time steps (dt = 1e-6 s)");
  bed->add_option("--threads", threads, "OpenMP threads");
  bed->add_option("--law", law, "hooke | eepa | eskal");
  bed->add_option("--radius", radius, "radius of the cylinder wall, m (default 7.5e-3)");
  bed->add_option("--simd", simd,
                  "pair kernel: best | scalar | sse2 | avx2 | avx512 (same bits; default best)");
  bed->callback([&action] {
    action = [] {
      if (law != "hooke" && law != "eepa" && law != "eskal")
        throw input::InputError("--law: must be hooke, eepa or eskal (got " + law + ")");
      if (!(radius > 0)) throw input::InputError("--radius: must be > 0");
      if (steps <= 0) throw input::InputError("--steps: must be > 0");
      if (threads < 1 || threads > 256) throw input::InputError("--threads: must be in 1..256");
      ref::SolverOptions opt;
      opt.threads = threads;
      try {
        opt.simd = ref::simd_width_from_name(simd);
      } catch (const std::invalid_argument& e) {
        throw input::InputError(std::string("--") + e.what());
      }
      if (opt.simd != ref::SimdWidth::best && ref::simd_width_available(opt.simd) != opt.simd)
        throw input::InputError("--simd: this CPU cannot run " + simd);
      ref::Solver solver(bed_scene(scene, law, radius), opt);
      const std::size_t n = solver.system().spheres.size();
      const auto t0 = std::chrono::steady_clock::now();
      double contacts = 0;
      const long long samples = 10, every = std::max(1LL, steps / samples);
      long long sampled = 0;
      for (long long s = 0; s < steps;) {
        const long long chunk = std::min(every - s % every, steps - s);
        solver.run(static_cast<std::uint64_t>(chunk));  // run(): the steps' kicks fused
        s += chunk;
        if (s % every == 0) {
          contacts += static_cast<double>(solver.sphere_contacts());
          ++sampled;
        }
      }
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::size_t wall_contacts = 0;
      for (std::size_t w = 0; w < solver.system().walls.size(); ++w)
        wall_contacts += solver.system().walls.load[w].contacts;
      nlohmann::json j;
      j["sphere_steps_per_second"] = static_cast<double>(n) * static_cast<double>(steps) / wall;
      j["steps"] = steps;
      j["threads"] = threads;
      j["spheres"] = n;
      // mean over the run of 2 x touching sphere pairs / spheres (sphere-sphere contacts only)
      j["contacts_per_sphere"] =
          sampled ? 2.0 * contacts / static_cast<double>(sampled) / static_cast<double>(n) : 0.0;
      j["wall_contacts"] = wall_contacts;
      j["wall_time_s"] = wall;
      j["law"] = law;
      j["kernel"] = solver.features().name();
      j["simd"] = ref::simd_width_name(solver.simd_width());
      j["neighbor_builds"] = solver.neighbor_builds();
      j["listed_pairs"] = solver.listed_pairs();
      j["hardware_threads"] = std::thread::hardware_concurrency();
      std::cout << j.dump() << "\n";
      return 0;
    };
  });
}

}  // namespace demkit::cli
