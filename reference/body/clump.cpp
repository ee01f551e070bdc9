// Mass properties of unions of spheres. See clump.hpp for the overview.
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
//
// ---------------------------------------------------------------------------------------------
// Paired particle closed form (SPEC §5: two spheres of radius R, centres 2a apart, a <= R)
// ---------------------------------------------------------------------------------------------
// Centres at z = ±a. The radical plane of equal balls is z = 0 and the union is
// {z >= 0} ∩ B(+a) plus its mirror image. With ζ = z - a ∈ [-a, R] in the upper half:
//   V_half     = π ∫_{-a}^{R} (R² - ζ²) dζ                  = π (2R³/3 + R² a - a³/3)
//   ∫ x² dV    = (π/4) ∫_{-a}^{R} (R² - ζ²)² dζ             = (π/4)(8R⁵/15 + R⁴ a - 2R² a³/3 +
//   a⁵/5) ∫ z² dV    = π ∫_0^{L} z² (R² - a² + 2 a z - z²) dz,  L = R + a
//              = π ((R² - a²) L³/3 + a L⁴/2 - L⁵/5)
// Whole particle: V = 2 V_half, I_axial = ρ·2·(2 ∫x² dV_half), I_transverse = ρ·2·(∫x² + ∫z²)_half.
// SPEC particle (R = 0.5 mm, a = 0.25 mm = R/2):
//   V = 9πR³/4,  I_axial = ρ πR⁵ · 153/160,  I_transverse = ρ πR⁵ · 531/320
//   (ρ = 10⁴: m = 8.8357e-6 kg, I_axial = 9.3880e-13 kg m², I_transverse = 1.6291e-12 kg m²).
// The code below evaluates these polynomials directly; it shares nothing with the cap path.
//
// ---------------------------------------------------------------------------------------------
// Surface quadrature (any number of overlapping spheres)
// ---------------------------------------------------------------------------------------------
// With div(x)/3 = 1, div(x x_k)/4 = x_k and div(x x_k x_l)/5 = x_k x_l (x measured from O), the
// divergence theorem over the boundary of the union gives
//   V = (1/3)∮ x·n dS,  m = (1/4)∮ x (x·n) dS,  S = (1/5)∮ x xᵀ (x·n) dS.
// The boundary is the set of points of each sphere surface that lie in no other ball. On sphere i
// (centre c, radius R, p = c - O) write x = c + R n, dS = R² dΩ; the integrands are polynomials of
// degree <= 3 in n, so only the solid-angle moments μ0 = ∫1, μ1 = ∫n, μ2 = ∫n nᵀ, μ3 = ∫n⊗n⊗n
// over the exposed set E_i ⊂ S² are needed:
//   V += R²/3 (p·μ1 + R μ0)
//   m += R²/4 (p (p·μ1) + R μ0 p + R μ2 p + R² μ1)
//   S += R²/5 (p pᵀ (p·μ1) + R μ0 p pᵀ + R (p (μ2 p)ᵀ + (μ2 p) pᵀ) + R² (p μ1ᵀ + μ1 pᵀ)
//              + R² μ3·p + R³ μ2)
// Ball j covers the cap {n : n·e_j >= cos α_j}, cos α_j = (R² + d² - r_j²)/(2 R d), of sphere i.
// In a local frame with polar axis a, n = (s cos φ, s sin φ, u), s = √(1-u²), dΩ = du dφ; at fixed
// u cap j covers the arc |φ - φ_j| <= acos((cos α_j - u cos θ_j)/(s sin θ_j)). The exposed arcs
// (complement of the union of covered arcs) are integrated in closed form against the ten
// monomials cos^p φ sin^q φ, p + q <= 3. The u integrand is analytic between break points (u of
// tangent latitudes cos(θ_j ± α_j) and u of crossings of two cap circles), with √ behaviour at
// them; u = ū - h cos τ (τ ∈ [0, π]) turns that into a smooth function of τ for Gauss–Legendre.
// The polar axis is chosen as far as possible from every cap axis (no φ-independent caps).

#include "reference/body/clump.hpp"

#include <gsl/gsl_integration.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace demkit::ref {

namespace {

constexpr double pi = std::numbers::pi;

struct Moments {
  double V = 0.0;
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
};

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

// ---- surface quadrature --------------------------------------------------------------------

struct LocalCap {
  double cos_alpha, cos_theta, sin_theta, phi;
};

// Moment components, local frame: 0: 1 | 1-3: x y z | 4-9: xx xy xz yy yz zz |
// 10-19: xxx xxy xxz xyy xyz xzz yyy yyz yzz zzz.
using Vec20 = std::array<double, 20>;

// Antiderivatives of 1, c, s, cc, cs, ss, ccc, ccs, css, sss (c = cos φ, s = sin φ).
inline void trig_antiderivative(double phi, std::array<double, 10>& F) {
  const double c = std::cos(phi), s = std::sin(phi);
  F[0] = phi;
  F[1] = s;
  F[2] = -c;
  F[3] = 0.5 * phi + 0.5 * s * c;
  F[4] = 0.5 * s * s;
  F[5] = 0.5 * phi - 0.5 * s * c;
  F[6] = s - s * s * s / 3.0;
  F[7] = -c * c * c / 3.0;
  F[8] = s * s * s / 3.0;
  F[9] = -c + c * c * c / 3.0;
}

class SphereSurface {
public:
  explicit SphereSurface(std::vector<LocalCap> caps) : caps_(std::move(caps)) {
    arcs_.reserve(2 * caps_.size() + 2);
  }

  // Integrand (all 20 components) at polar coordinate u (all zero where fully covered).
  void eval(double u, Vec20& out) {
    const double s = std::sqrt(std::max(0.0, 1.0 - u * u));
    arcs_.clear();
    bool full = false;
    for (const LocalCap& cp : caps_) {
      const double num = cp.cos_alpha - u * cp.cos_theta;
      const double den = s * cp.sin_theta;
      double beta;
      if (den <= 0.0) {
        if (num <= 0.0) {
          full = true;
          break;
        }
        continue;
      }
      const double w = num / den;
      if (w >= 1.0) continue;
      if (w <= -1.0) {
        full = true;
        break;
      }
      beta = std::acos(w);
      double a = cp.phi - beta;
      a -= 2.0 * pi * std::floor(a / (2.0 * pi));  // [0, 2π)
      const double b = a + 2.0 * beta;
      if (b > 2.0 * pi) {
        arcs_.emplace_back(a, 2.0 * pi);
        arcs_.emplace_back(0.0, b - 2.0 * pi);
      } else {
        arcs_.emplace_back(a, b);
      }
    }
    out.fill(0.0);
    if (full) return;
    std::array<double, 10> J = {2.0 * pi, 0.0, 0.0, pi, 0.0, pi, 0.0, 0.0, 0.0, 0.0};
    if (!arcs_.empty()) {
      std::sort(arcs_.begin(), arcs_.end());
      std::array<double, 10> Fa{}, Fb{};
      double lo = arcs_[0].first, hi = arcs_[0].second;
      auto flush = [&](double x0, double x1) {
        trig_antiderivative(x0, Fa);
        trig_antiderivative(x1, Fb);
        for (int k = 0; k < 10; ++k)
          J[k] -= Fb[k] - Fa[k];
      };
      for (std::size_t k = 1; k < arcs_.size(); ++k) {
        if (arcs_[k].first <= hi) {
          hi = std::max(hi, arcs_[k].second);
        } else {
          flush(lo, hi);
          lo = arcs_[k].first;
          hi = arcs_[k].second;
        }
      }
      flush(lo, hi);
    }
    const double s2 = s * s, s3 = s2 * s, u2 = u * u;
    out[0] = J[0];
    out[1] = s * J[1];
    out[2] = s * J[2];
    out[3] = u * J[0];
    out[4] = s2 * J[3];
    out[5] = s2 * J[4];
    out[6] = s * u * J[1];
    out[7] = s2 * J[5];
    out[8] = s * u * J[2];
    out[9] = u2 * J[0];
    out[10] = s3 * J[6];
    out[11] = s3 * J[7];
    out[12] = s2 * u * J[3];
    out[13] = s3 * J[8];
    out[14] = s2 * u * J[4];
    out[15] = s * u2 * J[1];
    out[16] = s3 * J[9];
    out[17] = s2 * u * J[5];
    out[18] = s * u2 * J[2];
    out[19] = u2 * u * J[0];
  }

  const std::vector<LocalCap>& caps() const { return caps_; }

private:
  std::vector<LocalCap> caps_;
  std::vector<std::pair<double, double>> arcs_;
};

struct GlTable {
  explicit GlTable(std::size_t n) : t(gsl_integration_glfixed_table_alloc(n)), n(n) {
    if (!t) throw std::runtime_error("gsl_integration_glfixed_table_alloc failed");
  }
  ~GlTable() { gsl_integration_glfixed_table_free(t); }
  GlTable(const GlTable&) = delete;
  GlTable& operator=(const GlTable&) = delete;
  gsl_integration_glfixed_table* t;
  std::size_t n;
};

// ∫_{ua}^{ub} f(u) du with u = ū - h cos τ, τ ∈ [0, π].
void gl_piece(SphereSurface& surf, const GlTable& tab, double ua, double ub, Vec20& out) {
  out.fill(0.0);
  const double um = 0.5 * (ua + ub), hr = 0.5 * (ub - ua);
  Vec20 f;
  for (std::size_t k = 0; k < tab.n; ++k) {
    double tau = 0.0, w = 0.0;
    gsl_integration_glfixed_point(0.0, pi, k, &tau, &w, tab.t);
    const double u = um - hr * std::cos(tau);
    const double wu = w * hr * std::sin(tau);
    surf.eval(u, f);
    for (int c = 0; c < 20; ++c)
      out[c] += wu * f[c];
  }
}

void adaptive_piece(SphereSurface& surf, const GlTable& lo, const GlTable& hi, double ua, double ub,
                    int depth, Vec20& acc, double& err) {
  Vec20 A, B;
  gl_piece(surf, lo, ua, ub, A);
  gl_piece(surf, hi, ua, ub, B);
  double diff = 0.0;
  for (int c = 0; c < 20; ++c)
    diff = std::max(diff, std::abs(A[c] - B[c]));
  constexpr double tol = 1e-14;  // absolute, unit sphere (full-sphere moments are O(1..4π))
  if (diff <= tol * std::max(ub - ua, 1e-3) || depth >= 30 || ub - ua < 1e-12) {
    for (int c = 0; c < 20; ++c)
      acc[c] += B[c];
    err += diff;
    return;
  }
  const double mid = 0.5 * (ua + ub);
  adaptive_piece(surf, lo, hi, ua, mid, depth + 1, acc, err);
  adaptive_piece(surf, lo, hi, mid, ub, depth + 1, acc, err);
}

Eigen::Vector3d pick_polar_axis(const std::vector<Eigen::Vector3d>& cap_axes) {
  static const std::array<Eigen::Vector3d, 13> cand = {
      Eigen::Vector3d(0, 0, 1),  Eigen::Vector3d(1, 0, 0),  Eigen::Vector3d(0, 1, 0),
      Eigen::Vector3d(1, 1, 0),  Eigen::Vector3d(1, -1, 0), Eigen::Vector3d(1, 0, 1),
      Eigen::Vector3d(1, 0, -1), Eigen::Vector3d(0, 1, 1),  Eigen::Vector3d(0, 1, -1),
      Eigen::Vector3d(1, 1, 1),  Eigen::Vector3d(1, 1, -1), Eigen::Vector3d(1, -1, 1),
      Eigen::Vector3d(-1, 1, 1)};
  Eigen::Vector3d best = cand[0];
  double best_score = -1.0;
  for (const Eigen::Vector3d& c0 : cand) {
    const Eigen::Vector3d a = c0.normalized();
    double score = 1.0;
    for (const Eigen::Vector3d& e : cap_axes)
      score = std::min(score, 1.0 - std::pow(a.dot(e), 2));
    if (score > best_score + 1e-12) {
      best_score = score;
      best = a;
    }
  }
  return best;
}

Moments quadrature_moments(std::span<const Eigen::Vector3d> c, std::span<const double> r,
                           const std::vector<std::size_t>& idx, const Eigen::Vector3d& O,
                           double& err_volume) {
  Moments acc;
  err_volume = 0.0;
  const GlTable lo(32), hi(64);
  for (std::size_t i : idx) {
    const double R = r[i];
    std::vector<Eigen::Vector3d> axes;
    std::vector<double> cosal;
    for (std::size_t j : idx) {
      if (j == i) continue;
      const Eigen::Vector3d D = c[j] - c[i];
      const double d = D.norm();
      if (d >= R + r[j]) continue;
      const double ca = (R * R + d * d - r[j] * r[j]) / (2.0 * R * d);
      if (ca >= 1.0) continue;
      axes.push_back(D / d);
      cosal.push_back(std::max(ca, -1.0));
    }
    const Eigen::Vector3d a = pick_polar_axis(axes);
    const Eigen::Vector3d b1 = a.unitOrthogonal();
    const Eigen::Vector3d b2 = a.cross(b1);
    Eigen::Matrix3d B;
    B.col(0) = b1;
    B.col(1) = b2;
    B.col(2) = a;

    std::vector<LocalCap> caps;
    std::vector<double> brk = {-1.0, 1.0};
    for (std::size_t k = 0; k < axes.size(); ++k) {
      const Eigen::Vector3d el = B.transpose() * axes[k];
      LocalCap cp;
      cp.cos_alpha = cosal[k];
      cp.cos_theta = el.z();
      cp.sin_theta = std::hypot(el.x(), el.y());
      cp.phi = std::atan2(el.y(), el.x());
      caps.push_back(cp);
      const double th = std::atan2(cp.sin_theta, cp.cos_theta);
      const double al = std::acos(cosal[k]);
      brk.push_back(std::cos(th - al));
      brk.push_back(std::cos(th + al));
    }
    for (std::size_t j = 0; j < axes.size(); ++j) {
      for (std::size_t k = j + 1; k < axes.size(); ++k) {
        const double g = axes[j].dot(axes[k]);
        const double q = 1.0 - g * g;
        if (q < 1e-14) continue;
        const double al = (cosal[j] - g * cosal[k]) / q;
        const double be = (cosal[k] - g * cosal[j]) / q;
        const Eigen::Vector3d p = al * axes[j] + be * axes[k];
        const double g2 = (1.0 - p.squaredNorm()) / q;
        if (g2 < 0.0) continue;
        const Eigen::Vector3d x = axes[j].cross(axes[k]) * std::sqrt(g2);
        brk.push_back((p + x).dot(a));
        brk.push_back((p - x).dot(a));
      }
    }
    for (double& u : brk)
      u = std::clamp(u, -1.0, 1.0);
    std::sort(brk.begin(), brk.end());
    SphereSurface surf(std::move(caps));
    Vec20 mu{};
    double err = 0.0;
    for (std::size_t k = 0; k + 1 < brk.size(); ++k) {
      if (brk[k + 1] - brk[k] <= 1e-15) continue;
      adaptive_piece(surf, lo, hi, brk[k], brk[k + 1], 0, mu, err);
    }
    // Local moments -> world frame.
    const Eigen::Vector3d pw = c[i] - O;
    const Eigen::Vector3d pl = B.transpose() * pw;
    const double mu0 = mu[0];
    const Eigen::Vector3d mu1 = B * Eigen::Vector3d(mu[1], mu[2], mu[3]);
    Eigen::Matrix3d m2l;
    m2l << mu[4], mu[5], mu[6], mu[5], mu[7], mu[8], mu[6], mu[8], mu[9];
    const Eigen::Matrix3d mu2 = B * m2l * B.transpose();
    // Contraction T_ab = Σ_k μ3_abk p_k, local frame; μ3 index (a,b,k) -> component slot.
    auto m3 = [&](int x, int y, int z) {
      std::array<int, 3> s = {x, y, z};
      std::sort(s.begin(), s.end());
      // slots: xxx xxy xxz xyy xyz xzz yyy yyz yzz zzz
      static const int tab[3][3][3] = {{{10, 11, 12}, {11, 13, 14}, {12, 14, 15}},
                                       {{11, 13, 14}, {13, 16, 17}, {14, 17, 18}},
                                       {{12, 14, 15}, {14, 17, 18}, {15, 18, 19}}};
      return mu[tab[s[0]][s[1]][s[2]]];
    };
    Eigen::Matrix3d T3l;
    for (int x = 0; x < 3; ++x)
      for (int y = 0; y < 3; ++y)
        T3l(x, y) = m3(x, y, 0) * pl.x() + m3(x, y, 1) * pl.y() + m3(x, y, 2) * pl.z();
    const Eigen::Matrix3d T3 = B * T3l * B.transpose();

    const double R2 = R * R;
    const double pmu1 = pw.dot(mu1);
    const Eigen::Vector3d mu2p = mu2 * pw;
    const Eigen::Matrix3d ppT = pw * pw.transpose();
    acc.V += R2 / 3.0 * (pmu1 + R * mu0);
    acc.m += R2 / 4.0 * (pw * pmu1 + R * mu0 * pw + R * mu2p + R2 * mu1);
    acc.S += R2 / 5.0 *
             (ppT * pmu1 + R * mu0 * ppT + R * (pw * mu2p.transpose() + mu2p * pw.transpose()) +
              R2 * (pw * mu1.transpose() + mu1 * pw.transpose()) + R2 * T3 + R2 * R * mu2);
    err_volume += R2 / 3.0 * (pw.norm() + R) * err;
  }
  return acc;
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
  switch (m) {
  case MassMethod::automatic:
    return "automatic";
  case MassMethod::pairwise_exact:
    return "pairwise_exact";
  case MassMethod::surface_quadrature:
    return "surface_quadrature";
  }
  return "?";
}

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

bool has_triple_overlap(std::span<const Eigen::Vector3d> centres, std::span<const double> radii) {
  validate(centres, radii, 1.0);
  return triple_among(centres, radii, uncontained(centres, radii));
}

MassProperties union_mass_properties(std::span<const Eigen::Vector3d> centres,
                                     std::span<const double> radii, double density,
                                     MassMethod method) {
  validate(centres, radii, density);
  const std::vector<std::size_t> idx = uncontained(centres, radii);
  const bool triple = triple_among(centres, radii, idx);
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
    mom = pairwise_moments(centres, radii, idx, O);
  } else {
    mom = quadrature_moments(centres, radii, idx, O, err);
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

double Clump::bounding_radius() const {
  double b = 0.0;
  for (std::size_t k = 0; k < radii.size(); ++k)
    b = std::max(b, offsets[k].norm() + radii[k]);
  return b;
}

Clump Clump::from_spheres(std::span<const Eigen::Vector3d> centres, std::span<const double> radii,
                          double density, MassMethod method) {
  const MassProperties mp = union_mass_properties(centres, radii, density, method);
  Clump c;
  c.radii.assign(radii.begin(), radii.end());
  c.density = density;
  c.volume = mp.volume;
  c.mass = mp.mass;
  c.principal_moments = mp.principal_moments;
  c.centre_in_input = mp.centre;
  c.body_to_input = Eigen::Quaterniond(mp.principal_axes).normalized();
  c.method = mp.method;
  c.offsets.reserve(centres.size());
  const Eigen::Matrix3d Qt = mp.principal_axes.transpose();
  for (const Eigen::Vector3d& x : centres)
    c.offsets.push_back(Qt * (x - mp.centre));
  return c;
}

Clump Clump::sphere(double radius, double density) {
  const Eigen::Vector3d c0 = Eigen::Vector3d::Zero();
  return from_spheres(std::span<const Eigen::Vector3d>(&c0, 1), std::span<const double>(&radius, 1),
                      density);
}

PairedParticleClosedForm paired_particle_closed_form(double diameter, double centre_distance,
                                                     double density) {
  if (!(diameter > 0.0) || centre_distance < 0.0 || centre_distance > diameter || !(density > 0.0))
    throw std::invalid_argument("paired_particle_closed_form: need d > 0, 0 <= distance <= d");
  const double R = 0.5 * diameter, a = 0.5 * centre_distance, L = R + a;
  const double R2 = R * R, R3 = R2 * R, R4 = R3 * R, R5 = R4 * R;
  const double a2 = a * a, a3 = a2 * a, a5 = a3 * a2;
  const double v_half = pi * (2.0 * R3 / 3.0 + R2 * a - a3 / 3.0);
  const double sxx_half = pi / 4.0 * (8.0 * R5 / 15.0 + R4 * a - 2.0 * R2 * a3 / 3.0 + a5 / 5.0);
  const double L3 = L * L * L, L4 = L3 * L, L5 = L4 * L;
  const double szz_half = pi * ((R2 - a2) * L3 / 3.0 + a * L4 / 2.0 - L5 / 5.0);
  PairedParticleClosedForm f;
  f.volume = 2.0 * v_half;
  f.mass = density * f.volume;
  f.axial_moment = density * 2.0 * (2.0 * sxx_half);
  f.transverse_moment = density * 2.0 * (sxx_half + szz_half);
  return f;
}

Clump paired_particle(double diameter, double centre_distance, double density) {
  const std::array<Eigen::Vector3d, 2> c = {Eigen::Vector3d(0, 0, -0.5 * centre_distance),
                                            Eigen::Vector3d(0, 0, 0.5 * centre_distance)};
  const std::array<double, 2> r = {0.5 * diameter, 0.5 * diameter};
  return Clump::from_spheres(c, r, density);
}

}  // namespace demkit::ref
