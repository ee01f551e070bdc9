// EEPA normal force (SPEC §1, paper eq. 4–7, 16). A stateless kernel: parameters, contact state
// and kinematics in, forces and the new state out. The state is kept as delta_p^n so that the
// hot path never takes a root; delta_p itself is delta_p_of(state, n).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "reference/contact/params.hpp"

namespace demkit::ref {

enum class Branch : std::uint8_t { free, load, unload, adhesive };

inline const char* branch_name(Branch b) {
  constexpr std::array<const char*, 4> names{"free", "load", "unload", "adhesive"};
  static_assert(names.size() == static_cast<std::size_t>(Branch::adhesive) + 1);
  const auto i = static_cast<std::size_t>(b);
  return i < names.size() ? names[i] : "free";
}

struct NormalState {
  double delta_p_n = 0.0;  // plastic overlap raised to n; 0 at first touch
};

struct NormalForce {
  double f_hys = 0.0;  // hysteretic spring force, N (positive repulsive)
  double f_nd = 0.0;   // dashpot force beta_n * delta_dot, N
  double f_n = 0.0;    // total normal force (after the limit_force clamp), N
  Branch branch = Branch::free;
};

inline double delta_p_of(const NormalState& s, double n) {
  return n == 1.0 ? s.delta_p_n : std::pow(s.delta_p_n, 1.0 / n);
}

// delta^n with the exponent-1 shortcut.
inline double pow_n(double delta, double n, bool is_one) {
  return is_one ? delta : std::pow(delta, n);
}

// The branch table of SPEC §1 on dn = delta^n and dc = delta^chi, written as selections: every
// branch is evaluated and one kept, so a vectorised caller (the solver's batched kernel) runs it
// across pairs without a data-dependent jump, and a scalar caller gets the same bits. Returns the
// hysteretic force; `dpn` is the plastic history delta_p^n, replaced by its new value.
struct Hysteresis {
  double f_hys;
  double delta_p_n;  // the new history
  Branch branch;
};
[[gnu::always_inline]] inline Hysteresis eepa_branches(const EepaCoeffs& c, double dpn, double dn,
                                                       double dc) {
  const double t = c.k2 * (dn - dpn);
  const double k1dn = c.k1 * dn;
  const double adh = c.kadh * dc;
  const bool load = t >= k1dn;
  const bool unload = !load & (t > -adh);
  const double f_load = c.f0 + k1dn, f_unload = c.f0 + t, f_adhesive = c.f0 - adh;
  const double s_load = c.lambda_p * dn, s_adhesive = dn + c.kadh_over_k2 * dc;
  return {load ? f_load : (unload ? f_unload : f_adhesive),
          load ? s_load : (unload ? dpn : s_adhesive),
          load ? Branch::load : (unload ? Branch::unload : Branch::adhesive)};
}

// The hysteretic part only (no dashpot): branch table of SPEC §1. Updates `s`.
// delta > 0 is required (the caller handles separation).
inline double eepa_hysteretic(const EepaCoeffs& c, NormalState& s, double delta, Branch& branch) {
  const double dn = pow_n(delta, c.n, c.n_is_one);
  const double dc = c.chi_is_n ? dn : std::pow(delta, c.chi);
  const Hysteresis h = eepa_branches(c, s.delta_p_n, dn, dc);
  s.delta_p_n = h.delta_p_n;
  branch = h.branch;
  return h.f_hys;
}

// ---- The EEPA law of one contact, written once for every caller -------------------------------
// The kernels below are the only copy of the normal force, its dashpot, the tension clamp and the
// Coulomb limit: the scalar contact_force() (law.hpp; the solver's scalar pair kernel, the walls'
// general path, the two-body drivers) and the solver's batched pair and wall passes (which run
// them across SIMD lanes) call them. They are written as selections (no data-dependent jump), so
// one form serves a lane loop and a scalar caller with the same bits.

// delta^n and delta^chi. Linear (n = chi = 1 known at compile time, the batched passes): delta
// itself, no test.
struct Powers {
  double dn;  // delta^n
  double dc;  // delta^chi
};
template <bool Linear = false>
[[gnu::always_inline]] inline Powers eepa_powers(const EepaCoeffs& c, double delta) {
  if constexpr (Linear) {
    return {delta, delta};
  } else {
    const double dn = pow_n(delta, c.n, c.n_is_one);
    return {dn, c.chi_is_n ? dn : std::pow(delta, c.chi)};
  }
}

// The dashpot coefficients of a contact of effective mass m* (sqrt_m = sqrt(m*)).
[[gnu::always_inline]] inline double eepa_beta_n(const EepaCoeffs& c, double sqrt_m) {
  return c.damping_n * sqrt_m;
}
[[gnu::always_inline]] inline double eepa_beta_t(const EepaCoeffs& c, double sqrt_m) {
  return c.damping_t * sqrt_m;
}

// limit_force (and a Hertz–Mindlin wall's clamp_tension): f_n = max(f_n, 0) when clamped.
// Lanes: as "f_n < floor ? 0 : f_n" with floor = 0 or -inf (never clamps), which GCC vectorises
// where the short-circuit form stops the batched wall loop from vectorising; the same values.
template <bool Lanes = false>
[[gnu::always_inline]] inline double clamp_tension(bool clamp, double f_n) {
  if constexpr (Lanes) {
    const double floor = clamp ? 0.0 : -std::numeric_limits<double>::infinity();
    return f_n < floor ? 0.0 : f_n;
  } else {
    return clamp && f_n < 0.0 ? 0.0 : f_n;
  }
}

// One step of the normal force: hysteretic spring (eepa_branches), dashpot beta_n * delta_dot,
// their sum clamped by c.clamp_tension. dpn: the plastic history delta_p^n before the step;
// p: eepa_powers(c, delta). delta <= 0 ends the contact (`apart`: zero forces, history back to 0,
// SPEC §1 "all its history is lost"). Lanes = false (one contact at a time): apart returns at
// once; Lanes = true (the batched passes): every lane computes both and selects. The same values
// either way.
struct NormalStep {
  double f_hys;      // hysteretic spring force (0 when apart)
  double f_nd;       // dashpot force (0 when apart)
  double f_n;        // total, clamped
  double delta_p_n;  // the new history
  Branch branch;
};
template <bool Lanes = false>
[[gnu::always_inline]] inline NormalStep eepa_normal_step(const EepaCoeffs& c, double beta_n,
                                                          double dpn, double delta, const Powers& p,
                                                          double delta_dot) {
  const NormalStep apart{0.0, 0.0, 0.0, 0.0, Branch::free};
  const bool inside = delta > 0.0;
  if constexpr (!Lanes) {
    if (!inside) return apart;
  }
  const Hysteresis h = eepa_branches(c, dpn, p.dn, p.dc);
  const double f_hys = inside ? h.f_hys : apart.f_hys;
  const double f_nd = inside ? beta_n * delta_dot : apart.f_nd;
  const double f_n = clamp_tension<Lanes>(c.clamp_tension, f_hys + f_nd);
  return {f_hys, f_nd, f_n, inside ? h.delta_p_n : apart.delta_p_n,
          inside ? h.branch : apart.branch};
}

// Coulomb limit of the tangential force (SPEC §2): eq13 = mu |f_hys + kadh delta^chi - f0|,
// total-normal = mu |f_n|, positive-normal = mu max(f_n, 0) (params.hpp). dc = delta^chi
// (eepa_powers; read by eq13 only). The batched passes pass a constant `limit`.
[[gnu::always_inline]] inline double coulomb_limit(const EepaCoeffs& c, FrictionLimit limit,
                                                   double f_n, double f_hys, double dc) {
  if (limit == FrictionLimit::total_normal) return c.mu * std::abs(f_n);
  if (limit == FrictionLimit::positive_normal) return c.mu * std::max(f_n, 0.0);
  return c.mu * std::abs(f_hys + c.kadh * dc - c.f0);
}

// Full normal force of one contact (eepa_normal_step on a NormalState). beta_n = c.damping_n *
// sqrt(m*). delta_dot > 0 while approaching. delta <= 0 ends the contact: forces are zero and the
// history is reset.
inline NormalForce eepa_normal(const EepaCoeffs& c, double beta_n, NormalState& s, double delta,
                               double delta_dot) {
  // The powers of a positive overlap only (the step does not read them when apart).
  const Powers p = delta > 0.0 ? eepa_powers(c, delta) : Powers{0.0, 0.0};
  const NormalStep r = eepa_normal_step(c, beta_n, s.delta_p_n, delta, p, delta_dot);
  s.delta_p_n = r.delta_p_n;
  return {r.f_hys, r.f_nd, r.f_n, r.branch};
}

// coulomb_limit() of a NormalForce at overlap delta (the law's own friction_limit choice).
inline double friction_limit(const EepaCoeffs& c, const NormalForce& f, double delta) {
  const bool eq13 = c.friction_limit == FrictionLimit::eq13;
  return coulomb_limit(c, c.friction_limit, f.f_n, f.f_hys, eq13 ? eepa_powers(c, delta).dc : 0.0);
}

}  // namespace demkit::ref
