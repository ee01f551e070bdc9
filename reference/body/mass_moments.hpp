// Internal to reference/body: the moments of a union of balls about an origin, and the helpers
// the two computation paths of union_mass_properties share. Not part of the public interface
// (clump.hpp is); the derivations are in the .cpp files named below.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <numbers>
#include <span>
#include <vector>

namespace demkit::ref::body_detail {

inline constexpr double pi = std::numbers::pi;

// Volume V, first moment m = ∫ r dV and second moment S = ∫ r rᵀ dV about an origin O.
struct Moments {
  double V = 0.0;
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
};

// mass_pairwise.cpp: inclusion–exclusion after the pair terms (balls minus lenses).
Moments pairwise_moments(std::span<const Eigen::Vector3d> c, std::span<const double> r,
                         const std::vector<std::size_t>& idx, const Eigen::Vector3d& O);
// mass_pairwise.cpp: true if three of the balls idx share interior points.
bool triple_among(std::span<const Eigen::Vector3d> c, std::span<const double> r,
                  const std::vector<std::size_t>& idx);

// mass_quadrature.cpp: divergence theorem over the exposed sphere surfaces (any union);
// err_volume receives an absolute estimate of the volume error.
Moments quadrature_moments(std::span<const Eigen::Vector3d> c, std::span<const double> r,
                           const std::vector<std::size_t>& idx, const Eigen::Vector3d& O,
                           double& err_volume);

}  // namespace demkit::ref::body_detail
