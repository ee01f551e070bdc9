// The trajectory of `demkit bench bed` (the shared settled bed, Hooke law on spheres and walls,
// 200 steps) as a checksum of the bit patterns of every body's position, velocity and spin, on
// one and on two threads. A refactor of the solver must leave it unchanged; a change of the
// arithmetic (summation order, a formula written differently) changes it and must say so in its
// commit message, with the new value and why the old one was not kept.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "reference/solver/builder.hpp"
#include "reference/solver/solver.hpp"

using namespace demkit::ref;
using V3 = Eigen::Vector3d;

namespace {

// Bit-pattern checksum (FNV-1a over the bytes of every double).
struct Fnv {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void add(double x) {
    std::uint64_t u;
    std::memcpy(&u, &x, sizeof u);
    for (int b = 0; b < 8; ++b) {
      h ^= (u >> (8 * b)) & 0xffu;
      h *= 0x100000001b3ull;
    }
  }
  void add(const V3& v) {
    for (int c = 0; c < 3; ++c)
      add(v[c]);
  }
};

EepaParams hooke() {
  EepaParams p;
  p.k1 = p.k2 = 1000;
  p.e = 0.4;
  p.kt = 2.0 / 7.0 * 1000;
  p.mu = 0.5;
  return p;
}

// Same scene as cli/cmd_bench.cpp's bed_scene(…, "hooke").
bool bed(DemSystem& s) {
  std::ifstream in(DEMKIT_BED_CSV);
  if (!in) return false;
  std::string line;
  std::getline(in, line);  // id,x,y,z,diameter,density
  set_uniform_law(s, hooke());
  while (std::getline(in, line)) {
    for (char& c : line)
      if (c == ',') c = ' ';
    std::istringstream row(line);
    double id, x, y, z, d, rho;
    if (!(row >> id >> x >> y >> z >> d >> rho)) continue;
    add_sphere_body(s, V3(x, y, z), 0.5 * d, rho);
  }
  add_linear_wall(s, WallGeometry::plane(V3::Zero(), V3(0, 0, 1)), hooke(), "floor");
  add_linear_wall(s, WallGeometry::cylinder_inside(V3::Zero(), V3(0, 0, 1), 7.5e-3), hooke(),
                  "side");
  s.gravity = V3(0, 0, -9.81);
  s.dt = 1e-6;
  return s.bodies.size() == 4407;
}

std::uint64_t checksum(const Solver& solver) {
  Fnv f;
  const auto& b = solver.system().bodies;
  for (std::size_t i = 0; i < b.size(); ++i) {
    f.add(b.position[i]);
    f.add(b.velocity[i]);
    f.add(b.omega[i]);
  }
  return f.h;
}

// Value of the trajectory at commit "bed checksum test" (before the contact-law refactor).
constexpr std::uint64_t kBedChecksum = 0x0523cd1e94ab6f37ull;

}  // namespace

TEST(BedChecksum, TwoHundredHookeStepsOnOneAndTwoThreads) {
  if (DEMKIT_NATIVE_BUILD != 0)
    GTEST_SKIP() << "DEMKIT_NATIVE=ON (-march=native): FMA contraction changes the bits; the "
                    "checksum is defined on the portable build";
  DemSystem s;
  if (!bed(s)) GTEST_SKIP() << "shared scene not found: " << DEMKIT_BED_CSV;
  for (int threads : {1, 2}) {
    SolverOptions opt;
    opt.threads = threads;
    Solver solver(s, opt);
    solver.run(200);
    EXPECT_GT(solver.sphere_contacts(), 8000u) << "the bed must be in contact";
    EXPECT_EQ(checksum(solver), kBedChecksum)
        << std::hex << "threads " << threads << ": 0x" << checksum(solver);
  }
}
