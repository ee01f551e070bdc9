// Velocity Verlet + NO_SQUISH rigid-body integration; see rigid_body.hpp.
//
// Sub-step of the free rotor about body axis k by the angle θ = h L_k / I_k (L_k is constant
// during it). With (i, j) = (k+1, k+2) cyclic and c = cos θ, s = sin θ:
//   orientation   q ← q ⊗ (cos θ/2, sin θ/2 e_k)     (R(q) ← R(q) R_k(θ))
//   body momentum L_i ← c L_i + s L_j,  L_j ← -s L_i + c L_j   (L_b ← R_k(θ)ᵀ L_b)
// so L_world = R(q) L_b is unchanged. Written out for q = (w, v):
//   w' = w C - v_k S,  v_k' = v_k C + w S,  v_i' = v_i C + v_j S,  v_j' = v_j C - v_i S,
// C = cos θ/2, S = sin θ/2; cos θ and sin θ come from C and S by the double-angle formulas so
// the quaternion and the momentum see the same rounded angle.
#include "reference/integrate/rigid_body.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace demkit::ref {

namespace {

// sin x and the versine 1 - cos x. Working with 1 - cos (not cos) matters: for the small
// angles of a DEM step cos x rounds to the same side of its true value step after step, and a
// rotation by (cos, sin) then changes |q| and |L| by a biased ~1e-16 per step (measured: a
// linear drift of |L_world| of ~2.5e-18 per step with std::cos). In the form a' = a - K a + S b
// the rounding error is relative to the small increment instead. For |x| <= 1/4 (half a radian
// per sub-step, far beyond a DEM step) Taylor polynomials through x^11 and x^12: the first
// omitted terms are below 2e-17 relative, i.e. within an ulp, and much cheaper than libm.
inline void sin_versine(double x, double& s, double& k) {
  if (std::abs(x) > 0.25) {
    s = std::sin(x);
    const double h = std::sin(0.5 * x);
    k = 2.0 * h * h;
    return;
  }
  const double x2 = x * x;
  if (std::abs(x) <= 0.01) {  // typical DEM step: omitted terms below 3e-20 relative
    s = x * (1.0 + x2 * (-1.0 / 6 + x2 * (1.0 / 120 + x2 * (-1.0 / 5040))));
    k = x2 * (0.5 + x2 * (-1.0 / 24 + x2 * (1.0 / 720 + x2 * (-1.0 / 40320))));
    return;
  }
  s = x * (1.0 + x2 * (-1.0 / 6 +
                       x2 * (1.0 / 120 +
                             x2 * (-1.0 / 5040 + x2 * (1.0 / 362880 + x2 * (-1.0 / 39916800))))));
  k = x2 * (0.5 + x2 * (-1.0 / 24 +
                        x2 * (1.0 / 720 + x2 * (-1.0 / 40320 +
                                                x2 * (1.0 / 3628800 + x2 * (-1.0 / 479001600))))));
}

// Rotation about body axis k by `angle`: q ← q ⊗ (cos θ/2, sin θ/2 e_k), L_b ← R_k(θ)ᵀ L_b,
// with C = cos θ/2 = 1 - K, S = sin θ/2, 1 - cos θ = 2 S², sin θ = 2 S C.
inline void rotate_about(double& w, double* v, double* L, int k, double angle) {
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  double S, K;
  sin_versine(0.5 * angle, S, K);
  const double w0 = w, vk = v[k], vi = v[i], vj = v[j];
  w = w0 - K * w0 - S * vk;
  v[k] = vk - K * vk + S * w0;
  v[i] = vi - K * vi + S * vj;
  v[j] = vj - K * vj - S * vi;
  const double vc = 2.0 * S * S, sn = 2.0 * S - 2.0 * S * K;
  const double Li = L[i], Lj = L[j];
  L[i] = Li - vc * Li + sn * Lj;
  L[j] = Lj - vc * Lj - sn * Li;
}

// NO_SQUISH free rotor for time dt: R3(h/2) R2(h/2) R1(h) R2(h/2) R3(h/2), substeps times.
inline void free_rotor(Eigen::Quaterniond& q, Eigen::Vector3d& Lb, const Eigen::Vector3d& invI,
                       double dt, int substeps) {
  double w = q.w();
  double v[3] = {q.x(), q.y(), q.z()};
  double L[3] = {Lb.x(), Lb.y(), Lb.z()};
  const double h = dt / substeps, hh = 0.5 * h;
  for (int n = 0; n < substeps; ++n) {
    rotate_about(w, v, L, 2, hh * L[2] * invI.z());
    rotate_about(w, v, L, 1, hh * L[1] * invI.y());
    rotate_about(w, v, L, 0, h * L[0] * invI.x());
    rotate_about(w, v, L, 1, hh * L[1] * invI.y());
    rotate_about(w, v, L, 2, hh * L[2] * invI.z());
  }
  // Each factor is a unit quaternion, so |q| = 1 holds up to round-off, which random-walks
  // (measured without correction: | |q| - 1 | = 2e-13 after 4e6 steps). A Newton step for 1/|q|
  // whenever |q|² is off by more than 2 ulp keeps it at ~1e-16 indefinitely; it changes q by
  // O(1e-16), not a projection of an O(Δt) error as in schemes that do not preserve the norm.
  const double n2 = w * w + v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  if (std::abs(n2 - 1.0) > 4.5e-16) {
    const double f = 1.5 - 0.5 * n2;
    w *= f;
    v[0] *= f;
    v[1] *= f;
    v[2] *= f;
  }
  q = Eigen::Quaterniond(w, v[0], v[1], v[2]);
  Lb = Eigen::Vector3d(L[0], L[1], L[2]);
}

inline Eigen::Vector3d world_spin(const Eigen::Quaterniond& q, const Eigen::Vector3d& Lb,
                                  const Eigen::Vector3d& invI) {
  return q * invI.cwiseProduct(Lb);
}

inline double safe_inverse(double x) {
  return (std::isinf(x) || x <= 0.0) ? 0.0 : 1.0 / x;
}

}  // namespace

void BodyArrays::reserve(std::size_t n) {
  position.reserve(n);
  velocity.reserve(n);
  orientation.reserve(n);
  angular_momentum_body.reserve(n);
  omega.reserve(n);
  mass.reserve(n);
  inv_mass.reserve(n);
  inertia.reserve(n);
  inv_inertia.reserve(n);
}

void BodyArrays::clear() {
  position.clear();
  velocity.clear();
  orientation.clear();
  angular_momentum_body.clear();
  omega.clear();
  mass.clear();
  inv_mass.clear();
  inertia.clear();
  inv_inertia.clear();
}

std::uint32_t BodyArrays::add(double m, const Eigen::Vector3d& I, const Eigen::Vector3d& x,
                              const Eigen::Quaterniond& q, const Eigen::Vector3d& v,
                              const Eigen::Vector3d& omega_world) {
  const auto id = static_cast<std::uint32_t>(position.size());
  const Eigen::Quaterniond qn = q.normalized();
  const bool fixed = std::isinf(m);
  const Eigen::Vector3d invI(fixed ? 0.0 : safe_inverse(I.x()), fixed ? 0.0 : safe_inverse(I.y()),
                             fixed ? 0.0 : safe_inverse(I.z()));
  position.push_back(x);
  velocity.push_back(v);
  orientation.push_back(qn);
  angular_momentum_body.push_back(I.cwiseProduct(qn.conjugate() * omega_world));
  omega.push_back(omega_world);
  mass.push_back(m);
  inv_mass.push_back(safe_inverse(m));
  inertia.push_back(I);
  inv_inertia.push_back(invI);
  return id;
}

std::uint32_t add_body(BodyArrays& bodies, const Clump& clump, const Eigen::Vector3d& centre_world,
                       const Eigen::Quaterniond& q_world_of_input, const Eigen::Vector3d& v,
                       const Eigen::Vector3d& omega_world) {
  return bodies.add(clump.mass, clump.principal_moments, centre_world,
                    q_world_of_input.normalized() * clump.body_to_input, v, omega_world);
}

void kick(BodyArrays& b, std::span<const Eigen::Vector3d> force,
          std::span<const Eigen::Vector3d> torque, double h, RotationMode mode, BodyRange range) {
  const std::size_t lo = range.begin, n = std::min(range.end, b.size());
  assert(force.size() >= n);
  for (std::size_t i = lo; i < n; ++i)
    b.velocity[i] += (h * b.inv_mass[i]) * force[i];
  if (mode == RotationMode::rigid) {
    assert(torque.size() >= n);
    for (std::size_t i = lo; i < n; ++i) {
      const Eigen::Quaterniond& q = b.orientation[i];
      b.angular_momentum_body[i] += h * (q.conjugate() * torque[i]);
      b.omega[i] = world_spin(q, b.angular_momentum_body[i], b.inv_inertia[i]);
    }
  } else if (mode == RotationMode::isotropic) {
    assert(torque.size() >= n);
    for (std::size_t i = lo; i < n; ++i)
      b.omega[i] += (h * b.inv_inertia[i].x()) * torque[i];
  }
}

void drift(BodyArrays& b, double dt, RotationMode mode, int substeps) {
  const std::size_t n = b.size();
  for (std::size_t i = 0; i < n; ++i)
    b.position[i] += dt * b.velocity[i];
  if (mode == RotationMode::rigid) {
    for (std::size_t i = 0; i < n; ++i) {
      free_rotor(b.orientation[i], b.angular_momentum_body[i], b.inv_inertia[i], dt, substeps);
      b.omega[i] = world_spin(b.orientation[i], b.angular_momentum_body[i], b.inv_inertia[i]);
    }
  }
}

void kick_drift(BodyArrays& b, std::span<const Eigen::Vector3d> force,
                std::span<const Eigen::Vector3d> torque, double h_kick, double dt,
                RotationMode mode, int substeps, BodyRange range) {
  const std::size_t lo = range.begin, n = std::min(range.end, b.size());
  assert(force.size() >= n);
  // Translation, the same in every mode: v += h F/m, x += dt v.
  auto translate = [&](std::size_t i) {
    b.velocity[i] += (h_kick * b.inv_mass[i]) * force[i];
    b.position[i] += dt * b.velocity[i];
  };
  switch (mode) {
  case RotationMode::none:
    for (std::size_t i = lo; i < n; ++i)
      translate(i);
    break;
  case RotationMode::isotropic:
    assert(torque.size() >= n);
    for (std::size_t i = lo; i < n; ++i) {
      translate(i);
      b.omega[i] += (h_kick * b.inv_inertia[i].x()) * torque[i];
    }
    break;
  case RotationMode::rigid:
    assert(torque.size() >= n);
    for (std::size_t i = lo; i < n; ++i) {
      translate(i);
      Eigen::Quaterniond& q = b.orientation[i];
      Eigen::Vector3d& L = b.angular_momentum_body[i];
      L += h_kick * (q.conjugate() * torque[i]);
      free_rotor(q, L, b.inv_inertia[i], dt, substeps);
      b.omega[i] = world_spin(q, L, b.inv_inertia[i]);
    }
    break;
  }
}

void sphere_world_positions(const BodyArrays& b, std::span<const std::uint32_t> sphere_body,
                            std::span<const Eigen::Vector3d> sphere_offset,
                            std::span<Eigen::Vector3d> out, RotationMode mode) {
  const std::size_t n = sphere_body.size();
  assert(sphere_offset.size() >= n && out.size() >= n);
  if (mode == RotationMode::rigid) {
    for (std::size_t s = 0; s < n; ++s) {
      const std::uint32_t k = sphere_body[s];
      out[s] = b.position[k] + b.orientation[k] * sphere_offset[s];
    }
  } else {
    for (std::size_t s = 0; s < n; ++s)
      out[s] = b.position[sphere_body[s]] + sphere_offset[s];
  }
}

Eigen::Vector3d angular_momentum_world(const BodyArrays& b, std::size_t i, RotationMode mode) {
  switch (mode) {
  case RotationMode::rigid:
    return b.orientation[i] * b.angular_momentum_body[i];
  case RotationMode::isotropic:
    return b.inertia[i].x() * b.omega[i];
  case RotationMode::none:
    break;
  }
  return Eigen::Vector3d::Zero();
}

double kinetic_energy(const BodyArrays& b, RotationMode mode) {
  double e = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (b.inv_mass[i] == 0.0) continue;
    e += 0.5 * b.mass[i] * b.velocity[i].squaredNorm();
    if (mode == RotationMode::rigid) {
      e += 0.5 * b.angular_momentum_body[i].cwiseAbs2().dot(b.inv_inertia[i]);
    } else if (mode == RotationMode::isotropic) {
      e += 0.5 * b.inertia[i].x() * b.omega[i].squaredNorm();
    }
  }
  return e;
}

}  // namespace demkit::ref
