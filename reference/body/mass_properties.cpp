// Mass properties of unions of spheres: input checks, contained balls, the choice between the two
// computation paths (mass_pairwise.cpp, mass_quadrature.cpp) and the principal frame of the
// inertia tensor. See clump.hpp for the overview.
//
// Moments in a world frame about an origin O (both paths accumulate V, m = ∫ r dV and
// S = ∫ r rᵀ dV about O): the centre is O + m/V, the central second moment S₀ = S - m mᵀ / V and
// the inertia tensor ρ (tr(S₀) I - S₀).

#include "reference/body/clump.hpp"
#include "reference/body/mass_moments.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace demkit::ref {

using body_detail::Moments;

namespace {

void validate(std::span<const Eigen::Vector3d> centres, std::span<const double> radii,
              double density) {
  if (centres.empty()) throw std::invalid_argument("union_mass_properties: no spheres");
  if (centres.size() != radii.size())
    throw std::invalid_argument("union_mass_properties: centres/radii size mismatch");
  if (!(density > 0.0) || !std::isfinite(density))
    throw std::invalid_argument("union_mass_properties: density must be > 0");
  for (std::size_t k = 0; k < radii.size(); ++k) {
    if (!(radii[k] > 0.0) || !std::isfinite(radii[k]) || !centres[k].allFinite())
      throw std::invalid_argument("union_mass_properties: radius must be > 0 and finite");
  }
}

// Indices of the balls not contained in another ball (of identical balls the lowest index stays).
std::vector<std::size_t> uncontained(std::span<const Eigen::Vector3d> c,
                                     std::span<const double> r) {
  const std::size_t n = r.size();
  auto inside = [&](std::size_t j, std::size_t i) {  // ball j ⊆ ball i (to round-off)
    return (c[j] - c[i]).norm() + r[j] <= r[i] * (1.0 + 1e-14);
  };
  std::vector<std::size_t> keep;
  for (std::size_t j = 0; j < n; ++j) {
    bool drop = false;
    for (std::size_t i = 0; i < n && !drop; ++i) {
      if (i == j) continue;
      if (inside(j, i) && (!inside(i, j) || i < j)) drop = true;
    }
    if (!drop) keep.push_back(j);
  }
  return keep;
}
Eigen::Matrix3d principal_frame(const Eigen::Matrix3d& J, Eigen::Vector3d& moments) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(J);
  moments = es.eigenvalues();
  Eigen::Matrix3d Q = es.eigenvectors();
  const double scale = std::max(std::abs(moments(2)), std::numeric_limits<double>::min());
  constexpr double tol = 1e-10;
  auto fix_sign = [](Eigen::Vector3d v) {
    Eigen::Index k;
    v.cwiseAbs().maxCoeff(&k);
    return v(k) < 0.0 ? Eigen::Vector3d(-v) : v;
  };
  auto in_plane = [](const Eigen::Vector3d& u) {  // input axis most orthogonal to u, projected
    Eigen::Index k;
    u.cwiseAbs().minCoeff(&k);
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(k);
    return Eigen::Vector3d((e - e.dot(u) * u).normalized());
  };
  const bool d01 = moments(1) - moments(0) <= tol * scale;
  const bool d12 = moments(2) - moments(1) <= tol * scale;
  if (d01 && d12) return Eigen::Matrix3d::Identity();
  if (d01) {
    const Eigen::Vector3d u = fix_sign(Q.col(2));
    const Eigen::Vector3d v = in_plane(u);
    Q.col(0) = v;
    Q.col(1) = u.cross(v);
    Q.col(2) = u;
    return Q;
  }
  if (d12) {
    const Eigen::Vector3d u = fix_sign(Q.col(0));
    const Eigen::Vector3d v = in_plane(u);
    Q.col(0) = u;
    Q.col(1) = v;
    Q.col(2) = u.cross(v);
    return Q;
  }
  for (int k = 0; k < 3; ++k)
    Q.col(k) = fix_sign(Q.col(k));
  if (Q.determinant() < 0.0) Q.col(2) = -Q.col(2);
  return Q;
}

}  // namespace

const char* to_string(MassMethod m) {
  constexpr std::array<const char*, 3> names{"automatic", "pairwise_exact", "surface_quadrature"};
  static_assert(names.size() == static_cast<std::size_t>(MassMethod::surface_quadrature) + 1);
  const auto i = static_cast<std::size_t>(m);
  return i < names.size() ? names[i] : "?";
}

bool has_triple_overlap(std::span<const Eigen::Vector3d> centres, std::span<const double> radii) {
  validate(centres, radii, 1.0);
  return body_detail::triple_among(centres, radii, uncontained(centres, radii));
}

MassProperties union_mass_properties(std::span<const Eigen::Vector3d> centres,
                                     std::span<const double> radii, double density,
                                     MassMethod method) {
  validate(centres, radii, density);
  const std::vector<std::size_t> idx = uncontained(centres, radii);
  const bool triple = body_detail::triple_among(centres, radii, idx);
  if (method == MassMethod::pairwise_exact && triple)
    throw std::invalid_argument(
        "union_mass_properties: pairwise_exact requested but three spheres overlap");
  if (method == MassMethod::automatic)
    method = triple ? MassMethod::surface_quadrature : MassMethod::pairwise_exact;

  Eigen::Vector3d O = Eigen::Vector3d::Zero();
  for (std::size_t i : idx)
    O += centres[i];
  O /= static_cast<double>(idx.size());

  MassProperties out;
  Moments mom;
  double err = 0.0;
  if (method == MassMethod::pairwise_exact) {
    mom = body_detail::pairwise_moments(centres, radii, idx, O);
  } else {
    mom = body_detail::quadrature_moments(centres, radii, idx, O, err);
  }
  out.method = method;
  out.spheres_used = static_cast<int>(idx.size());
  out.volume = mom.V;
  out.mass = density * mom.V;
  out.relative_error_estimate = err / mom.V;
  const Eigen::Vector3d dm = mom.m / mom.V;
  out.centre = O + dm;
  Eigen::Matrix3d S0 = mom.S - mom.V * dm * dm.transpose();
  S0 = 0.5 * (S0 + S0.transpose());
  out.inertia = density * (S0.trace() * Eigen::Matrix3d::Identity() - S0);
  out.principal_axes = principal_frame(out.inertia, out.principal_moments);
  return out;
}

}  // namespace demkit::ref
