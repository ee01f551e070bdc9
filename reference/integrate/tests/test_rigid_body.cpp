// Tests of the velocity Verlet / NO_SQUISH integrator.
#include "reference/integrate/rigid_body.hpp"

#include <gsl/gsl_sf_ellint.h>
#include <gsl/gsl_sf_elljac.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace demkit::ref {
namespace {

// Asymmetric three-sphere clump (L shape, SPEC-sized spheres): I1 < I2 < I3, all distinct.
Clump asymmetric_clump() {
  const std::vector<Eigen::Vector3d> x = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.8e-3, 0, 0),
                                          Eigen::Vector3d(0, 0.5e-3, 0.1e-3)};
  const std::vector<double> r = {0.5e-3, 0.5e-3, 0.4e-3};
  return Clump::from_spheres(x, r, 1e4);
}

const Eigen::Quaterniond q_start =
    Eigen::Quaterniond(0.3, -0.5, 0.7, 0.2).normalized();  // an arbitrary initial orientation

struct FreeRunResult {
  double max_norm_error = 0;    // max | |q| - 1 |
  double max_energy_error = 0;  // max |E - E0| / E0
  double max_L_error = 0;       // max |L_w - L_w0| / |L_w0|
  double omega_error = 0;       // |ω_b(T) - ω_exact(T)| / |ω(0)| at the end
  double rotations = 0;         // turns of the body (∫|ω| dt / 2π)
  long steps = 0;
};

// Torque-free asymmetric top. Exact solution (Landau & Lifshitz §37) for I1 < I2 < I3,
// M² > 2 E I2, ω2(0) = 0, ω1(0), ω3(0) > 0:
//   ω1 = ω1(0) cn τ,  ω2 = A2 sn τ,  ω3 = ω3(0) dn τ,  τ = λ t,
//   A2 = √((2E I3 - M²)/(I2 (I3 - I2))),  λ = √((I3 - I2)(M² - 2E I1)/(I1 I2 I3)),
//   m = k² = (I2 - I1)(2E I3 - M²) / ((I3 - I2)(M² - 2E I1)),  period of ω: 4 K(k)/λ.
FreeRunResult free_run(const Clump& c, double periods, int steps_per_period, bool print) {
  const Eigen::Vector3d I = c.principal_moments;
  const double w1 = 150.0;  // rad/s
  // ω3 so that M² - 2E I2 = 1.5 · I1 (I2 - I1) ω1² (> 0).
  const double w3 = std::sqrt(2.5 * I.x() * (I.y() - I.x()) * w1 * w1 / (I.z() * (I.z() - I.y())));
  const Eigen::Vector3d wb0(w1, 0.0, w3);
  const double E2 = I.dot(wb0.cwiseAbs2());             // 2E
  const double M2 = I.cwiseProduct(wb0).squaredNorm();  // M²
  const double lam = std::sqrt((I.z() - I.y()) * (M2 - E2 * I.x()) / (I.x() * I.y() * I.z()));
  const double m = (I.y() - I.x()) * (E2 * I.z() - M2) / ((I.z() - I.y()) * (M2 - E2 * I.x()));
  const double A2 = std::sqrt((E2 * I.z() - M2) / (I.y() * (I.z() - I.y())));
  const double K = gsl_sf_ellint_Kcomp(std::sqrt(m), GSL_PREC_DOUBLE);
  const double period = 4.0 * K / lam;
  const double dt = period / steps_per_period;
  const long n = std::lround(periods * steps_per_period);

  BodyArrays b;
  add_body(b, c, Eigen::Vector3d::Zero(), q_start * c.input_to_body(), Eigen::Vector3d::Zero(),
           q_start * wb0);
  const std::vector<Eigen::Vector3d> zero(1, Eigen::Vector3d::Zero());
  const double E0 = kinetic_energy(b, RotationMode::rigid);
  const Eigen::Vector3d L0 = angular_momentum_world(b, 0, RotationMode::rigid);
  FreeRunResult r;
  r.steps = n;
  for (long k = 0; k < n; ++k) {
    verlet_first_half(b, zero, zero, dt, RotationMode::rigid);
    verlet_second_half(b, zero, zero, dt, RotationMode::rigid);
    r.max_norm_error = std::max(r.max_norm_error, std::abs(b.orientation[0].norm() - 1.0));
    r.max_energy_error =
        std::max(r.max_energy_error, std::abs(kinetic_energy(b, RotationMode::rigid) - E0) / E0);
    r.max_L_error = std::max(
        r.max_L_error, (angular_momentum_world(b, 0, RotationMode::rigid) - L0).norm() / L0.norm());
    r.rotations += b.omega[0].norm() * dt / (2 * std::numbers::pi);
  }
  double sn = 0, cn = 0, dn = 0;
  gsl_sf_elljac_e(lam * dt * static_cast<double>(n), m, &sn, &cn, &dn);
  const Eigen::Vector3d exact(w1 * cn, A2 * sn, w3 * dn);
  const Eigen::Vector3d wb = b.inv_inertia[0].cwiseProduct(b.angular_momentum_body[0]);
  r.omega_error = (wb - exact).norm() / wb0.norm();
  if (print) {
    std::printf("free asymmetric top: I = (%.4e, %.4e, %.4e), k^2 = %.3f, %.0f periods of omega, "
                "%.0f body turns, %d steps/period: max||q|-1| = %.1e, max|dE|/E = %.3e, "
                "max|dL|/|L| = %.1e, |omega err| = %.3e\n",
                I.x(), I.y(), I.z(), m, periods, r.rotations, steps_per_period, r.max_norm_error,
                r.max_energy_error, r.max_L_error, r.omega_error);
  }
  return r;
}

TEST(NoSquish, TorqueFreeAsymmetricBody) {
  const Clump c = asymmetric_clump();
  const Eigen::Vector3d I = c.principal_moments;
  ASSERT_GT(I.y() / I.x(), 1.05);
  ASSERT_GT(I.z() / I.y(), 1.05);
  // 100 periods of the body-frame spin (> 100 turns of the body) at two time steps.
  const FreeRunResult a = free_run(c, 100, 1000, true);
  const FreeRunResult h = free_run(c, 100, 2000, true);
  EXPECT_GT(a.rotations, 100);
  for (const FreeRunResult* r : {&a, &h}) {
    EXPECT_LT(r->max_norm_error, 1e-12);  // |q| = 1 to round-off, no renormalisation
    EXPECT_LT(r->max_L_error, 1e-12);     // world angular momentum: exact flow pieces
  }
  // Energy: bounded second-order error (symplectic, no drift): measured max |ΔE|/E = 1.71e-5
  // at 1000 steps per period of ω and 4.28e-6 at 2000 (ratio 4.00, order 2.00). Bounds:
  EXPECT_LT(a.max_energy_error, 2.5e-5);
  EXPECT_LT(h.max_energy_error, 6e-6);
  const double energy_order = std::log2(a.max_energy_error / h.max_energy_error);
  EXPECT_NEAR(energy_order, 2.0, 0.15);
  // Trajectory: the body-frame spin after 100 periods against the Jacobi solution, order 2
  // (measured |Δω|/|ω| = 2.87e-2 and 7.17e-3).
  const double omega_order = std::log2(a.omega_error / h.omega_error);
  EXPECT_NEAR(omega_order, 2.0, 0.15);
  EXPECT_LT(h.omega_error, 0.05);
  std::printf("orders: energy %.3f, omega %.3f\n", energy_order, omega_order);

  // Energy does not drift: the error over the second half of a long run is no larger than over
  // the first half (bounded oscillation), checked on a run 10 x as long.
  const FreeRunResult shortrun = free_run(c, 100, 100, false);
  const FreeRunResult longrun = free_run(c, 1000, 100, false);
  EXPECT_LT(longrun.max_energy_error, 1.1 * shortrun.max_energy_error);
  EXPECT_LT(longrun.max_norm_error, 1e-12);
  EXPECT_LT(longrun.max_L_error, 1e-12);
}

// Constant world torque along a principal axis of a body at rest: ω = τ t / I_k about a fixed
// axis and the angle τ t² / (2 I_k). Velocity Verlet integrates this exactly (kicks sum to τ t;
// the midpoint angular velocities sum to the exact angle), so the tolerance is round-off.
TEST(NoSquish, ConstantTorqueSpinUpAlongPrincipalAxes) {
  const Clump c = asymmetric_clump();
  const Eigen::Quaterniond q0 = q_start;  // body orientation after add_body below
  for (int k = 0; k < 3; ++k) {
    BodyArrays b;
    add_body(b, c, Eigen::Vector3d(1, 2, 3), q_start * c.input_to_body());
    const Eigen::Vector3d axis = q0 * Eigen::Vector3d::Unit(k);
    const double tau = 2e-9, Ik = c.principal_moments(k);
    const std::vector<Eigen::Vector3d> F = {Eigen::Vector3d(1e-6, -2e-6, 0.5e-6)};
    const std::vector<Eigen::Vector3d> T = {tau * axis};
    const double dt = 1e-5;
    const int n = 20000;
    for (int s = 0; s < n; ++s) {
      verlet_first_half(b, F, T, dt, RotationMode::rigid);
      verlet_second_half(b, F, T, dt, RotationMode::rigid);
    }
    const double t = n * dt;
    const double angle = tau * t * t / (2 * Ik);
    EXPECT_GT(angle, 10.0);  // several turns
    // Spin about the intermediate axis (k = 1) is unstable: round-off off-axis components grow
    // exponentially (measured 2.5e-12 here, against ~1e-15 for k = 0, 2).
    const double tol = k == 1 ? 1e-10 : 1e-12;
    EXPECT_LT((b.omega[0] - tau * t / Ik * axis).norm() / (tau * t / Ik), tol) << "axis " << k;
    const Eigen::Quaterniond qe =
        q0 * Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(k)));
    EXPECT_LT(qe.angularDistance(b.orientation[0]), (k == 1 ? 1e-9 : 1e-11) * angle)
        << "axis " << k;
    EXPECT_LT(std::abs(b.orientation[0].norm() - 1.0), 1e-13);
    // Translation under constant force: exact parabola.
    const Eigen::Vector3d xe = Eigen::Vector3d(1, 2, 3) + F[0] * t * t / (2 * c.mass);
    EXPECT_LT((b.position[0] - xe).norm(), 1e-12 * xe.norm());
  }
}

// Free spin about a principal axis is a fixed-axis rotation that NO_SQUISH reproduces exactly
// for any step (the other sub-rotations have zero angle). Step angles 0.004, 0.1 and 1.0 rad go
// through all three branches of the internal sin/versine evaluation (|θ/2| <= 0.01, <= 0.25,
// libm).
TEST(NoSquish, FreeSpinAboutPrincipalAxisAnyStepSize) {
  const Clump c = asymmetric_clump();
  for (int k = 0; k < 3; ++k) {
    for (double step_angle : {0.004, 0.1, 1.0}) {
      BodyArrays b;
      const double w = 100.0, dt = step_angle / w;
      add_body(b, c, Eigen::Vector3d::Zero(), q_start * c.input_to_body(), Eigen::Vector3d::Zero(),
               q_start * (w * Eigen::Vector3d::Unit(k)));
      const std::vector<Eigen::Vector3d> z(1, Eigen::Vector3d::Zero());
      const int n = 40;
      for (int s = 0; s < n; ++s)
        leapfrog_step(b, z, z, dt, RotationMode::rigid);
      const double angle = std::fmod(n * step_angle, 2 * std::numbers::pi);
      const Eigen::Quaterniond qe =
          q_start * Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(k)));
      // Spin about the intermediate axis is unstable: round-off grows like exp(0.34 ω t).
      const double tol = k == 1 ? 1e-8 : 1e-13;
      EXPECT_LT(qe.angularDistance(b.orientation[0]), tol) << k << " " << step_angle;
      EXPECT_LT((b.omega[0] - q_start * (w * Eigen::Vector3d::Unit(k))).norm(), tol * w);
      EXPECT_LT(std::abs(b.orientation[0].norm() - 1.0), 1e-15);
    }
  }
}

// Spheres: a torque in any direction. isotropic mode is exact; rigid mode on the same sphere
// keeps L_world = τ t exactly but its orientation (an uneven splitting of a rotation about a
// moving body axis) is second order — measured at two time steps.
TEST(NoSquish, SphereSpinUpAnyDirection) {
  const Clump s = Clump::sphere(0.5e-3, 1e4);
  const double I = s.principal_moments.x();
  const Eigen::Vector3d tau = Eigen::Vector3d(1, -2, 0.7) * 1e-9;
  const std::vector<Eigen::Vector3d> F = {Eigen::Vector3d::Zero()};
  const std::vector<Eigen::Vector3d> T = {tau};
  const double t_end = 0.2;
  double err_prev = 0.0;
  for (int n : {10000, 20000}) {
    const double dt = t_end / n;
    BodyArrays iso, rig;
    add_body(iso, s, Eigen::Vector3d::Zero());
    add_body(rig, s, Eigen::Vector3d::Zero(), q_start);
    for (int k = 0; k < n; ++k) {
      verlet_first_half(iso, F, T, dt, RotationMode::isotropic);
      verlet_second_half(iso, F, T, dt, RotationMode::isotropic);
      verlet_first_half(rig, F, T, dt, RotationMode::rigid);
      verlet_second_half(rig, F, T, dt, RotationMode::rigid);
    }
    const Eigen::Vector3d w_exact = tau * t_end / I;
    EXPECT_LT((iso.omega[0] - w_exact).norm(), 1e-12 * w_exact.norm());
    EXPECT_LT((rig.omega[0] - w_exact).norm(), 1e-11 * w_exact.norm());
    const double angle = tau.norm() * t_end * t_end / (2 * I);
    const Eigen::Quaterniond qe =
        Eigen::Quaterniond(Eigen::AngleAxisd(angle, tau.normalized())) * q_start;
    const double err = qe.angularDistance(rig.orientation[0]);
    std::printf("sphere spin-up, rigid mode, %d steps: %.1f rad turned, orientation error %.3e\n",
                n, angle, err);
    EXPECT_LT(err, 1e-4 * angle);
    if (err_prev > 0.0) {
      EXPECT_NEAR(std::log2(err_prev / err), 2.0, 0.2);
    }
    err_prev = err;
  }
}

TEST(Verlet, HarmonicOscillatorSecondOrderAndLeapfrogEquivalence) {
  // m x'' = -k x, x(0) = 1, v(0) = 0; exact x = cos(ω t).
  const double m = 2.0, k = 8.0, w = std::sqrt(k / m), t_end = 10.0;
  double err_prev = 0.0;
  for (int n : {1000, 2000}) {
    const double dt = t_end / n;
    BodyArrays vv, lf;
    vv.add(m, Eigen::Vector3d::Ones(), Eigen::Vector3d(1, 0, 0), Eigen::Quaterniond::Identity());
    lf.add(m, Eigen::Vector3d::Ones(), Eigen::Vector3d(1, 0, 0), Eigen::Quaterniond::Identity());
    std::vector<Eigen::Vector3d> F(1), G(1);
    F[0] = -k * vv.position[0];
    G[0] = -k * lf.position[0];
    verlet_first_half(lf, G, {}, dt, RotationMode::none);  // leapfrog starts with a half kick
    for (int s = 0; s < n; ++s) {
      verlet_first_half(vv, F, {}, dt, RotationMode::none);
      F[0] = -k * vv.position[0];
      verlet_second_half(vv, F, {}, dt, RotationMode::none);
      if (s + 1 < n) {
        G[0] = -k * lf.position[0];
        leapfrog_step(lf, G, {}, dt, RotationMode::none);
      }
    }
    G[0] = -k * lf.position[0];
    verlet_second_half(lf, G, {}, dt, RotationMode::none);
    EXPECT_LT((vv.position[0] - lf.position[0]).norm(), 1e-13);
    EXPECT_LT((vv.velocity[0] - lf.velocity[0]).norm(), 1e-13);
    const double err = std::abs(vv.position[0].x() - std::cos(w * t_end));
    if (err_prev > 0.0) {
      EXPECT_NEAR(std::log2(err_prev / err), 2.0, 0.05);
    }
    err_prev = err;
  }
}

TEST(Bodies, SphereWorldPositionsAndImmovable) {
  const Clump c = paired_particle();
  BodyArrays b;
  const Eigen::Quaterniond q =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 1, 0).normalized()));
  add_body(b, c, Eigen::Vector3d(1e-3, 2e-3, 3e-3), q);
  b.add(std::numeric_limits<double>::infinity(), Eigen::Vector3d::Ones(), Eigen::Vector3d::Zero(),
        Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, -1e-3));
  const std::vector<std::uint32_t> body = {0, 0};
  std::vector<Eigen::Vector3d> out(2);
  sphere_world_positions(b, body, c.offsets, out, RotationMode::rigid);
  // The input-frame centres were (0, 0, ∓0.25 mm); in the world they are rotated by q.
  EXPECT_LT(
      (out[0] - (Eigen::Vector3d(1e-3, 2e-3, 3e-3) + q * Eigen::Vector3d(0, 0, -0.25e-3))).norm(),
      1e-18);
  EXPECT_LT(
      (out[1] - (Eigen::Vector3d(1e-3, 2e-3, 3e-3) + q * Eigen::Vector3d(0, 0, 0.25e-3))).norm(),
      1e-18);
  // Immovable body: forces do nothing, velocity is kept.
  const std::vector<Eigen::Vector3d> F = {Eigen::Vector3d::Zero(), Eigen::Vector3d(5, 5, 5)};
  const std::vector<Eigen::Vector3d> T = {Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 1, 1)};
  for (int s = 0; s < 10; ++s)
    leapfrog_step(b, F, T, 1e-3, RotationMode::rigid);
  EXPECT_LT((b.position[1] - Eigen::Vector3d(0, 0, -1e-5)).norm(), 1e-18);
  EXPECT_EQ(b.velocity[1], Eigen::Vector3d(0, 0, -1e-3));
  EXPECT_EQ(b.omega[1], Eigen::Vector3d::Zero());
  EXPECT_DOUBLE_EQ(kinetic_energy(b, RotationMode::rigid), 0.0);  // immovable bodies excluded
}

TEST(Bodies, StepCost) {
  // Not a pass/fail speed test: prints the per-body cost of one rigid and one isotropic step.
  const Clump c = paired_particle();
  const std::size_t n = 2200;
  BodyArrays b;
  b.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    add_body(b, c, Eigen::Vector3d(1e-3 * static_cast<double>(i), 0, 0), q_start,
             Eigen::Vector3d::Zero(), Eigen::Vector3d(10, -20, 30));
  const std::vector<Eigen::Vector3d> F(n, Eigen::Vector3d(0, 0, -1e-4)),
      T(n, Eigen::Vector3d(1e-9, 0, 0));
  for (RotationMode mode : {RotationMode::rigid, RotationMode::isotropic}) {
    const int steps = 500;
    const auto t0 = std::chrono::steady_clock::now();
    for (int s = 0; s < steps; ++s) {
      verlet_first_half(b, F, T, 1e-6, mode);
      verlet_second_half(b, F, T, 1e-6, mode);
    }
    const double ns =
        std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() /
        (steps * static_cast<double>(n));
    std::printf("%s step: %.1f ns per body\n", mode == RotationMode::rigid ? "rigid" : "isotropic",
                ns);
  }
  SUCCEED();
}

}  // namespace
}  // namespace demkit::ref
