#include "reference/solver/dt_rules.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

namespace demkit::ref {
namespace {

using V3 = Eigen::Vector3d;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string num(double x) {
  std::ostringstream o;
  o.precision(6);
  o << x;
  return o.str();
}

struct LawStiffness {
  double k_normal, k_max, mass_star, mass;
  std::string name;
};

double reference_speed(const DemSystem& s, double extra_speed) {
  const auto& B = s.bodies;
  const auto& S = s.spheres;
  std::vector<double> reach(B.size(), 0.0);
  for (std::size_t i = 0; i < S.size(); ++i) {
    const std::uint32_t b = S.body[i];
    reach[b] = std::max(reach[b], (S.position[i] - B.position[b]).norm() + S.radius[i]);
  }
  double v = 1e-3;
  for (std::size_t b = 0; b < B.size(); ++b)
    v = std::max(v, B.velocity[b].norm() + B.omega[b].norm() * reach[b]);
  v = std::max(v, extra_speed);
  for (const auto& prog : s.walls.program)
    for (const auto& seg : prog)
      v = std::max(v, seg.velocity.norm());
  const double g = s.gravity.norm();
  if (g > 0 && S.size() > 0) {
    const V3 down = s.gravity / g;
    double lo = kInf, hi = -kInf;
    for (const auto& x : S.position) {
      lo = std::min(lo, x.dot(down));
      hi = std::max(hi, x.dot(down));
    }
    for (const auto& w : s.walls.geometry) {
      lo = std::min(lo, w.point.dot(down));
      hi = std::max(hi, w.point.dot(down));
    }
    v = std::max(v, std::sqrt(2 * g * (hi - lo)));
  }
  return v;
}

std::string pair_name(const DtRuleOptions& o, int T, int a, int b) {
  const auto ab = static_cast<std::size_t>(a * T + b);
  if (ab < o.pair_names.size()) return o.pair_names[ab];
  return "types (" + std::to_string(a) + ", " + std::to_string(b) + ")";
}

std::string wall_name(const DtRuleOptions& o, std::size_t w) {
  return w < o.wall_names.size() ? o.wall_names[w] : "walls[" + std::to_string(w) + "]";
}

std::vector<LawStiffness> law_stiffnesses(const DemSystem& s, const DtRuleOptions& o, double v) {
  std::vector<LawStiffness> out;
  const auto& B = s.bodies;
  double m_min = kInf;
  std::size_t free = 0;
  for (std::size_t b = 0; b < B.size(); ++b) {
    if (!std::isfinite(B.mass[b])) continue;
    ++free;
    m_min = std::min(m_min, B.mass[b]);
  }
  // Two free bodies of mass m_min give the smallest m* (a free body on a fixed one has m* = m).
  const double mstar_pair = free >= 2 ? 0.5 * m_min : m_min;
  const int T = s.types;
  if (o.pair_laws)
    for (int a = 0; a < T; ++a)
      for (int b = a; b < T; ++b) {
        if (s.pair_is_hertz_mindlin(static_cast<std::uint8_t>(a), static_cast<std::uint8_t>(b))) {
          // Hertz–Mindlin pair: stiffnesses at the Hertz peak overlap of the largest R* of the
          // two types (the stiffest contact) with the smallest m*.
          const HertzMindlinCoeffs& c = s.pair_law[static_cast<std::size_t>(a * T + b)].hm;
          const auto& SP = s.spheres;
          double ra = 0, rb = 0;
          for (std::size_t i = 0; i < SP.size(); ++i) {
            if (SP.type[i] == a) ra = std::max(ra, SP.radius[i]);
            if (SP.type[i] == b) rb = std::max(rb, SP.radius[i]);
          }
          if (!(ra > 0 && rb > 0)) continue;  // a type without spheres: never in contact
          const double Rs = ra * rb / (ra + rb);
          const double d = hertz_peak_overlap(c.E_star, Rs, mstar_pair, v);
          const double kn = 2 * c.E_star * std::sqrt(Rs * d), kt = 8 * c.G_star * std::sqrt(Rs * d);
          out.push_back({kn, std::max(kn, kt), mstar_pair, m_min, pair_name(o, T, a, b)});
          continue;
        }
        const EepaCoeffs& l =
            s.law(static_cast<std::uint8_t>(a), static_cast<std::uint8_t>(b)).eepa;
        const double d = std::pow((l.n + 1) * mstar_pair * v * v / (2 * l.k1), 1.0 / (l.n + 1));
        const double kn = l.n == 1.0 ? l.k2 : l.n * l.k2 * std::pow(d, l.n - 1);
        const double ka =
            l.kadh > 0 ? (l.chi == 1.0 ? l.kadh : l.chi * l.kadh * std::pow(d, l.chi - 1)) : 0.0;
        // [choice] the dt_factor rule takes the stiffest normal branch, max(k2, kadh), as the
        // uniaxial reader does (cases/uniaxial/README.md): SPEC's sqrt(m/k2) where kadh <= k2
        out.push_back(
            {std::max(kn, ka), std::max({kn, ka, l.kt}), mstar_pair, m_min, pair_name(o, T, a, b)});
      }
  const auto& W = s.walls;
  const auto& S = s.spheres;
  for (std::size_t w = 0; w < W.size(); ++w) {
    if (W.law[w].kind == LawKind::eepa) {  // linear spring–dashpot
      const EepaCoeffs& l = W.law[w].eepa;
      out.push_back({l.k2, std::max(l.k2, l.kt), m_min, m_min, wall_name(o, w)});
      continue;
    }
    const HertzMindlinCoeffs& c = W.law[w].hm;
    std::set<std::pair<double, double>> seen;
    for (std::size_t i = 0; i < S.size(); ++i) {
      const std::uint32_t b = S.body[i];
      if (!std::isfinite(B.mass[b])) continue;
      const double m = B.mass[b], r = S.radius[i];
      if (!seen.insert({m, r}).second) continue;
      const double d = hertz_peak_overlap(c.E_star, r, m, v);
      const double kn = 2 * c.E_star * std::sqrt(r * d), kt = 8 * c.G_star * std::sqrt(r * d);
      out.push_back({kn, std::max(kn, kt), m, m,
                     wall_name(o, w) + " with a body of mass " + num(m) + " kg, sphere radius " +
                         num(r) + " m"});
    }
  }
  return out;
}

}  // namespace

double hertz_peak_overlap(double E_star, double R, double m, double v) {
  return std::pow(15 * m * v * v / (16 * E_star * std::sqrt(R)), 0.4);
}

double DtLimits::dt_for_factor(double dt_factor) const {
  if (!(k_ref > 0) || !std::isfinite(m_min)) return std::numeric_limits<double>::quiet_NaN();
  return dt_factor * std::sqrt(m_min / k_ref);
}

DtLimits dt_limits(const DemSystem& s, const DtRuleOptions& opt) {
  DtLimits d;
  d.v_ref = reference_speed(s, opt.extra_speed);
  d.dt_unstable = kInf;
  d.dt_warn = kInf;
  d.m_min = kInf;
  for (std::size_t b = 0; b < s.bodies.size(); ++b)
    if (std::isfinite(s.bodies.mass[b])) d.m_min = std::min(d.m_min, s.bodies.mass[b]);
  for (const auto& l : law_stiffnesses(s, opt, d.v_ref)) {
    const double lim = std::sqrt(2 * l.mass_star / l.k_max);
    if (lim < d.dt_unstable) {
      d.dt_unstable = lim;
      d.limiting = l.name;
      d.unstable_rule = "sqrt(2 m*_min / k_max) = " + num(lim) +
                        " s (m*_min = " + num(l.mass_star) + " kg, k_max = " + num(l.k_max) +
                        " N/m from " + l.name + ")";
    }
    const double w = 0.3 * std::sqrt(l.mass / l.k_max);
    if (w < d.dt_warn) {
      d.dt_warn = w;
      d.warn_rule = "0.3 sqrt(m_min / k_max) = " + num(w) + " s (m_min = " + num(l.mass) +
                    " kg, k_max = " + num(l.k_max) + " N/m from " + l.name + ")";
    }
    d.k_ref = std::max(d.k_ref, l.k_normal);
  }
  return d;
}

}  // namespace demkit::ref
