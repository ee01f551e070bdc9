// Mass properties of unions of spheres, surface-quadrature path (any number of overlapping
// spheres). See clump.hpp for the overview.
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

#include "reference/body/mass_moments.hpp"

#include <gsl/gsl_integration.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace demkit::ref::body_detail {

namespace {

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
    // Component c (order of Vec20) = its power of s and u times the azimuthal integral of its
    // trigonometric monomial J[trig[c]], since x = s cos φ, y = s sin φ, z = u.
    const double s2 = s * s, s3 = s2 * s, u2 = u * u;
    const std::array<double, 20> su = {1.0,    s,      s,  u,      s2,     s2,     s * u,
                                       s2,     s * u,  u2, s3,     s3,     s2 * u, s3,
                                       s2 * u, s * u2, s3, s2 * u, s * u2, u2 * u};
    static constexpr std::array<int, 20> trig = {0, 1, 2, 0, 3, 4, 1, 5, 2, 0,
                                                 6, 7, 3, 8, 4, 1, 9, 5, 2, 0};
    for (int c = 0; c < 20; ++c)
      out[c] = su[c] * J[trig[c]];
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

}  // namespace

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

}  // namespace demkit::ref::body_detail
