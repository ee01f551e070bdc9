// Mass properties of unions of spheres, pairwise-exact path: the moments of balls and spherical
// caps, the lens of two balls, and the exact triple-overlap test. See clump.hpp for the overview.
//
// ---------------------------------------------------------------------------------------------
// Spherical cap (derivation)
// ---------------------------------------------------------------------------------------------
// Ball of radius R, centre at the origin, axis z. The cap of height t ∈ [0, 2R] is the part with
// z ∈ [R - t, R]; its slice at height z is a disc of radius ρ(z) with ρ² = R² - z². Substituting
// z = R - u (u ∈ [0, t], distance from the pole), ρ² = u (2R - u):
//   V        = π ∫ ρ² dz            = π ∫_0^t (2R u - u²) du              = π t² (3R - t) / 3
//   ∫ z dV   = π ∫_{h}^{R} z (R² - z²) dz  (h = R - t)  = π (R² - h²)² / 4   = π t² (2R - t)² / 4
//   ∫ z² dV  = π ∫ z² ρ² dz         = π ∫_0^t (R-u)² u (2R-u) du
//            = π ∫_0^t (2R³u - 5R²u² + 4Ru³ - u⁴) du = π (R³t² - 5R²t³/3 + R t⁴ - t⁵/5)
//   ∫ x² dV  = ∫ (π ρ⁴ / 4) dz      = (π/4) ∫_0^t (4R²u² - 4Ru³ + u⁴) du
//            = (π/4) (4R²t³/3 - R t⁴ + t⁵/5)          (disc: ∫ x² dA = π ρ⁴ / 4)
// Checks at t = 2R (whole ball): V = 4πR³/3, ∫ z dV = 0, ∫ z² dV = ∫ x² dV = 4πR⁵/15.
//
// Lens of two balls (radii a, b, centre distance d, |a - b| < d < a + b): the radical plane
// (equal power |x-c_i|² - r_i²) lies at h_a = (d² + a² - b²)/(2d) from c_a along e = (c_b-c_a)/d.
// Within ball a the part beyond the plane is inside ball b (its power w.r.t. b is below its power
// w.r.t. a, which is <= 0) and vice versa, so the lens is the disjoint union of two caps:
//   cap of ball a towards b, height t_a = a - h_a = (a + b - d)(b - a + d) / (2d),
//   cap of ball b towards a, height t_b = b - h_b = (a + b - d)(a - b + d) / (2d).
// Both factored forms avoid cancellation for shallow lenses.
//
// Moments in a world frame about an origin O: a body with volume V, first moment m_c = ∫ r dV
// and second moment S_c = ∫ r rᵀ dV about a point c has, about O (p = c - O),
//   m = V p + m_c,   S = S_c + p m_cᵀ + m_c pᵀ + V p pᵀ.
// A cap with axis e has m_c = first·e and S_c = transverse (I - e eᵀ) + axial e eᵀ.
// Finally the centre is O + m/V, the central second moment S₀ = S - m mᵀ / V and the inertia
// tensor ρ (tr(S₀) I - S₀).

#include "reference/body/clump.hpp"
#include "reference/body/mass_moments.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace demkit::ref {

using body_detail::Moments;
using body_detail::pi;

namespace {

void add_ball(Moments& acc, const Eigen::Vector3d& p, double R, double sign) {
  const double V = 4.0 * pi * R * R * R / 3.0;
  const double s2 = V * R * R / 5.0;  // ∫ x² dV about the centre
  acc.V += sign * V;
  acc.m += sign * V * p;
  acc.S += sign * (V * p * p.transpose() + s2 * Eigen::Matrix3d::Identity());
}

void add_cap(Moments& acc, const Eigen::Vector3d& p, double R, const Eigen::Vector3d& e, double t,
             double sign) {
  const CapMoments c = cap_moments(R, t);
  const Eigen::Vector3d mc = c.first * e;
  const Eigen::Matrix3d eet = e * e.transpose();
  const Eigen::Matrix3d Sc =
      c.second_transverse * (Eigen::Matrix3d::Identity() - eet) + c.second_axial * eet;
  acc.V += sign * c.volume;
  acc.m += sign * (c.volume * p + mc);
  acc.S += sign * (Sc + p * mc.transpose() + mc * p.transpose() + c.volume * p * p.transpose());
}

// Minimum over x of max_k (|x - c_k|² - r_k²) for three balls, by the concave dual
// max_{λ ∈ simplex} Σλ_k p_k - |Σλ_k c_k|², p_k = |c_k|² - r_k² (centres relative to c_0).
// Every λ gives a lower bound; the maximum is attained at a stationary point of some face.
double triple_min_power(const Eigen::Vector3d& c0, double r0, const Eigen::Vector3d& c1, double r1,
                        const Eigen::Vector3d& c2, double r2) {
  const std::array<Eigen::Vector3d, 3> c = {Eigen::Vector3d::Zero(), c1 - c0, c2 - c0};
  const std::array<double, 3> r = {r0, r1, r2};
  std::array<double, 3> p{};
  for (int k = 0; k < 3; ++k)
    p[k] = c[k].squaredNorm() - r[k] * r[k];
  double best = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
    best = std::max(best, -r[k] * r[k]);
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) {
      const Eigen::Vector3d D = c[j] - c[i];
      const double dd = D.squaredNorm();
      if (dd <= 0.0) continue;
      const double t = ((p[j] - p[i]) - 2.0 * c[i].dot(D)) / (2.0 * dd);
      if (t > 0.0 && t < 1.0) {
        best = std::max(best, p[i] + t * (p[j] - p[i]) - (c[i] + t * D).squaredNorm());
      }
    }
  }
  const Eigen::Vector3d D1 = c[1], D2 = c[2];
  const double a11 = D1.dot(D1), a12 = D1.dot(D2), a22 = D2.dot(D2);
  const double det = a11 * a22 - a12 * a12;
  if (det > 1e-14 * a11 * a22) {
    const double b1 = 0.5 * (p[1] - p[0]), b2 = 0.5 * (p[2] - p[0]);
    const double s = (b1 * a22 - b2 * a12) / det;
    const double t = (a11 * b2 - a12 * b1) / det;
    if (s >= 0.0 && t >= 0.0 && s + t <= 1.0) {
      best = std::max(best, p[0] + s * (p[1] - p[0]) + t * (p[2] - p[0]) -
                                (s * D1 + t * D2).squaredNorm());
    }
  }
  return best;
}

}  // namespace

CapMoments cap_moments(double R, double t) {
  const double t2 = t * t, t3 = t2 * t, t4 = t3 * t, t5 = t4 * t;
  const double R2 = R * R, R3 = R2 * R;
  CapMoments c;
  c.volume = pi * t2 * (3.0 * R - t) / 3.0;
  c.first = pi * t2 * (2.0 * R - t) * (2.0 * R - t) / 4.0;
  c.second_axial = pi * (R3 * t2 - 5.0 * R2 * t3 / 3.0 + R * t4 - t5 / 5.0);
  c.second_transverse = pi / 4.0 * (4.0 * R2 * t3 / 3.0 - R * t4 + t5 / 5.0);
  return c;
}

namespace body_detail {

bool triple_among(std::span<const Eigen::Vector3d> c, std::span<const double> r,
                  const std::vector<std::size_t>& idx) {
  const std::size_t n = idx.size();
  auto overl = [&](std::size_t a, std::size_t b) {
    return (c[idx[a]] - c[idx[b]]).norm() < r[idx[a]] + r[idx[b]];
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!overl(i, j)) continue;
      for (std::size_t k = j + 1; k < n; ++k) {
        if (!overl(i, k) || !overl(j, k)) continue;
        const double rm = std::max({r[idx[i]], r[idx[j]], r[idx[k]]});
        // Conservative: near-touching triples go to the quadrature path (which is always valid).
        if (triple_min_power(c[idx[i]], r[idx[i]], c[idx[j]], r[idx[j]], c[idx[k]], r[idx[k]]) <
            1e-12 * rm * rm)
          return true;
      }
    }
  return false;
}

Moments pairwise_moments(std::span<const Eigen::Vector3d> c, std::span<const double> r,
                         const std::vector<std::size_t>& idx, const Eigen::Vector3d& O) {
  Moments acc;
  for (std::size_t i : idx)
    add_ball(acc, c[i] - O, r[i], +1.0);
  for (std::size_t a = 0; a < idx.size(); ++a) {
    for (std::size_t b = a + 1; b < idx.size(); ++b) {
      const std::size_t i = idx[a], j = idx[b];
      const Eigen::Vector3d D = c[j] - c[i];
      const double d = D.norm();
      const double ri = r[i], rj = r[j];
      if (d >= ri + rj) continue;       // disjoint or tangent
      const Eigen::Vector3d e = D / d;  // d > |ri - rj| >= 0: no containment after filtering
      const double ti = (ri + rj - d) * (rj - ri + d) / (2.0 * d);
      const double tj = (ri + rj - d) * (ri - rj + d) / (2.0 * d);
      add_cap(acc, c[i] - O, ri, e, std::clamp(ti, 0.0, 2.0 * ri), -1.0);
      add_cap(acc, c[j] - O, rj, -e, std::clamp(tj, 0.0, 2.0 * rj), -1.0);
    }
  }
  return acc;
}

}  // namespace body_detail

}  // namespace demkit::ref
