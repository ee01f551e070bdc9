// EEPA normal force (SPEC §1, paper eq. 4–7, 16). A stateless kernel: parameters, contact state
// and kinematics in, forces and the new state out. The state is kept as delta_p^n so that the
// hot path never takes a root; delta_p itself is delta_p_of(state, n).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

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

// Full normal force. beta_n = c.damping_n * sqrt(m*). delta_dot > 0 while approaching.
// delta <= 0 ends the contact: forces are zero and the history is reset.
inline NormalForce eepa_normal(const EepaCoeffs& c, double beta_n, NormalState& s, double delta,
                               double delta_dot) {
  NormalForce r;
  if (!(delta > 0.0)) {
    s = NormalState{};
    return r;
  }
  r.f_hys = eepa_hysteretic(c, s, delta, r.branch);
  r.f_nd = beta_n * delta_dot;
  r.f_n = r.f_hys + r.f_nd;
  if (c.clamp_tension && r.f_n < 0.0) r.f_n = 0.0;
  return r;
}

// Coulomb limit of the tangential force (SPEC §2): eq13 = mu |f_hys + kadh delta^chi - f0|,
// total-normal = mu |f_n|.
inline double friction_limit(const EepaCoeffs& c, const NormalForce& f, double delta) {
  if (c.friction_limit == FrictionLimit::total_normal) return c.mu * std::abs(f.f_n);
  const double dc = c.chi_is_n ? pow_n(delta, c.n, c.n_is_one) : std::pow(delta, c.chi);
  return c.mu * std::abs(f.f_hys + c.kadh * dc - c.f0);
}

}  // namespace demkit::ref
