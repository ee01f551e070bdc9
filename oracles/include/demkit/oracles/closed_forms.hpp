// demkit oracles — closed forms of SPEC §8 and §2–§4.
#pragma once

#include "demkit/oracles/collision.hpp"
#include "demkit/oracles/law.hpp"

namespace demkit::oracles {

// ---- linear spring–dashpot (SPEC §1, §8) -------------------------------------------------
/// zeta = -ln e / sqrt(ln^2 e + pi^2).
double linear_damping_ratio(double e);
/// pi / sqrt(k/m* - (beta/2m*)^2), beta = sqrt(4 m* k / (1 + (pi/ln e)^2)).
double linear_contact_time(double k, double mass_star, double e);

/// Full closed-form impact of the linear spring–dashpot (viscous tension allowed).
struct LinearImpact {
  double restitution, contact_time, max_overlap, max_force;
};
LinearImpact linear_impact(double k, double mass_star, double e, double v0);

// ---- elasto-plastic ----------------------------------------------------------------------
/// Walton–Braun: sqrt(k1/k2) (n = 1, no damping, no adhesion).
double walton_braun_restitution(double k1, double k2);
/// Undamped energy enclosed by virgin loading 0 -> delta_max followed by unloading to 0 along
/// the k2 line and the adhesive branch (any n, chi; closed-form integrals, delta_min by root).
double cycle_dissipation(const Law& law, double delta_max);

// ---- Hertz / Hertz–Mindlin (SPEC §4, §8) --------------------------------------------------
struct HertzImpact {
  double max_overlap, max_force, contact_time;
};
/// Undamped Hertz impact, F = (4/3) E* sqrt(R*) delta^1.5; exact contact time.
HertzImpact hertz_impact(double E_star, double R_star, double mass_star, double v0);
/// tc / (m*^2/(R* E*^2 v0))^(1/5) = 2 (15/16)^(2/5) sqrt(pi) Gamma(7/5)/Gamma(9/10) = 2.8683...
double hertz_contact_time_coefficient();
/// 1/E* = (1-nu1^2)/E1 + (1-nu2^2)/E2.
double effective_youngs_modulus(double E1, double nu1, double E2, double nu2);
/// 1/G* = (2-nu1)/G1 + (2-nu2)/G2.
double effective_shear_modulus(double G1, double nu1, double G2, double nu2);
/// E = 2 G (1 + nu).
double youngs_modulus(double G, double nu);
/// Damped Hertz–Mindlin normal wall impact (SPEC §4) by Boost.Odeint:
///   m* delta'' = -(4/3) E* sqrt(R* delta) delta - 2 sqrt(5/6) |beta| sqrt(Sn m*) delta',
///   Sn = 2 E* sqrt(R* delta), beta = ln e / sqrt(ln^2 e + pi^2); viscous tension allowed
///   (eq. taken literally), contact ends at delta = 0.
CollisionResult hertz_mindlin_collision(double E_star, double R_star, double mass_star, double e,
                                        double v0, const CollisionOptions& opt = {});

// ---- tangential stick–slip under a constant normal overlap (SPEC §2) ----------------------
enum class FrictionLimit { eq13, total_normal, positive_normal };
/// "eq13", "total-normal", "positive-normal"
const char* friction_limit_name(FrictionLimit) noexcept;

/// eq13: mu |f_hys + kadh delta^chi - f0|;  total_normal: mu |f_n|;  positive_normal:
/// mu max(f_n, 0) (no friction in net tension: the paper's "fct <= mu Fn" of Fig. 22 read
/// literally; a kit variant beyond SPEC).
double friction_limit(const Law& law, double mu, double f_hys, double delta, double f_n,
                      FrictionLimit which);

struct StickSlip {
  double limit;          ///< f_ct (N)
  double slip_onset;     ///< tangential displacement where kt s reaches f_ct (m)
  double sliding_force;  ///< |f_t| while sliding (= f_ct, no dashpot) (N)
};
/// Normal overlap held constant (delta' = 0, so f_n = f_hys); spring kt loaded monotonically.
StickSlip stick_slip(const Law& law, double kt, double mu, double f_hys, double delta,
                     FrictionLimit which);
/// Tangential force along a monotonic prescribed displacement s from a relaxed spring, with a
/// constant tangential velocity v_t and dashpot beta_t while sticking:
///   f_t = -(kt s + beta_t v_t) while kt |s| <= f_ct, else -f_ct sign(s).
double stick_slip_force(const StickSlip& ss, double kt, double s, double beta_t = 0,
                        double v_t = 0);
/// beta_t = sqrt(4 m* kt / (1 + (pi / ln e)^2)) (eq. 11, 12).
double tangential_damping_coefficient(const Law& law, double kt);

// ---- rolling spin-down (SPEC §3) ---------------------------------------------------------
struct RollingSpinDown {
  double torque;         ///< mu_r |f_hys| R (N m)
  double time_to_rest;   ///< I |w0| / torque (s); +inf for zero torque
  double angle_to_rest;  ///< w0 t_rest / 2 (rad, signed)
  double inertia;        ///< I (kg m^2)
  double w0;             ///< initial spin (rad/s, signed)
  /// spin at time t >= 0: w0 - sign(w0) torque t / I until rest, 0 afterwards.
  double spin(double t) const;
};
RollingSpinDown rolling_spin_down(double mu_r, double f_hys, double R, double inertia, double w0);

}  // namespace demkit::oracles
