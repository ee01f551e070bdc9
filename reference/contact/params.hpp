// EEPA and Hertz–Mindlin parameter sets of the reference solver (SPEC §1–4, names of §9).
// Plain data plus the derived coefficients the kernels use; validation lives in the input/ layer
// (user input) and in make_* below (programmer errors).
#pragma once

namespace demkit::ref {

// eq13 (the paper's eq. 13, SPEC default), total-normal (SPEC's variant: mu |f_n|), and
// positive-normal (mu max(f_n, 0): the paper's Fig. 22 text "fct <= mu Fn" read literally, a
// contact in net tension has no friction; not in SPEC, see cases/uniaxial/README.md).
enum class FrictionLimit { eq13, total_normal, positive_normal };

// SPEC §1–3 contact-law block between two particles.
struct EepaParams {
  double k1 = 0;    // virgin loading stiffness, N/m^n
  double k2 = 0;    // unloading/reloading stiffness, N/m^n, k2 >= k1
  double f0 = 0;    // constant pull-off, N, <= 0
  double kadh = 0;  // adhesive stiffness, N/m^chi, >= 0
  double n = 1;     // exponent of the elasto-plastic branches
  double chi = 1;   // exponent of the adhesive branch (default n)
  double e = 1;     // restitution parameter of the dashpots, (0, 1]
  double kt = 0;    // tangential stiffness, N/m (default 2/7 k1)
  double mu = 0;    // sliding friction coefficient
  double mu_r = 0;  // rolling friction coefficient
  FrictionLimit friction_limit = FrictionLimit::eq13;
  bool limit_force = false;  // LIGGGHTS-style fn = max(fn, 0) when f0 = kadh = 0
};

// Coefficients derived once from EepaParams. Dashpots scale with sqrt(m*), so the per-pair
// coefficient is damping_n * sqrt(m*) (and damping_t * sqrt(m*)).
struct EepaCoeffs {
  double k1, k2, f0, kadh, n, chi;
  double lambda_p;      // 1 - k1/k2 (eq. 16)
  double kadh_over_k2;  // adhesive-branch state update factor
  double damping_n;     // beta_n / sqrt(m*) = sqrt(4 k1 / (1 + (pi/ln e)^2))
  double damping_t;     // beta_t / sqrt(m*) = sqrt(4 kt / (1 + (pi/ln e)^2))
  double kt, mu, mu_r;
  FrictionLimit friction_limit;
  bool n_is_one;       // delta^n == delta: skip pow()
  bool chi_is_n;       // delta^chi == delta^n
  bool clamp_tension;  // limit_force && f0 == 0 && kadh == 0
};

EepaCoeffs make_eepa_coeffs(const EepaParams& p);

// sqrt(4 k / (1 + (pi/ln e)^2)); 0 for e = 1. Multiply by sqrt(m*) to get a dashpot coefficient.
double dashpot_factor(double k, double e);

// SPEC §4 particle–wall Hertz–Mindlin block.
struct HertzMindlinParams {
  double G = 1e7;         // particle shear modulus, Pa ([choice] default of SPEC §4)
  double nu = 0.3;        // particle Poisson ratio
  double G_wall = 1e10;   // wall shear modulus, Pa
  double nu_wall = 0.25;  // wall Poisson ratio
  double mu_wall = 0;     // wall friction coefficient
  double e = 1;           // restitution parameter
};

struct HertzMindlinCoeffs {
  double E_star;   // 1/E* = (1-nu_p^2)/E_p + (1-nu_w^2)/E_w
  double G_star;   // 1/G* = (2-nu_p)/G_p + (2-nu_w)/G_w
  double damping;  // 2 sqrt(5/6) |beta|, beta = ln e / sqrt(ln^2 e + pi^2)
  double mu_wall;
};

HertzMindlinCoeffs make_hertz_mindlin_coeffs(const HertzMindlinParams& p);

}  // namespace demkit::ref
