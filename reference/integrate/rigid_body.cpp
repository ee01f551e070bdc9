// Velocity Verlet + NO_SQUISH rigid-body integration; see rigid_body.hpp (the free rotor's
// sub-steps: free_rotor.hpp).
#include "reference/integrate/rigid_body.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "reference/integrate/free_rotor.hpp"

namespace demkit::ref {

namespace {

inline void free_rotor(Eigen::Quaterniond& q, Eigen::Vector3d& Lb, const Eigen::Vector3d& invI,
                       double dt, int substeps) {
  double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  double L0 = Lb.x(), L1 = Lb.y(), L2 = Lb.z();
  rotor::free_rotor(w, x, y, z, L0, L1, L2, invI.x(), invI.y(), invI.z(), dt, substeps);
  q = Eigen::Quaterniond(w, x, y, z);
  Lb = Eigen::Vector3d(L0, L1, L2);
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
