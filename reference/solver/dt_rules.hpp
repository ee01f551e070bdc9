// Time step rules (SPEC §5) for any DemSystem, built from a scene file or in code. For every law
// the rules take an effective stiffness k and the mass m* it acts on: pair laws
// k = max(n k2 d^(n-1), chi kadh d^(chi-1), kt) with m* = m_min/2 (m_min if fewer than two free
// bodies); Hertz–Mindlin pair laws k = max(2 E* sqrt(R* d), 8 G* sqrt(R* d)) at the largest R* of
// the two types; linear walls k = max(k2, kt), m* = m_min; Hertz–Mindlin walls the same Hertz
// form for every distinct (mass, sphere radius) of the free bodies, m* = body mass. d is the peak
// overlap of an impact at the reference speed v_ref = the largest of the bodies' initial speeds
// (spin included), the walls' programmed speeds, DtRuleOptions::extra_speed and sqrt(2 g H) (H the
// extent of the system along g), at least 1e-3 m/s. Then, with the minimum over the laws,
//   unstable  dt > sqrt(2 m*_min / k_max),
//   warn      dt > 0.3 sqrt(m_min / k_max),
// and a dt_factor means dt = dt_factor sqrt(m_min / k_ref), k_ref the largest effective normal
// stiffness of the loaded branches, unloading and adhesive (max(k2, kadh) for n = chi = 1: SPEC's
// sqrt(m/k2) where kadh <= k2). Fixed bodies (infinite mass) count
// only through their speed.
#pragma once

#include <string>
#include <vector>

#include "reference/solver/system.hpp"

namespace demkit::ref {

struct DtRuleOptions {
  bool pair_laws = true;  // false: the system has no pair law (its bodies never touch)
  // Names of the laws in the messages: per type pair (types x types) and per wall. Empty: the
  // rules name them "types (a, b)" and "walls[i]".
  std::vector<std::string> pair_names, wall_names;
  double extra_speed = 0;  // m/s: speeds the system does not hold (fixed bodies' programs)
};

struct DtLimits {
  double v_ref = 0;           // reference impact speed of the nonlinear laws, m/s
  double m_min = 0;           // smallest finite body mass, kg (inf: none)
  double k_ref = 0;           // stiffness of the dt_factor rule, N/m (0: no law)
  double dt_unstable = 0;     // sqrt(2 m*_min / k_max): larger is unstable
  double dt_warn = 0;         // 0.3 sqrt(m_min / k_max): larger loses accuracy
  std::string limiting;       // the law that sets dt_unstable
  std::string unstable_rule;  // "sqrt(2 m*_min / k_max) = .. s (m*_min = .., k_max = .. from ..)"
  std::string warn_rule;      // "0.3 sqrt(m_min / k_max) = .. s (...)"
  // dt_factor sqrt(m_min / k_ref); NaN without a law or a finite mass.
  double dt_for_factor(double dt_factor) const;
};

DtLimits dt_limits(const DemSystem& s, const DtRuleOptions& opt = {});

// Hertz impact peak overlap (15 m v^2 / (16 E* sqrt(R)))^(2/5).
double hertz_peak_overlap(double E_star, double R, double m, double v);

}  // namespace demkit::ref
