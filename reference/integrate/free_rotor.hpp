// The NO_SQUISH free rotor on plain doubles, written once for the scalar integrator
// (rigid_body.cpp) and the solver's vectorised body pass (solver/engine/rigid_pass.cpp), so that
// both perform the same IEEE operations in the same order.
//
// Sub-step of the free rotor about body axis k by the angle θ = h L_k / I_k (L_k is constant
// during it). With (i, j) = (k+1, k+2) cyclic and c = cos θ, s = sin θ:
//   orientation   q ← q ⊗ (cos θ/2, sin θ/2 e_k)     (R(q) ← R(q) R_k(θ))
//   body momentum L_i ← c L_i + s L_j,  L_j ← -s L_i + c L_j   (L_b ← R_k(θ)ᵀ L_b)
// so L_world = R(q) L_b is unchanged. Written out for q = (w, v):
//   w' = w C - v_k S,  v_k' = v_k C + w S,  v_i' = v_i C + v_j S,  v_j' = v_j C - v_i S,
// C = cos θ/2, S = sin θ/2; cos θ and sin θ come from C and S by the double-angle formulas so
// the quaternion and the momentum see the same rounded angle.
//
// Lanes = true is the form for an `omp simd` loop: no libm call and no jump. Both polynomials
// below are evaluated and one is kept (the kept one is the scalar form's value, bit for bit).
// It must not see a half-angle beyond 1/4, where the scalar form calls std::sin: its caller
// checks the bound first (lanes_safe).
#pragma once

#include <cmath>

namespace demkit::ref::rotor {

// sin x and the versine 1 - cos x. Working with 1 - cos (not cos) matters: for the small
// angles of a DEM step cos x rounds to the same side of its true value step after step, and a
// rotation by (cos, sin) then changes |q| and |L| by a biased ~1e-16 per step (measured: a
// linear drift of |L_world| of ~2.5e-18 per step with std::cos). In the form a' = a - K a + S b
// the rounding error is relative to the small increment instead. For |x| <= 1/4 (half a radian
// per sub-step, far beyond a DEM step) Taylor polynomials through x^11 and x^12: the first
// omitted terms are below 2e-17 relative, i.e. within an ulp, and much cheaper than libm.
template <bool Lanes>
[[gnu::always_inline]] inline void sin_versine(double x, double& s, double& k) {
  if constexpr (!Lanes) {
    if (std::abs(x) > 0.25) {
      s = std::sin(x);
      const double h = std::sin(0.5 * x);
      k = 2.0 * h * h;
      return;
    }
  }
  const double x2 = x * x;
  // typical DEM step (|x| <= 0.01): omitted terms below 3e-20 relative
  const double s_short = x * (1.0 + x2 * (-1.0 / 6 + x2 * (1.0 / 120 + x2 * (-1.0 / 5040))));
  const double k_short = x2 * (0.5 + x2 * (-1.0 / 24 + x2 * (1.0 / 720 + x2 * (-1.0 / 40320))));
  if constexpr (!Lanes) {
    if (std::abs(x) <= 0.01) {
      s = s_short;
      k = k_short;
      return;
    }
  }
  const double s_long =
      x * (1.0 + x2 * (-1.0 / 6 +
                       x2 * (1.0 / 120 +
                             x2 * (-1.0 / 5040 + x2 * (1.0 / 362880 + x2 * (-1.0 / 39916800))))));
  const double k_long =
      x2 * (0.5 + x2 * (-1.0 / 24 +
                        x2 * (1.0 / 720 + x2 * (-1.0 / 40320 +
                                                x2 * (1.0 / 3628800 + x2 * (-1.0 / 479001600))))));
  if constexpr (Lanes) {
    const bool small = std::abs(x) <= 0.01;
    s = small ? s_short : s_long;
    k = small ? k_short : k_long;
  } else {
    s = s_long;
    k = k_long;
  }
}

// Rotation about body axis k by `angle`: q ← q ⊗ (cos θ/2, sin θ/2 e_k), L_b ← R_k(θ)ᵀ L_b,
// with C = cos θ/2 = 1 - K, S = sin θ/2, 1 - cos θ = 2 S², sin θ = 2 S C; (vk, vi, vj) and
// (Li, Lj) are the components k, k+1, k+2 (cyclic) of q's vector part and of L. Scalars by
// reference, not arrays: a loop under `omp simd` keeps a private array per lane in memory.
template <bool Lanes>
[[gnu::always_inline]] inline void rotate_about(double& w, double& vk, double& vi, double& vj,
                                                double& Li, double& Lj, double angle) {
  double S, K;
  sin_versine<Lanes>(0.5 * angle, S, K);
  const double w0 = w, vk0 = vk, vi0 = vi, vj0 = vj;
  w = w0 - K * w0 - S * vk0;
  vk = vk0 - K * vk0 + S * w0;
  vi = vi0 - K * vi0 + S * vj0;
  vj = vj0 - K * vj0 - S * vi0;
  const double vc = 2.0 * S * S, sn = 2.0 * S - 2.0 * S * K;
  const double Li0 = Li, Lj0 = Lj;
  Li = Li0 - vc * Li0 + sn * Lj0;
  Lj = Lj0 - vc * Lj0 - sn * Li0;
}

// One NO_SQUISH sub-step of length h: R3(h/2) R2(h/2) R1(h) R2(h/2) R3(h/2), on q = (w, x, y, z)
// and the body-frame momentum L (i0, i1, i2: the principal 1/I).
template <bool Lanes>
[[gnu::always_inline]] inline void rotor_substep(double& w, double& x, double& y, double& z,
                                                 double& L0, double& L1, double& L2, double i0,
                                                 double i1, double i2, double h) {
  const double hh = 0.5 * h;
  rotate_about<Lanes>(w, z, x, y, L0, L1, hh * L2 * i2);
  rotate_about<Lanes>(w, y, z, x, L2, L0, hh * L1 * i1);
  rotate_about<Lanes>(w, x, y, z, L1, L2, h * L0 * i0);
  rotate_about<Lanes>(w, y, z, x, L2, L0, hh * L1 * i1);
  rotate_about<Lanes>(w, z, x, y, L0, L1, hh * L2 * i2);
}

// Each factor is a unit quaternion, so |q| = 1 holds up to round-off, which random-walks
// (measured without correction: | |q| - 1 | = 2e-13 after 4e6 steps). A Newton step for 1/|q|
// whenever |q|² is off by more than 2 ulp keeps it at ~1e-16 indefinitely; it changes q by
// O(1e-16), not a projection of an O(Δt) error as in schemes that do not preserve the norm.
[[gnu::always_inline]] inline void renormalise(double& w, double& x, double& y, double& z) {
  const double n2 = w * w + x * x + y * y + z * z;
  const bool off = std::abs(n2 - 1.0) > 4.5e-16;
  const double f = off ? 1.5 - 0.5 * n2 : 1.0;  // q * 1 = q: the same bits as no step
  w *= f;
  x *= f;
  y *= f;
  z *= f;
}

// The free rotor for time dt in `substeps` sub-steps (the scalar form) ...
inline void free_rotor(double& w, double& x, double& y, double& z, double& L0, double& L1,
                       double& L2, double i0, double i1, double i2, double dt, int substeps) {
  const double h = dt / substeps;
  for (int n = 0; n < substeps; ++n)
    rotor_substep<false>(w, x, y, z, L0, L1, L2, i0, i1, i2, h);
  renormalise(w, x, y, z);
}

// ... and in one sub-step for a loop under `omp simd` (h = dt / 1 = dt), for a body that
// lanes_safe() accepted.
[[gnu::always_inline]] inline void free_rotor_lanes(double& w, double& x, double& y, double& z,
                                                    double& L0, double& L1, double& L2, double i0,
                                                    double i1, double i2, double dt) {
  rotor_substep<true>(w, x, y, z, L0, L1, L2, i0, i1, i2, dt);
  renormalise(w, x, y, z);
}

// Whether free_rotor_lanes() may take a body whose momentum before the kick has norm L_norm and
// whose torque has norm T_norm, for a kick of h_kick and a rotor over dt, max_inv: the largest
// principal 1/I. Each half-angle of a sub-step is 0.5 dt' |L_k| / I_k with dt' <= dt; the kick
// gives |L| <= L_norm + h_kick T_norm and the rotations keep |L| (up to round-off, ~1e-15), so
// 0.5 dt (L_norm + h_kick T_norm) max_inv <= 0.24 keeps every half-angle below 1/4. NaN or
// infinity: false (the scalar form then runs, as it always did).
[[gnu::always_inline]] inline bool lanes_safe(double L_norm, double T_norm, double max_inv,
                                              double h_kick, double dt) {
  return 0.5 * dt * (L_norm + h_kick * T_norm) * max_inv <= 0.24;
}

}  // namespace demkit::ref::rotor
