// Two radii through every path (issue 23). Every other bitwise scene of the solver is
// monodisperse, where r_i = r_j hides a slip between the two spheres of a pair (a lever arm, an
// overlap or a rolling arm taken from the wrong sphere). Here:
//
//   - a closed form: the forces and torques of one pair of unequal spheres, both spinning, on the
//     scalar and the batched pair paths, sphere and clump kernels (the levers, the contact point
//     and both rolling arms, whatever copy of them a path runs);
//   - per path: the shared bed with every third sphere shrunk (rolling, adhesion, friction,
//     the batched linear walls; in a settled bed most spins are small, so the rolling cap binds),
//     on the sphere path and on the clump path (one far clump in the scene), and unequal-sphere
//     clumps falling onto a floor, every vector width on one and two threads against the scalar
//     paths (simd = scalar: the scalar pair kernel, the general wall path, the scalar body
//     loops), bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "reference/body/clump.hpp"
#include "reference/solver/builder.hpp"
#include "reference/solver/solver.hpp"
#include "reference/solver/tests/bit_checksum.hpp"
#include "reference/solver/tests/test_laws.hpp"

using namespace demkit::ref;
using V3 = Eigen::Vector3d;

namespace {

using demkit::ref::test::add_wall_loads;
using demkit::ref::test::Fnv;
using demkit::ref::test::split;

// Every body's state (orientation and body-frame momentum too: the clump path integrates them)
// and every wall's load.
std::uint64_t checksum(const Solver& solver) {
  Fnv f;
  const auto& b = solver.system().bodies;
  for (std::size_t i = 0; i < b.size(); ++i) {
    f.add(b.position[i]);
    f.add(b.velocity[i]);
    f.add(b.omega[i]);
    f.add(b.angular_momentum_body[i]);
    for (int c = 0; c < 4; ++c)
      f.add(b.orientation[i].coeffs()[c]);
  }
  add_wall_loads(f, solver);
  return f.h;
}

// The scene at simd = scalar on one thread, then at every width the CPU has on one and two
// threads: the same bits.
void expect_every_path_agrees(const DemSystem& s, std::uint64_t steps, const char* what) {
  const auto run = [&](SimdWidth w, int threads) {
    Solver solver(s, split(w, threads));
    EXPECT_EQ(solver.simd_width(), w) << what;
    solver.run(steps);
    return checksum(solver);
  };
  const std::uint64_t want = run(SimdWidth::scalar, 1);
  int widths = 0;
  for (const SimdWidth w : {SimdWidth::sse2, SimdWidth::avx2, SimdWidth::avx512}) {
    if (simd_width_available(w) != w) continue;  // the CPU lacks it
    ++widths;
    for (int threads : {1, 2})
      EXPECT_EQ(run(w, threads), want)
          << what << ": width " << simd_width_name(w) << ", " << threads << " threads";
  }
  EXPECT_GT(widths, 0) << "SSE2 is part of x86-64";
}

// Adhesive elasto-plastic law with friction (eq13), rolling friction and a dashpot (f_hys != f_n,
// so a rolling torque taken from the wrong force shows).
EepaParams sticky(double mu_r) {
  EepaParams p = test_laws::law(3500, -0.003, 0.4, 0.5, mu_r);
  p.kadh = 500;
  return p;
}

EepaParams linear_wall() {
  return test_laws::law(1000, 0, 0.4, 0.5);
}

// The shared bed (cli/cmd_bench.cpp's scene) with every third sphere's radius times 0.7.
bool two_radii_bed(DemSystem& s) {
  std::ifstream in(DEMKIT_BED_CSV);
  if (!in) return false;
  std::string line;
  std::getline(in, line);  // id,x,y,z,diameter,density
  set_uniform_law(s, sticky(0.05));
  std::size_t k = 0;
  while (std::getline(in, line)) {
    for (char& c : line)
      if (c == ',') c = ' ';
    std::istringstream row(line);
    double id, x, y, z, d, rho;
    if (!(row >> id >> x >> y >> z >> d >> rho)) continue;
    add_sphere_body(s, V3(x, y, z), (k++ % 3 == 2 ? 0.35 : 0.5) * d, rho);
  }
  add_linear_wall(s, WallGeometry::plane(V3::Zero(), V3(0, 0, 1)), linear_wall(), "floor");
  add_linear_wall(s, WallGeometry::cylinder_inside(V3::Zero(), V3(0, 0, 1), 7.5e-3), linear_wall(),
                  "side");
  s.gravity = V3(0, 0, -9.81);
  s.dt = 1e-6;
  return s.bodies.size() == 4407;
}

// SPEC §1 dashpot coefficient sqrt(4 m k / (1 + (pi / ln e)^2)), written out.
double beta(double k, double e, double m) {
  const double q = std::numbers::pi / std::log(e);
  return std::sqrt(4 * m * k / (1 + q * q));
}

}  // namespace

// Sphere 0 (radius r0) at the origin spins at w0 about z, sphere 1 (radius r1 != r0) at
// (r0 + r1 - delta, 0, 0) at w1 about z; no translation. The normal points from 1 to 0 (-x), the
// contact point is the middle of the overlap, at a0 = r0 - delta/2 from centre 0 and a1 = r1 -
// delta/2 from centre 1. At the first force evaluation (no spring yet, predicted spins = spins):
//   normal    F_x = -k1 delta (virgin loading, no approach speed)
//   sliding   v_t = (a0 w0 + a1 w1) along y, F_y = -(kt dt + beta_t(m*)) v_t (sticking)
//   torques   T0_z = a0 F_y - mu_r k1 delta a0,  T1_z = a1 F_y - mu_r k1 delta a1 (rolling
//             -mu_r |f_hys| a omega_hat on each, below its cap I w / dt)
// on the scalar kernel and the batched one, with lone spheres and with a far clump in the scene
// (the clump kernels' levers from the bodies' centres). Tolerance 1e-12 relative: a few ulps of
// the overlap r0 + r1 - |d| (|d| ~ 1e-3 m, delta = 1e-4 m: ~1e-15) and of the sums; a lever slip
// (r instead of r - delta/2, the other sphere's radius) is 5 % or more.
TEST(Polydisperse, PairOfTwoRadiiMatchesTheClosedFormOnEveryPath) {
  const double r0 = 0.5e-3, r1 = 0.3e-3, rho = 1e4, delta = 1e-4, w0 = 10, w1 = 4, dt = 1e-7;
  const double mu_r = 0.02, k1 = 1000, kt = 2000.0 / 7, e = 0.4;
  const double m0 = rho * 4.0 / 3.0 * std::numbers::pi * r0 * r0 * r0;
  const double m1 = rho * 4.0 / 3.0 * std::numbers::pi * r1 * r1 * r1;
  const double m_star = m0 * m1 / (m0 + m1);
  const double a0 = r0 - 0.5 * delta, a1 = r1 - 0.5 * delta;
  const double Fy = -(kt * dt + beta(kt, e, m_star)) * (a0 * w0 + a1 * w1);
  const double roll = mu_r * k1 * delta;
  for (const bool clumps : {false, true})
    for (const SimdWidth w : {SimdWidth::scalar, SimdWidth::best}) {
      DemSystem s;
      set_uniform_law(s, test_laws::law(1000, 0, e, 0.5, mu_r));
      add_sphere_body(s, V3::Zero(), r0, rho, 0, V3::Zero(), V3(0, 0, w0));
      add_sphere_body(s, V3(r0 + r1 - delta, 0, 0), r1, rho, 0, V3::Zero(), V3(0, 0, w1));
      if (clumps) add_clump_body(s, paired_particle(), V3(0.02, 0, 0));
      s.dt = dt;
      SolverOptions opt;
      opt.simd = w;
      const Solver solver(std::move(s), opt);
      ASSERT_EQ(solver.features().clumps, clumps);
      ASSERT_EQ(solver.simd_width() == SimdWidth::scalar, w == SimdWidth::scalar);
      const std::string what =
          std::string(clumps ? "clumps, " : "spheres, ") + simd_width_name(solver.simd_width());
      const V3 F0 = solver.body_force()[0], F1 = solver.body_force()[1];
      const V3 T0 = solver.body_torque()[0], T1 = solver.body_torque()[1];
      EXPECT_NEAR(F0.x() / (-k1 * delta), 1.0, 1e-12) << what;
      EXPECT_NEAR(F0.y() / Fy, 1.0, 1e-12) << what;
      EXPECT_EQ(F1.x(), -F0.x()) << what;
      EXPECT_EQ(F1.y(), -F0.y()) << what;
      EXPECT_NEAR(T0.z() / (a0 * Fy - roll * a0), 1.0, 1e-12) << what;
      EXPECT_NEAR(T1.z() / (a1 * Fy - roll * a1), 1.0, 1e-12) << what;
    }
}

// The two-radii bed on the sphere path (sphere_pass.cpp's cap, the sphere kernels) and, with one
// far clump in the scene, on the clump path (rigid_pass.cpp's cap, the clump kernels' levers).
TEST(Polydisperse, TwoRadiiBedGivesTheScalarBitsOnEveryPath) {
  if (DEMKIT_NATIVE_BUILD != 0) GTEST_SKIP() << "defined on the portable build";
  for (const bool clumps : {false, true}) {
    DemSystem s;
    if (!two_radii_bed(s)) GTEST_SKIP() << "shared scene not found: " << DEMKIT_BED_CSV;
    if (clumps) add_clump_body(s, paired_particle(), V3(0.05, 0, 0.01));
    expect_every_path_agrees(s, 150, clumps ? "two-radii bed, clump path" : "two-radii bed");
  }
}

// Clumps of two unequal spheres (0.5 and 0.3 mm, 0.55 mm apart) with lone spheres of a third
// radius, thrown spinning onto a tilted floor inside a cylinder: the clump levers of unequal
// spheres, both rolling arms, the adhesive branch and the batched walls with clumps.
TEST(Polydisperse, UnequalClumpsGiveTheScalarBitsOnEveryPath) {
  if (DEMKIT_NATIVE_BUILD != 0) GTEST_SKIP() << "defined on the portable build";
  DemSystem s;
  set_uniform_law(s, sticky(0.02));
  s.gravity = V3(0, 0, -9.81);
  s.dt = 1e-6;
  const std::vector<V3> centres{V3(0, 0, 0), V3(0, 0, 0.55e-3)};
  const std::vector<double> radii{0.5e-3, 0.3e-3};
  const Clump lumpy = Clump::from_spheres(centres, radii, 1e4);
  std::uint64_t lcg = 4242;
  const auto u = [&] {  // uniform in [-1, 1)
    lcg = lcg * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(lcg >> 11) * 0x1p-52 - 1.0;
  };
  for (int layer = 0; layer < 4; ++layer)
    for (int a = -2; a <= 2; ++a)
      for (int b = -2; b <= 2; ++b) {
        const V3 x(a * 1.4e-3 + 5e-5 * u(), b * 1.4e-3 + 5e-5 * u(), 0.9e-3 + layer * 1.4e-3);
        const V3 v(0.05 * u(), 0.05 * u(), -0.1);
        const V3 w(30 * u(), 30 * u(), 30 * u());
        if ((a + b + layer) % 4 == 0) {
          add_sphere_body(s, x, 0.4e-3, 1e4, 0, v, w);
        } else {
          add_clump_body(
              s, lumpy, x,
              Eigen::Quaterniond(Eigen::AngleAxisd(3 * u(), V3(u(), u(), 1).normalized())), 0, v,
              w);
        }
      }
  add_linear_wall(s, WallGeometry::plane(V3::Zero(), V3(0.05, 0, 1)), linear_wall(), "floor");
  add_linear_wall(s, WallGeometry::cylinder_inside(V3::Zero(), V3(0, 0, 1), 4.2e-3), linear_wall(),
                  "side");
  expect_every_path_agrees(s, 1500, "unequal clumps");
}
