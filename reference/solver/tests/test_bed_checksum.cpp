// The trajectory of `demkit bench bed` (the shared settled bed, Hooke law on spheres and walls,
// 200 steps) as a checksum of the bit patterns of every body's position, velocity and spin, on
// one and on two threads. A refactor of the solver must leave it unchanged; a change of the
// arithmetic (summation order, a formula written differently) changes it and must say so in its
// commit message, with the new value and why the old one was not kept.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "reference/solver/builder.hpp"
#include "reference/solver/solver.hpp"
#include "reference/solver/tests/bit_checksum.hpp"

using namespace demkit::ref;
using V3 = Eigen::Vector3d;

namespace {

using demkit::ref::test::add_wall_loads;
using demkit::ref::test::Fnv;
using demkit::ref::test::split;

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

// The bed with rolling friction (mu_r = 0.01) and every `every`-th body spinning at omega.
bool rolling_bed(DemSystem& s, std::size_t every, const V3& omega) {
  if (!bed(s)) return false;
  EepaParams rolling = hooke();
  rolling.mu_r = 0.01;
  set_uniform_law(s, rolling);
  for (std::size_t b = 0; b < s.bodies.size(); b += every)
    s.bodies.omega[b] = omega;
  return true;
}

// The bits of every wall's load (bit_checksum.hpp).
std::uint64_t load_checksum(const Solver& solver) {
  Fnv f;
  add_wall_loads(f, solver);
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
  std::uint64_t loads_one_thread = 0;
  for (int threads : {1, 2}) {
    SolverOptions opt;
    opt.threads = threads;
    Solver solver(s, opt);
    solver.run(200);
    EXPECT_GT(solver.sphere_contacts(), 8000u) << "the bed must be in contact";
    EXPECT_EQ(checksum(solver), kBedChecksum)
        << std::hex << "threads " << threads << ": 0x" << checksum(solver);
    EXPECT_GT(solver.system().walls.load[0].contacts, 100u) << "the floor must carry the bed";
    if (threads == 1)
      loads_one_thread = load_checksum(solver);
    else
      EXPECT_EQ(load_checksum(solver), loads_one_thread) << "wall loads on two threads";
  }
}

// Two threads each summing their own bodies give the one-thread bits wherever the bodies are cut
// between them: cuts chosen through recut_bodies() (thread 0 with a sixth of the bodies, then
// most of them, with rolling friction so that both threads' spin caps are read), and the cuts
// run() takes itself from measured times when it may move the cut at every step (two and three
// threads).
TEST(BedChecksum, AnyCutOfTheBodiesBetweenThreadsGivesTheSameBits) {
  if (DEMKIT_NATIVE_BUILD != 0) GTEST_SKIP() << "defined on the portable build";
  DemSystem s;
  if (!rolling_bed(s, 5, V3(-20, 30, 10)))
    GTEST_SKIP() << "shared scene not found: " << DEMKIT_BED_CSV;
  const std::size_t nb = s.bodies.size();
  Solver one(s);
  one.run(200);
  SolverOptions chosen;
  chosen.threads = 2;
  chosen.rebalance_every = 0;  // only the cuts below
  Solver two(s, chosen);
  ASSERT_TRUE(two.owner_sums());
  ASSERT_EQ(two.body_cut(), (std::vector<std::size_t>{0, nb / 2, nb}));
  two.run(40);
  two.recut_bodies({30.0, 1.0});  // thread 0 far slower: it keeps few bodies
  const std::size_t few = two.body_cut()[1];
  EXPECT_LT(few, nb / 3);
  two.run(40);
  two.step();
  two.recut_bodies({1.0, 400.0});  // then thread 1
  EXPECT_GT(two.body_cut()[1], nb * 3 / 5);
  two.run(59);
  two.recut_bodies({1.0, 1.0});  // balanced times: the cut stays
  EXPECT_GT(two.body_cut()[1], nb * 3 / 5);
  two.run(60);
  EXPECT_EQ(checksum(two), checksum(one)) << "cuts chosen";
  EXPECT_EQ(load_checksum(two), load_checksum(one)) << "cuts chosen";

  // Three threads too: the wall loads then pass along the relay twice per step.
  for (int threads : {2, 3}) {
    SolverOptions measured;
    measured.threads = threads;
    measured.rebalance_every = 1;
    Solver every(s, measured);
    every.run(200);
    EXPECT_EQ(every.body_cut().size(), static_cast<std::size_t>(threads) + 1);
    EXPECT_EQ(checksum(every), checksum(one)) << threads << " threads, cuts measured every step";
    EXPECT_EQ(load_checksum(every), load_checksum(one))
        << threads << " threads, cuts measured every step";
  }
}

// run(n) lets each step's second half-kick be done by the next step's sphere pass; n calls of
// step() do not. Both must give the same bits, here across two finite checks (every 64 steps),
// with rolling friction (the sphere pass's spin cap) and on one and two threads.
TEST(BedChecksum, RunFusesTheKicksWithTheBitsOfSingleSteps) {
  if (DEMKIT_NATIVE_BUILD != 0) GTEST_SKIP() << "defined on the portable build";
  DemSystem s;
  if (!rolling_bed(s, 7, V3(30, -20, 10)))
    GTEST_SKIP() << "shared scene not found: " << DEMKIT_BED_CSV;
  for (int threads : {1, 2}) {
    SolverOptions opt;
    opt.threads = threads;
    Solver stepped(s, opt), ran(s, opt);
    for (int k = 0; k < 150; ++k)
      stepped.step();
    ran.run(100);
    ran.run(50);
    EXPECT_EQ(checksum(ran), checksum(stepped)) << "threads " << threads;
    EXPECT_EQ(load_checksum(ran), load_checksum(stepped)) << "threads " << threads;
  }
}

// The batched pair kernel (pair_batch.cpp) at every vector width this CPU has gives the scalar
// kernel's trajectory bit for bit, on one and two threads (the Hooke bed: tangential springs,
// both walls) and on the EEPA bed with adhesion (ESKAL n = 1: every branch of the law).
TEST(BedChecksum, EveryVectorWidthGivesTheScalarKernelsBits) {
  if (DEMKIT_NATIVE_BUILD != 0) {
    GTEST_SKIP() << "defined on the portable build";
  }
  for (const bool eskal : {false, true}) {
    DemSystem s;
    if (!bed(s)) GTEST_SKIP() << "shared scene not found: " << DEMKIT_BED_CSV;
    if (eskal) {
      EepaParams p = hooke();
      p.k2 = 3500;
      p.f0 = -0.003;
      p.kt = 1000;
      set_uniform_law(s, p);
    }
    SolverOptions scalar;
    scalar.simd = SimdWidth::scalar;
    Solver ref(s, scalar);
    ASSERT_EQ(ref.simd_width(), SimdWidth::scalar);
    ref.run(200);
    const std::uint64_t want = checksum(ref);
    if (!eskal) {
      EXPECT_EQ(want, kBedChecksum);
    }
    for (const SimdWidth w : {SimdWidth::sse2, SimdWidth::avx2, SimdWidth::avx512}) {
      if (simd_width_available(w) != w) continue;  // the CPU lacks it
      for (int threads : {1, 2}) {
        SolverOptions opt;
        opt.simd = w;
        opt.threads = threads;
        Solver solver(s, opt);
        ASSERT_EQ(solver.simd_width(), w);
        solver.run(200);
        EXPECT_EQ(checksum(solver), want)
            << "eskal " << eskal << " width " << static_cast<int>(w) << " threads " << threads;
      }
    }
  }
}

// The same for paired-sphere clumps with adhesion (kadh > 0: the adhesive branch), rolling
// friction and the eq13 friction limit, packed so that they collide, load and pull apart: the
// clump levers, the rolling couple added in pass C and every EEPA branch of the batched kernel.
TEST(BedChecksum, ClumpsWithAdhesionAndRollingAtEveryVectorWidth) {
  if (DEMKIT_NATIVE_BUILD != 0) {
    GTEST_SKIP() << "defined on the portable build";
  }
  DemSystem s;
  EepaParams p;
  p.k1 = 1000;
  p.k2 = 5000;
  p.f0 = -0.002;
  p.kadh = 800;
  p.e = 0.5;
  p.kt = 2000.0 / 7;
  p.mu = 0.5;
  p.mu_r = 0.001;
  set_uniform_law(s, p);
  s.gravity = V3(0, 0, -9.81);
  const Clump pair = paired_particle();
  std::uint64_t lcg = 12345;
  const auto u = [&] {  // uniform in [-1, 1)
    lcg = lcg * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(lcg >> 11) * 0x1p-52 - 1.0;
  };
  for (int layer = 0; layer < 6; ++layer)
    for (int a = -3; a <= 3; ++a)
      for (int b = -3; b <= 3; ++b) {
        const V3 x(a * 1.3e-3 + 5e-5 * u(), b * 1.3e-3 + 5e-5 * u(), 0.8e-3 + layer * 1.3e-3);
        add_clump_body(
            s, pair, x,
            Eigen::Quaterniond(Eigen::AngleAxisd(3 * u(), V3(u(), u(), 1).normalized())));
        s.bodies.velocity.back() = V3(0.05 * u(), 0.05 * u(), -0.1);
      }
  EepaParams wall = p;
  wall.k2 = wall.k1;
  wall.f0 = wall.kadh = 0;
  wall.mu_r = 0;
  add_linear_wall(s, WallGeometry::plane(V3::Zero(), V3(0, 0, 1)), wall, "floor");
  s.dt = 2e-6;
  const auto run = [&](SimdWidth w, int threads) {
    Solver solver(s, split(w, threads));
    EXPECT_EQ(solver.simd_width(), w);
    solver.run(1500);
    std::size_t tensile = 0;
    double mean = 0;
    solver.tensile_contacts(tensile, mean);
    EXPECT_GT(tensile, 0u) << "some contacts must be adhesive";
    EXPECT_GT(solver.sphere_contacts(), 100u);
    return checksum(solver);
  };
  const std::uint64_t want = run(SimdWidth::scalar, 1);
  for (const SimdWidth w : {SimdWidth::sse2, SimdWidth::avx2, SimdWidth::avx512}) {
    if (simd_width_available(w) != w) continue;
    for (int threads : {1, 2})
      EXPECT_EQ(run(w, threads), want) << "width " << simd_width_name(w) << " threads " << threads;
  }
  // The same clumps with their spheres listed out of body order (every body's first sphere,
  // then every second one): a pair's second body can then precede its first, which pass C's
  // running sum of the first body must notice when two threads each sum their own bodies.
  DemSystem mixed = s;
  const std::size_t ns = s.spheres.size();
  SphereArrays& m = mixed.spheres;
  for (std::size_t q = 0; q < ns; ++q) {
    const std::size_t from = q < ns / 2 ? 2 * q : 2 * (q - ns / 2) + 1;
    m.body[q] = s.spheres.body[from];
    m.offset[q] = s.spheres.offset[from];
    m.radius[q] = s.spheres.radius[from];
    m.type[q] = s.spheres.type[from];
  }
  const auto run_mixed = [&](SimdWidth w, int threads) {
    Solver solver(mixed, split(w, threads));
    solver.run(1500);
    if (threads > 1) {
      EXPECT_TRUE(solver.owner_sums()) << "the threads must sum their own bodies";
    }
    return checksum(solver);
  };
  const std::uint64_t want_mixed = run_mixed(SimdWidth::scalar, 1);
  for (const SimdWidth w : {SimdWidth::sse2, SimdWidth::avx2, SimdWidth::avx512}) {
    if (simd_width_available(w) != w) continue;
    EXPECT_EQ(run_mixed(w, 2), want_mixed)
        << "spheres out of body order, width " << simd_width_name(w);
  }
}

// Clumps spun fast enough that the free rotor's half-angles (a quarter or a half of dt times a
// body-frame spin component) fall in each of its forms: below 0.01 (the short polynomial), up to
// 1/4 (the long one, which differs from the short one in the last bit from about 0.05 on), and
// beyond 1/4, where the scalar rotor calls std::sin and the vectorised body
// pass (rigid_pass.cpp) must hand the share to the scalar path: its polynomial is ~100 ulp off at
// 0.5, so taking it there would change the bits. Half of them fall onto the floor and roll, so
// the kicks carry torques. Every width and thread count against the scalar path, orientation and
// body-frame momentum included.
TEST(BedChecksum, SpinningClumpsTakeEveryRotorFormWithTheScalarBits) {
  if (DEMKIT_NATIVE_BUILD != 0) {
    GTEST_SKIP() << "defined on the portable build";
  }
  const auto state = [](const Solver& solver) {  // checksum() continued over q and L_b
    Fnv f{checksum(solver)};
    const auto& b = solver.system().bodies;
    for (std::size_t i = 0; i < b.size(); ++i) {
      f.add(V3(b.orientation[i].vec()));
      f.add(b.orientation[i].w());
      f.add(b.angular_momentum_body[i]);
    }
    return f.h;
  };
  // dt = 2e-6 s: 5e3 rad/s gives half-angles <= 0.005, 1e5 up to 0.1 (both polynomials; the
  // rotor's bound, 0.5 dt |L| max 1/I <= 0.16 with this clump's I_t / I_a = 1.6, keeps every body
  // in the vectorised pass), 5e5 up to 0.5.
  for (const double spin : {5e3, 1e5, 5e5}) {
    DemSystem s;
    EepaParams p = hooke();
    p.mu_r = 0.001;
    set_uniform_law(s, p);
    s.gravity = V3(0, 0, -9.81);
    std::uint64_t lcg = 777;
    const auto u = [&] {  // uniform in [-1, 1)
      lcg = lcg * 6364136223846793005ull + 1442695040888963407ull;
      return static_cast<double>(lcg >> 11) * 0x1p-52 - 1.0;
    };
    const Clump pair = paired_particle();
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) {
        const V3 x(a * 2.5e-3, b * 2.5e-3, (a + b) % 2 ? 0.7e-3 : 3e-3);
        const V3 axis = V3(u(), u(), u()).normalized();
        add_clump_body(s, pair, x, Eigen::Quaterniond(Eigen::AngleAxisd(3 * u(), axis)), 0,
                       V3(0.05 * u(), 0.05 * u(), -0.2), spin * (0.5 + 0.5 * u()) * axis);
      }
    add_linear_wall(s, WallGeometry::plane(V3::Zero(), V3(0, 0, 1)), p, "floor");
    s.dt = 2e-6;
    const auto run = [&](SimdWidth w, int threads) {
      Solver solver(s, split(w, threads));
      solver.run(400);
      return state(solver);
    };
    const std::uint64_t want = run(SimdWidth::scalar, 1);
    for (const SimdWidth w : {SimdWidth::sse2, SimdWidth::avx2, SimdWidth::avx512}) {
      if (simd_width_available(w) != w) continue;
      for (int threads : {1, 2})
        EXPECT_EQ(run(w, threads), want)
            << "spin " << spin << " rad/s, width " << simd_width_name(w) << " threads " << threads;
    }
  }
}

// Two threads on a bed whose spheres are numbered against space (t -> 1000003 t mod n): half of
// the pairs cross the threads' shares, so the solver gathers pair slots instead of summing per
// owner; every width still gives the one-thread scalar bits.
TEST(BedChecksum, ScatteredNumberingGathersSlotsWithTheSameBits) {
  if (DEMKIT_NATIVE_BUILD != 0) {
    GTEST_SKIP() << "defined on the portable build";
  }
  DemSystem sorted;
  if (!bed(sorted)) GTEST_SKIP() << "shared scene not found: " << DEMKIT_BED_CSV;
  DemSystem s;
  set_uniform_law(s, hooke());
  const std::size_t n = sorted.bodies.size();
  for (std::size_t t = 0; t < n; ++t) {
    const std::size_t i = (t * 1000003u) % n;  // a bijection: 1000003 is prime
    const double r = sorted.spheres.radius[i];
    add_sphere_body(s, sorted.bodies.position[i], r,
                    sorted.bodies.mass[i] / (4.0 / 3.0 * 3.14159265358979323846 * r * r * r));
  }
  ASSERT_EQ(s.bodies.size(), n);
  s.walls = sorted.walls;
  s.gravity = sorted.gravity;
  s.dt = sorted.dt;
  SolverOptions scalar;
  scalar.simd = SimdWidth::scalar;
  Solver ref(s, scalar);
  ref.run(200);
  const std::uint64_t want = checksum(ref);
  for (const SimdWidth w :
       {SimdWidth::scalar, SimdWidth::sse2, SimdWidth::avx2, SimdWidth::avx512}) {
    if (simd_width_available(w) != w) continue;
    SolverOptions opt;
    opt.simd = w;
    opt.threads = 2;
    Solver solver(s, opt);
    EXPECT_FALSE(solver.owner_sums());
    solver.run(200);
    EXPECT_EQ(checksum(solver), want) << "width " << simd_width_name(w);
  }
}

// The batched wall pass (wall_batch.cpp) against the general one (simd = scalar): spheres thrown
// at a tilted floor and at the lower end of an inside cylinder of finite length, so that faces
// are taken by the lanes and end-circle contacts fall back to the general path in candidate
// order; the wall law clamps tension and caps friction at mu |f_n| (the other selections).
TEST(BedChecksum, BatchedWallsGiveTheGeneralPathsBits) {
  if (DEMKIT_NATIVE_BUILD != 0) {
    GTEST_SKIP() << "defined on the portable build";
  }
  DemSystem s;
  set_uniform_law(s, hooke());
  s.gravity = V3(0, 0, -9.81);
  s.dt = 1e-6;
  const double R = 4e-3, zmin = 1e-3, r = 0.4e-3;
  std::uint64_t lcg = 777;
  const auto u = [&] {  // uniform in [0, 1)
    lcg = lcg * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(lcg >> 11) * 0x1p-53;
  };
  for (int k = 0; k < 120; ++k) {
    const double phi = 6.283185307179586 * k / 120, rho = 3.3e-3 + 0.3e-3 * u();
    const V3 x(rho * std::cos(phi), rho * std::sin(phi), 0.6e-3 + 2.4e-3 * u());
    const V3 v = 0.2 * V3(std::cos(phi), std::sin(phi), -1.0 - u());
    add_sphere_body(s, x, r, 2500, 0, v, V3(100 * u(), -100 * u(), 50 * u()));
  }
  EepaParams wall = hooke();
  wall.limit_force = true;
  wall.friction_limit = FrictionLimit::total_normal;
  add_linear_wall(s, WallGeometry::plane(V3::Zero(), V3(0.1, 0, 1)), wall, "floor");
  add_linear_wall(s, WallGeometry::cylinder_inside(V3::Zero(), V3(0, 0, 1), R, zmin, 0.02), wall,
                  "side");
  int edge_seen = 0;
  const auto run = [&](SimdWidth w, int threads) {
    Solver solver(s, split(w, threads));
    for (int step = 0; step < 3000; step += 100) {
      solver.run(100);
      if (w != SimdWidth::scalar) continue;
      // end-circle contacts at some point of the run: a centre below zmin within r of the rim
      for (const V3& x : solver.system().spheres.position) {
        const double rho = std::hypot(x.x(), x.y());
        if (x.z() < zmin && std::hypot(R - rho, zmin - x.z()) < r) ++edge_seen;
      }
    }
    EXPECT_GT(solver.system().walls.normal_load(1), 0.0);
    return checksum(solver) ^ load_checksum(solver);
  };
  const std::uint64_t want = run(SimdWidth::scalar, 1);
  EXPECT_GT(edge_seen, 0) << "no sphere reached the cylinder's end circle";
  for (const SimdWidth w : {SimdWidth::sse2, SimdWidth::avx2, SimdWidth::avx512}) {
    if (simd_width_available(w) != w) continue;
    for (int threads : {1, 2})
      EXPECT_EQ(run(w, threads), want) << "width " << simd_width_name(w) << " threads " << threads;
  }
}
