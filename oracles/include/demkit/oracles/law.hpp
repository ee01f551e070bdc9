// demkit oracles — the EEPA law parameters (SPEC §1) and small helpers.
//
// Independent derivation of SPEC; never includes or links reference/.
#pragma once

#include <limits>

namespace demkit::oracles {

/// Branch of the EEPA force–overlap law (SPEC §1 table). `free` = no contact (delta <= 0).
enum class Branch { free, load, unload, adhesive };

/// "free", "load", "unload", "adhesive".
const char* branch_name(Branch b) noexcept;

/// SPEC §1 parameters, SI units (k1, k2, kadh in N/m^n resp. N/m^chi).
/// `chi` is the exponent of the adhesive branch; a NaN (the default) means "same as n".
struct Law {
  double k1 = 0;
  double k2 = 0;
  double f0 = 0;    ///< constant pull-off, <= 0 (attractive)
  double kadh = 0;  ///< adhesive stiffness, >= 0
  double n = 1;
  double chi = std::numeric_limits<double>::quiet_NaN();  ///< NaN: chi = n
  double e = 1;              ///< restitution parameter of the dashpot, in (0, 1]
  bool limit_force = false;  ///< LIGGGHTS variant: fn = max(fn, 0) when f0 = kadh = 0
  double mass_star = 0;      ///< reduced mass m* (kg), needed for damping / collisions
};

/// The adhesive exponent actually used: chi, or n when chi is NaN.
double chi_of(const Law& law) noexcept;

/// Contact plasticity lambda_p = 1 - k1/k2 (eq. 16).
double lambda_p(const Law& law) noexcept;

/// True when the `limit_force` clamp fn = max(fn, 0) is in force (limit_force && f0 == 0 && kadh ==
/// 0).
bool clamp_active(const Law& law) noexcept;

/// Throws std::invalid_argument unless k1 > 0, k2 >= k1, f0 <= 0, kadh >= 0, n > 0, chi > 0,
/// 0 < e <= 1, all finite; with need_mass also mass_star > 0.
void validate(const Law& law, bool need_mass = false);

/// beta_n = sqrt(4 m* k1 / (1 + (pi / ln e)^2)) (eq. 7), 0 for e = 1. For n != 1, k1 is taken
/// as its number in N/m^n (SPEC §1 [choice]).
double damping_coefficient(const Law& law);

/// Hysteretic force of a given branch at overlap delta with plastic overlap delta_p
/// (not ^n); the branch formula is applied as written, the table condition is not checked.
/// Branch::free gives 0.
double branch_force(const Law& law, Branch b, double delta, double delta_p);

/// Overlap where the k2 line through delta_p meets the adhesive branch:
/// k2 (delta^n - delta_p^n) = -kadh delta^chi. For chi = n: delta_min^n = delta_p^n k2/(k2+kadh);
/// otherwise the unique root in (0, delta_p] (GSL Brent). Returns 0 for delta_p = 0.
double delta_min(const Law& law, double delta_p);

}  // namespace demkit::oracles
