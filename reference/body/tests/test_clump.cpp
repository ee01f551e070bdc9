// Tests of union-of-spheres mass properties: closed forms, cross-checks of the two computation
// paths, invariances, and Monte Carlo with a 5-sigma statistical tolerance.
#include "reference/body/clump.hpp"

#include <gsl/gsl_integration.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace demkit::ref {
namespace {

constexpr double pi = std::numbers::pi;

double rel(double a, double b) {
  return std::abs(a - b) / std::max(std::abs(b), 1e-300);
}

double mat_rel(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-300);
}

MassProperties props(const std::vector<Eigen::Vector3d>& c, const std::vector<double>& r,
                     double rho = 1.0, MassMethod m = MassMethod::automatic) {
  return union_mass_properties(c, r, rho, m);
}

TEST(CapMoments, WholeBallAndHemisphere) {
  const double R = 1.7;
  const CapMoments whole = cap_moments(R, 2 * R);
  EXPECT_LT(rel(whole.volume, 4 * pi * R * R * R / 3), 1e-15);
  EXPECT_LT(std::abs(whole.first), 1e-14);
  EXPECT_LT(rel(whole.second_axial, 4 * pi * std::pow(R, 5) / 15), 1e-14);
  EXPECT_LT(rel(whole.second_transverse, 4 * pi * std::pow(R, 5) / 15), 1e-14);
  const CapMoments half = cap_moments(R, R);
  EXPECT_LT(rel(half.volume, 2 * pi * R * R * R / 3), 1e-15);
  EXPECT_LT(rel(half.first / half.volume, 3 * R / 8), 1e-15);  // hemisphere centroid
  EXPECT_LT(rel(half.second_axial, 2 * pi * std::pow(R, 5) / 15), 1e-14);
}

TEST(UnionMass, SingleSphere) {
  const double R = 0.4e-3, rho = 2500;
  for (MassMethod m : {MassMethod::pairwise_exact, MassMethod::surface_quadrature}) {
    const MassProperties p = props({Eigen::Vector3d(1e-3, -2e-3, 3e-3)}, {R}, rho, m);
    const double mass = rho * 4 * pi * R * R * R / 3;
    EXPECT_LT(rel(p.mass, mass), 1e-14) << to_string(m);
    EXPECT_LT((p.centre - Eigen::Vector3d(1e-3, -2e-3, 3e-3)).norm(), 1e-18);
    EXPECT_LT(mat_rel(p.inertia, 0.4 * mass * R * R * Eigen::Matrix3d::Identity()), 1e-13);
    EXPECT_TRUE(p.principal_axes.isIdentity(0.0));
  }
}

TEST(UnionMass, TwoTangentSpheres) {
  const double R = 1.0;
  const std::vector<Eigen::Vector3d> c = {Eigen::Vector3d(-R, 0, 0), Eigen::Vector3d(R, 0, 0)};
  const double ms = 4 * pi / 3;
  for (MassMethod m : {MassMethod::pairwise_exact, MassMethod::surface_quadrature}) {
    const MassProperties p = props(c, {R, R}, 1.0, m);
    EXPECT_LT(rel(p.volume, 2 * ms), 1e-14) << to_string(m);
    EXPECT_LT(p.centre.norm(), 1e-14);
    EXPECT_LT(rel(p.inertia(0, 0), 2 * 0.4 * ms), 1e-13);
    EXPECT_LT(rel(p.inertia(1, 1), 2 * (0.4 * ms + ms)), 1e-13);
    EXPECT_LT(rel(p.inertia(2, 2), 2 * (0.4 * ms + ms)), 1e-13);
    EXPECT_LT(std::abs(p.inertia(0, 1)) + std::abs(p.inertia(1, 2)), 1e-13);
  }
}

TEST(UnionMass, CoincidentAndNestedSpheres) {
  const Eigen::Vector3d x(0.3, 0.2, 0.1);
  const MassProperties a = props({x, x, x}, {1.0, 1.0, 1.0});
  EXPECT_EQ(a.spheres_used, 1);
  EXPECT_LT(rel(a.volume, 4 * pi / 3), 1e-15);
  EXPECT_LT(mat_rel(a.inertia, 0.4 * (4 * pi / 3) * Eigen::Matrix3d::Identity()), 1e-14);
  // Small sphere inside a big one (touching its boundary from inside) adds nothing.
  const MassProperties b = props({x, x + Eigen::Vector3d(0.5, 0, 0)}, {1.0, 0.5});
  EXPECT_EQ(b.spheres_used, 1);
  EXPECT_LT(rel(b.volume, 4 * pi / 3), 1e-15);
  EXPECT_LT((b.centre - x).norm(), 1e-15);
}

TEST(UnionMass, PairedParticleClosedForm) {
  // SPEC §5 particle: rational multiples of π R^5 derived in clump.cpp.
  const double R = 0.5e-3, rho = 1e4;
  const PairedParticleClosedForm f = paired_particle_closed_form(1e-3, 0.5e-3, rho);
  EXPECT_LT(rel(f.volume, 9 * pi * R * R * R / 4), 1e-15);
  EXPECT_LT(rel(f.axial_moment, rho * pi * std::pow(R, 5) * 153.0 / 160.0), 1e-14);
  EXPECT_LT(rel(f.transverse_moment, rho * pi * std::pow(R, 5) * 531.0 / 320.0), 1e-14);
  EXPECT_NEAR(f.mass, 8.8357e-6, 1e-10);

  // Limits: coincident (one sphere) and tangent (two spheres).
  const PairedParticleClosedForm one = paired_particle_closed_form(2.0, 0.0, 1.0);
  EXPECT_LT(rel(one.volume, 4 * pi / 3), 1e-15);
  EXPECT_LT(rel(one.axial_moment, 0.4 * 4 * pi / 3), 1e-14);
  EXPECT_LT(rel(one.transverse_moment, 0.4 * 4 * pi / 3), 1e-14);
  const PairedParticleClosedForm two = paired_particle_closed_form(2.0, 2.0, 1.0);
  EXPECT_LT(rel(two.volume, 8 * pi / 3), 1e-15);
  EXPECT_LT(rel(two.transverse_moment, 2 * 1.4 * 4 * pi / 3), 1e-14);

  // Both general paths against the closed form over the whole range of centre distances.
  for (double dist : {0.0, 0.1, 0.25, 0.5, 0.75, 0.9, 0.999, 1.0}) {
    const PairedParticleClosedForm g = paired_particle_closed_form(1e-3, dist * 1e-3, rho);
    const std::vector<Eigen::Vector3d> c = {Eigen::Vector3d(0, 0, -0.5e-3 * dist),
                                            Eigen::Vector3d(0, 0, 0.5e-3 * dist)};
    for (MassMethod m : {MassMethod::pairwise_exact, MassMethod::surface_quadrature}) {
      const MassProperties p = props(c, {R, R}, rho, m);
      EXPECT_LT(rel(p.mass, g.mass), 1e-13) << dist << " " << to_string(m);
      EXPECT_LT(rel(p.inertia(2, 2), g.axial_moment), 1e-12) << dist << " " << to_string(m);
      EXPECT_LT(rel(p.inertia(0, 0), g.transverse_moment), 1e-12) << dist << " " << to_string(m);
      EXPECT_LT(p.centre.norm(), 1e-17);
    }
  }
}

TEST(Clump, PairedParticlePrincipalFrame) {
  const Clump c = paired_particle();
  const PairedParticleClosedForm f = paired_particle_closed_form(1e-3, 0.5e-3, 1e4);
  EXPECT_EQ(c.method, MassMethod::pairwise_exact);
  EXPECT_LT(rel(c.mass, f.mass), 1e-14);
  EXPECT_LT(rel(c.principal_moments(0), f.axial_moment), 1e-13);
  EXPECT_LT(rel(c.principal_moments(1), f.transverse_moment), 1e-13);
  EXPECT_LT(rel(c.principal_moments(2), f.transverse_moment), 1e-13);
  // Long axis = body x; the centres sit at (∓0.25 mm, 0, 0).
  EXPECT_LT((c.offsets[0] - Eigen::Vector3d(-0.25e-3, 0, 0)).norm(), 1e-18);
  EXPECT_LT((c.offsets[1] - Eigen::Vector3d(0.25e-3, 0, 0)).norm(), 1e-18);
  EXPECT_LT(std::abs(c.bounding_radius() - 0.75e-3), 1e-18);
  // body -> input maps body x onto input z.
  EXPECT_LT((c.body_to_input * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
}

TEST(Clump, BodyFrameIsPrincipalAndCentred) {
  const std::vector<Eigen::Vector3d> x = {Eigen::Vector3d(0.1, 0.2, -0.3),
                                          Eigen::Vector3d(0.9, 0.4, 0.0),
                                          Eigen::Vector3d(0.3, 1.1, 0.5)};
  const std::vector<double> r = {0.5, 0.7, 0.45};
  const Clump c = Clump::from_spheres(x, r, 3.0);
  EXPECT_LT(c.principal_moments(0), c.principal_moments(1));
  EXPECT_LT(c.principal_moments(1), c.principal_moments(2));
  const MassProperties b = union_mass_properties(c.offsets, c.radii, 3.0);
  EXPECT_LT(b.centre.norm(), 1e-14);
  const Eigen::Matrix3d D = c.principal_moments.asDiagonal();
  EXPECT_LT(mat_rel(b.inertia, D), 1e-13);
  for (std::size_t k = 0; k < x.size(); ++k)
    EXPECT_LT((c.centre_in_input + c.body_to_input * c.offsets[k] - x[k]).norm(), 1e-14);
  EXPECT_LT(std::abs(c.body_to_input.norm() - 1.0), 1e-15);
  EXPECT_GT(c.body_to_input.toRotationMatrix().determinant(), 0.0);
}

TEST(TripleOverlap, Detection) {
  auto tri = [](double side) {
    const double h = side * std::sqrt(3.0) / 2;
    return std::vector<Eigen::Vector3d>{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(side, 0, 0),
                                        Eigen::Vector3d(side / 2, h, 0)};
  };
  const std::vector<double> r = {1, 1, 1};
  // Equal radii: the common point nearest to all is the circumcentre (circumradius side/√3).
  EXPECT_TRUE(has_triple_overlap(tri(1.7), r));   // 0.981 < 1
  EXPECT_FALSE(has_triple_overlap(tri(1.9), r));  // pairwise lenses only (1.097 > 1)
  // Chain: 1-2 and 2-3 overlap, 1-3 do not.
  EXPECT_FALSE(has_triple_overlap(std::vector<Eigen::Vector3d>{Eigen::Vector3d(0, 0, 0),
                                                               Eigen::Vector3d(1.5, 0, 0),
                                                               Eigen::Vector3d(3, 0, 0)},
                                  r));
  // Collinear, all overlapping at the middle.
  EXPECT_TRUE(has_triple_overlap(std::vector<Eigen::Vector3d>{Eigen::Vector3d(0, 0, 0),
                                                              Eigen::Vector3d(0.5, 0, 0),
                                                              Eigen::Vector3d(1, 0, 0)},
                                 r));
  // Obtuse triangle: the minimiser lies on an edge, not at the circumcentre.
  EXPECT_TRUE(has_triple_overlap(std::vector<Eigen::Vector3d>{Eigen::Vector3d(0, 0, 0),
                                                              Eigen::Vector3d(1.9, 0, 0),
                                                              Eigen::Vector3d(0.95, 0.3, 0)},
                                 r));
  const MassProperties p = props(tri(1.7), r);
  EXPECT_EQ(p.method, MassMethod::surface_quadrature);
  EXPECT_THROW(props(tri(1.7), r, 1.0, MassMethod::pairwise_exact), std::invalid_argument);
  EXPECT_EQ(props(tri(1.9), r).method, MassMethod::pairwise_exact);
}

TEST(UnionMass, InvalidInput) {
  const std::vector<Eigen::Vector3d> c = {Eigen::Vector3d::Zero()};
  EXPECT_THROW(props({}, {}), std::invalid_argument);
  EXPECT_THROW(props(c, {0.0}), std::invalid_argument);
  EXPECT_THROW(props(c, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(props(c, {1.0}, -1.0), std::invalid_argument);
}

// Three unit spheres on an equilateral triangle of side s (plane z = 0): an independent volume
// and ∫ z² dV by slicing. The slice at height z is the union of three discs of radius
// ρ = √(1 - z²); its area by inclusion–exclusion is 3πρ² - 3·lens + triple, with
//   lens   = 2ρ² acos(s/2ρ) - (s/2)√(4ρ² - s²)                               (ρ >= s/2)
//   triple = (3√3/4) g² + 3 (ρ²/2)(θ - sin θ), g = √(ρ² - s²/4) - s/(2√3),   (ρ >= s/√3)
//            θ = 2 asin(√3 g / 2ρ)
// (the triple region is the equilateral triangle of the three inner lens tips, at distance g from
// the centroid, plus three circular segments). GSL QAGS integrates A(z) and z² A(z) over z.
struct SliceParams {
  double s;
  int power;
};

double slice_area(double z, void* vp) {
  const auto* sp = static_cast<const SliceParams*>(vp);
  const double s = sp->s, rho2 = std::max(0.0, 1.0 - z * z), rho = std::sqrt(rho2);
  double A = 3 * pi * rho2;
  if (rho > s / 2) {
    A -= 3 * (2 * rho2 * std::acos(s / (2 * rho)) - 0.5 * s * std::sqrt(4 * rho2 - s * s));
  }
  if (rho > s / std::sqrt(3.0)) {
    const double g = std::sqrt(rho2 - s * s / 4) - s / (2 * std::sqrt(3.0));
    const double th = 2 * std::asin(std::sqrt(3.0) * g / (2 * rho));
    A += 3 * std::sqrt(3.0) / 4 * g * g + 1.5 * rho2 * (th - std::sin(th));
  }
  return A * std::pow(z, sp->power);
}

double slice_integral(double s, int power) {
  SliceParams sp{s, power};
  gsl_function F{&slice_area, &sp};
  gsl_integration_workspace* w = gsl_integration_workspace_alloc(1000);
  // Break points where the slice topology changes: ρ = s/2 and ρ = s/√3.
  std::vector<double> pts = {-1.0};
  const double z3 = std::sqrt(std::max(0.0, 1 - s * s / 3)), z2 = std::sqrt(1 - s * s / 4);
  pts.insert(pts.end(), {-z2, -z3, 0.0, z3, z2, 1.0});
  double total = 0.0;
  for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
    double res = 0.0, err = 0.0;
    gsl_integration_qags(&F, pts[k], pts[k + 1], 1e-15, 1e-13, 1000, w, &res, &err);
    total += res;
  }
  gsl_integration_workspace_free(w);
  return total;
}

TEST(UnionMass, ThreeSpheresAgainstSlicing) {
  for (double s : {1.0, 1.3, 1.6}) {
    const double h = s * std::sqrt(3.0) / 2;
    const std::vector<Eigen::Vector3d> c = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(s, 0, 0),
                                            Eigen::Vector3d(s / 2, h, 0)};
    const MassProperties p = props(c, {1, 1, 1});
    ASSERT_EQ(p.method, MassMethod::surface_quadrature);
    const double V = slice_integral(s, 0), Szz = slice_integral(s, 2);
    // I_xx + I_yy - I_zz = 2 ∫ z² dV (ρ = 1).
    const double Szz_q = 0.5 * (p.inertia(0, 0) + p.inertia(1, 1) - p.inertia(2, 2));
    EXPECT_LT(rel(p.volume, V), 1e-12) << "side " << s;
    EXPECT_LT(rel(Szz_q, Szz), 1e-12) << "side " << s;
    std::printf("three spheres, side %.1f: V quadrature %.15f slicing %.15f (rel %.1e)\n", s,
                p.volume, V, rel(p.volume, V));
  }
}

// Random clump generator: n spheres, radii in [0.4, 1], each centre within reach of a previous
// one so that the union is connected.
struct RandomClump {
  std::vector<Eigen::Vector3d> c;
  std::vector<double> r;
};

RandomClump random_clump(std::mt19937_64& g, int n, double spread) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  RandomClump k;
  for (int i = 0; i < n; ++i) {
    const double ri = 0.4 + 0.6 * U(g);
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    if (i > 0) {
      const std::size_t j = static_cast<std::size_t>(U(g) * i);
      Eigen::Vector3d dir(U(g) - 0.5, U(g) - 0.5, U(g) - 0.5);
      dir.normalize();
      x = k.c[j] + dir * (spread * (k.r[j] + ri) * (0.3 + 0.7 * U(g)));
    }
    k.c.push_back(x);
    k.r.push_back(ri);
  }
  return k;
}

TEST(UnionMass, PairwiseAndQuadratureAgree) {
  // Clumps without triple overlaps: the exact inclusion–exclusion and the surface quadrature are
  // unrelated computations; they must agree to round-off.
  std::mt19937_64 g(12345);
  int tested = 0;
  double worst = 0.0;
  while (tested < 25) {
    const RandomClump k = random_clump(g, 2 + tested % 4, 0.95);
    if (has_triple_overlap(k.c, k.r)) continue;
    const MassProperties a = props(k.c, k.r, 1.0, MassMethod::pairwise_exact);
    const MassProperties b = props(k.c, k.r, 1.0, MassMethod::surface_quadrature);
    const double e = std::max({rel(b.volume, a.volume), (b.centre - a.centre).norm() / a.volume,
                               mat_rel(b.inertia, a.inertia)});
    worst = std::max(worst, e);
    EXPECT_LT(e, 1e-12) << "clump " << tested;
    ++tested;
  }
  std::printf("pairwise vs quadrature, 25 clumps: worst relative difference %.2e\n", worst);
}

TEST(UnionMass, QuadratureInvariantUnderRigidMotionAndOrder) {
  // Triple/quadruple overlaps: a rotated, translated and permuted copy sees different polar axes
  // and break points, so agreement tests the quadrature itself (not only its formula).
  std::mt19937_64 g(777);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int tested = 0;
  while (tested < 10) {
    RandomClump k = random_clump(g, 3 + tested % 2, 0.6);
    if (!has_triple_overlap(k.c, k.r)) continue;
    const MassProperties a = props(k.c, k.r);
    ASSERT_EQ(a.method, MassMethod::surface_quadrature);
    const Eigen::Quaterniond q = Eigen::Quaterniond(U(g), U(g), U(g), U(g)).normalized();
    const Eigen::Vector3d t(U(g), U(g), U(g));
    RandomClump m;
    for (std::size_t i = k.c.size(); i-- > 0;) {
      m.c.push_back(q * k.c[i] + t);
      m.r.push_back(k.r[i]);
    }
    const MassProperties b = props(m.c, m.r);
    const Eigen::Matrix3d R = q.toRotationMatrix();
    EXPECT_LT(rel(b.volume, a.volume), 1e-12);
    EXPECT_LT((b.centre - (q * a.centre + t)).norm(), 1e-12);
    EXPECT_LT(mat_rel(b.inertia, R * a.inertia * R.transpose()), 1e-12);
    EXPECT_LT(a.relative_error_estimate, 1e-12);
    ++tested;
  }
}

// Monte Carlo: uniform points in the bounding box of the union. Each moment ∫ f dV is estimated
// by V_box·mean(f·1_U) with standard error V_box·sd(f·1_U)/√N; every one of the 10 independent
// moments (volume, first moment about the computed centre, second moments about it) must lie
// within 5 standard errors. With 10 clumps × 10 moments the chance of a false failure of a
// correct implementation is ~6e-5 (and the seed is fixed, so the test is deterministic).
TEST(UnionMass, MonteCarloFiveSigma) {
  std::mt19937_64 g(2024);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  constexpr int N = 1'000'000;
  int with_triples = 0;
  double worst_z = 0.0, worst_rel_volume = 0.0;
  for (int clump = 0; clump < 10; ++clump) {
    const int n = 2 + clump % 3;
    const RandomClump k = random_clump(g, n, clump < 5 ? 0.6 : 0.9);
    const MassProperties p = props(k.c, k.r, 1.0);
    if (p.method == MassMethod::surface_quadrature) ++with_triples;
    Eigen::Vector3d lo = k.c[0], hi = k.c[0];
    for (std::size_t i = 0; i < k.c.size(); ++i) {
      lo = lo.cwiseMin(k.c[i] - Eigen::Vector3d::Constant(k.r[i]));
      hi = hi.cwiseMax(k.c[i] + Eigen::Vector3d::Constant(k.r[i]));
    }
    const Eigen::Vector3d ext = hi - lo;
    const double vbox = ext.prod();
    // f: 1, x, y, z, xx, xy, xz, yy, yz, zz about the computed centre.
    std::array<double, 10> s1{}, s2{};
    for (int it = 0; it < N; ++it) {
      const Eigen::Vector3d x = lo + Eigen::Vector3d(U(g), U(g), U(g)).cwiseProduct(ext);
      bool in = false;
      for (std::size_t i = 0; i < k.c.size() && !in; ++i)
        in = (x - k.c[i]).squaredNorm() < k.r[i] * k.r[i];
      if (!in) continue;
      const Eigen::Vector3d d = x - p.centre;
      const std::array<double, 10> f = {1.0,           d.x(),         d.y(),         d.z(),
                                        d.x() * d.x(), d.x() * d.y(), d.x() * d.z(), d.y() * d.y(),
                                        d.y() * d.z(), d.z() * d.z()};
      for (int q = 0; q < 10; ++q) {
        s1[q] += f[q];
        s2[q] += f[q] * f[q];
      }
    }
    // Exact values from the computed properties: S0 = tr(J)/(2ρ) I - J/ρ (ρ = 1).
    const Eigen::Matrix3d S0 = 0.5 * p.inertia.trace() * Eigen::Matrix3d::Identity() - p.inertia;
    const std::array<double, 10> exact = {p.volume, 0.0,      0.0,      0.0,      S0(0, 0),
                                          S0(0, 1), S0(0, 2), S0(1, 1), S0(1, 2), S0(2, 2)};
    for (int q = 0; q < 10; ++q) {
      const double mean = s1[q] / N, var = s2[q] / N - mean * mean;
      const double est = vbox * mean, se = vbox * std::sqrt(var / N);
      const double z = std::abs(est - exact[q]) / se;
      worst_z = std::max(worst_z, z);
      EXPECT_LT(z, 5.0) << "clump " << clump << " moment " << q << " est " << est << " exact "
                        << exact[q] << " se " << se;
      if (q == 0) worst_rel_volume = std::max(worst_rel_volume, rel(est, exact[q]));
    }
  }
  EXPECT_GE(with_triples, 3);  // the sample must exercise the quadrature path
  RecordProperty("worst_z", std::to_string(worst_z));
  RecordProperty("worst_rel_volume", std::to_string(worst_rel_volume));
  std::printf("Monte Carlo: %d/10 clumps with triple overlaps, worst |z| = %.2f, worst relative "
              "volume error = %.2e (N = %d)\n",
              with_triples, worst_z, worst_rel_volume, N);
}

}  // namespace
}  // namespace demkit::ref
