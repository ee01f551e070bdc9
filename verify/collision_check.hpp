// verify collision: a time-stepped code's head-on collision (restitution, contact time, max
// overlap at v0, step dt) against the oracle's exact/converged collision, within a tolerance
// sized by the error a correct time-stepped code makes at that dt for that law:
//
//   |e - e_o|              <= rtol e_o + C_e  theta_e
//   |tc - tc_o| / tc_o     <= rtol     + C_tc theta_tc
//   |dmax - dmax_o|/dmax_o <= rtol     + C_d  theta_d
//
//   theta_e  = s_e beta_n dt/m* + (s_e^2/e_o) (omega_k dt)^2 + |f0| dt/(m* v0)
//   theta_tc = dt/tc_o + (theta_e/e_o) min(1, m* e_o v0 / (tc_o f_exit))
//   theta_d  = (beta_n/m* + |f0|/(m* v0)) dt + (omega_k dt)^2
//
//   omega_k = sqrt(k_eff/m*), k_eff = max(n k2 dmax^(n-1), chi kadh dmax^(chi-1));
//   s_e     = the largest rebound speed of the oracle's collision / v0 (>= e_o): the scale of
//             the restitution that does not vanish when the plateau dissipates the rebound;
//   f_exit  = |f_n| at separation = |f0| + beta_n e_o v0 (0 under the limit_force clamp).
//
// (for a captured oracle, e_o = 0: s_e^2/e_o is taken as s_e and theta_tc is not used).
// Where each term comes from (a plain DEM step, plain_dem.hpp; the orders of the error of e
// measured on the grid of dt_study.hpp: p = 0.85-1.37 wherever beta_n or f0 act, 1.98-2.21
// without them):
// - the dashpot acts on a velocity half a step old (or predicted) and switches on/off with the
//   contact: first
//   order in beta_n dt/m*, on velocities of the size of the rebound, s_e v0. A plastic contact's
//   restitution is the small remainder of that rebound after the plateau's viscous loss
//   (v_exit = u - beta_n delta_p/m*, linear in u), so its error is relative to s_e, not to e_o
//   and not to 1 (k2/k1 = 3.5, e = 0.4: e_o = 0.0082, s_e = 0.30);
// - the spring and adhesive forces are sampled at order 2, as an energy error; where a
//   conservative pull (kadh, f0 on the adhesive branch) takes most of the rebound's energy,
//   e_o^2 = s_e^2 - W, the error of e is that of s_e amplified by s_e/e_o;
// - the pull-off f0 switches on/off inside a step: a kick |f0| dt/m* (first order, absolute);
// - the contact time counts whole steps (dt) and ends with a drift across the plateau whose
//   duration moves by de/e times at most the contact time, at most the drift's time constant
//   m* e_o v0/f_exit;
// - the max overlap moves with the touch kicks and the dashpot's lag (first order) and is
//   sampled once per step (order 2).
// C_e, C_tc, C_d are about twice the largest ratios |error| / theta of the measured study
// (verify/dt_study.hpp; the numbers are in CollisionTolerance).
//
// Near the capture velocity the outcome (stuck or rebound) is decided by the step: a stuck/rebound
// disagreement passes when |v0 - v_c| <= C_capture Omega dt v0, Omega = omega_k + beta_n/m* +
// |f0|/(m* v0) (the sum of the step's rates; a note when Omega dt > 0.3, outside the study).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "demkit/oracles/collision.hpp"
#include "demkit/oracles/law.hpp"

namespace demkit::verify {

struct CollisionClaim {
  double v0 = 0;           // m/s, approach speed at first touch
  double restitution = 0;  // 0 = the bodies stuck (captured)
  std::optional<double> contact_time, max_overlap, dt;
};

struct CollisionTolerance {
  double rtol = 1e-6;  // relative part (the whole tolerance when no dt is given)
  // Constants of the dt terms: about twice the largest ratios |error| / theta of the study
  // `demkit_verify_dt_study 4000 20 2024` (verify/tools/dt_study.cpp: 4000 random laws, 47 862
  // plain DEM collisions, both schemes of plain_dem.hpp, with sqrt(k_eff/m*) dt in [0.005, 0.2]
  // and Omega dt <= 0.3; its grid mode, `demkit_verify_dt_study grid`, stays below the same
  // maxima). Fresh seeds (test_collision.cpp) stay below them. docs/validating-your-code.md §4.
  double c_e = 3.0;   // largest |de| / theta_e: 1.41 (n = 1.5, limit_force, e_o = 0.0025)
  double c_tc = 2.0;  // largest |dtc|/tc / theta_tc: 0.94 (whole-step counting of an elastic pair)
  double c_d = 2.0;   // largest |ddmax|/dmax / theta_d: 0.98 (n = 1.5, limit_force)
  double c_capture = 1.0;  // capture band |v0 - v_c| <= c_capture Omega dt v0 (unchanged)
};

// The ingredients of the dt terms, from the oracle's collision (header comment).
struct StepScales {
  double omega = 0;          // Omega, 1/s (the range of the study; the capture band)
  double omega_k = 0;        // sqrt(k_eff/m*), 1/s
  double rate_damping = 0;   // beta_n/m*, 1/s
  double rate_pull_off = 0;  // |f0|/(m* v0), 1/s
  double e_scale = 0;        // s_e
  double exit_drift = 1;     // min(1, m* e_o v0 / (tc_o f_exit)); 1 when stuck or f_exit = 0
};

struct StepThetas {
  double e = 0, tc = 0, d = 0;  // theta_e, theta_tc, theta_d (0 without dt)
};

struct QuantityCheck {
  std::string name, unit;
  double claimed = 0, oracle = 0, tol = 0;
  bool pass = false;
};

struct CollisionVerdict {
  bool pass = false;
  oracles::CollisionResult oracle;
  bool claimed_stuck = false;
  StepScales scales;
  double rate = 0;   // Omega, 1/s
  double theta = 0;  // Omega dt (0 without dt)
  StepThetas thetas;
  std::vector<QuantityCheck> checks;
  std::vector<std::string> notes;
};

// The oracle's collision with the dense trajectory that s_e is read from.
oracles::CollisionResult judged_collision(const oracles::Law& law, double v0);

// Omega of the header comment, from the oracle's collision.
double step_rate(const oracles::Law& law, const oracles::CollisionResult& oracle, double v0);

// The scales of the header comment; `oracle` from judged_collision (s_e needs its trajectory).
StepScales step_scales(const oracles::Law& law, const oracles::CollisionResult& oracle, double v0);

// theta_e, theta_tc, theta_d at step dt (tc and e of a stuck oracle: theta_tc = 0).
StepThetas step_thetas(const StepScales& s, const oracles::CollisionResult& oracle, double dt);

CollisionVerdict judge_collision(const oracles::Law& law, const CollisionClaim& claim,
                                 const CollisionTolerance& tol = {});

}  // namespace demkit::verify
