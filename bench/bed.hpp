// The shared throughput bed (../shared/scenes/README.md) as a DemSystem, for the bench binaries
// (perf_counts, bench_limit): spheres at rest from a CSV (id,x,y,z,diameter,density), a floor at
// z = 0 and an inside-of-cylinder wall of radius `radius` around the z axis, g = 9.81 m/s^2 along
// -z, dt = 1e-6 s. Laws:
//   hooke: k = 1000 N/m, kt = 2/7 k, damping for e = 0.4, mu = 0.5, pairs and walls (as LAMMPS);
//   eskal: pairs EEPA n = 1, k1 = 1 kN/m, k2 = 3.5 kN/m, f0 = -3 mN, kadh = 0, e = 0.4, mu = 0.5,
//          kt = k1 and |ft| <= mu |fn| (what LIGGGHTS' edinburgh/stiffness does); walls linear k =
//          1000 N/m, kt = k1.
// The same scene as `demkit bench bed --law hooke|eskal` (cli/cmd_bench.cpp).
#pragma once

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "reference/solver/builder.hpp"
#include "reference/solver/system.hpp"

namespace demkit::bench {

inline ref::EepaParams bed_law(const std::string& law, bool wall) {
  ref::EepaParams p;
  p.k1 = p.k2 = 1000;
  p.e = 0.4;
  p.mu = 0.5;
  p.kt = 2.0 / 7.0 * 1000;
  if (law == "eskal") {
    p.kt = 1000;
    p.friction_limit = ref::FrictionLimit::total_normal;  // LIGGGHTS: |Ft| <= mu |Fn|
    if (!wall) {
      p.k2 = 3500;
      p.f0 = -0.003;
    }
  } else if (law != "hooke") {
    throw std::runtime_error("bed law must be hooke or eskal");
  }
  return p;
}

inline ref::DemSystem bed_system(const std::string& csv, const std::string& law,
                                 double radius = 7.5e-3) {
  ref::DemSystem s;
  ref::set_uniform_law(s, bed_law(law, false));
  std::ifstream in(csv);
  if (!in) throw std::runtime_error(csv + ": cannot open");
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    double id, x, y, z, d, rho;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf", &id, &x, &y, &z, &d, &rho) == 6)
      ref::add_sphere_body(s, Eigen::Vector3d(x, y, z), 0.5 * d, rho);
  }
  const auto floor = ref::WallGeometry::plane(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1));
  const auto side =
      ref::WallGeometry::cylinder_inside(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 1), radius);
  ref::add_linear_wall(s, floor, bed_law(law, true), "floor");
  ref::add_linear_wall(s, side, bed_law(law, true), "side");
  s.gravity = Eigen::Vector3d(0, 0, -9.81);
  s.dt = 1e-6;
  return s;
}

}  // namespace demkit::bench
