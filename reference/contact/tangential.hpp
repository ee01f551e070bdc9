// Incremental tangential spring with dashpot and Coulomb cap (SPEC §2, paper eq. 8–13). Shared by
// the EEPA particle–particle law and the Hertz–Mindlin wall law (which passes its own St).
// Written once on Vec3 (the pair kernel's type); the Eigen overloads convert and call it, so
// every caller runs the same arithmetic.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "reference/contact/vec3.hpp"

namespace demkit::ref {

struct TangentialState {
  Eigen::Vector3d f_ts = Eigen::Vector3d::Zero();  // stored spring force on body i, N
};

struct TangentialForce {
  Eigen::Vector3d f_t = Eigen::Vector3d::Zero();  // total tangential force on body i, N
  bool sliding = false;
};

// Both functions below are templates over the vector type: Vec3 for the solver's kernels (the
// batched one runs them across pairs), Eigen::Vector3d for one contact at a time (walls, the
// two-body drivers), where Eigen's packed x-y arithmetic is cheaper. dot() and norm2() sum
// left to right for both types, so the two give the same bits.

// Rotate the stored spring into the tangent plane of the new normal: remove its normal
// component, then rescale to the previous magnitude ([choice] R of SPEC §2). A zero spring stays
// as it is; a spring along the normal becomes zero. Lanes: as selections (no jump), for the
// batched kernel; otherwise with early returns. The same arithmetic either way.
template <bool Lanes = false, class V>
[[gnu::always_inline]] inline V project_spring(const V& f, const V& normal) {
  const double mag2 = norm2(f);
  if constexpr (!Lanes) {
    if (mag2 == 0.0) return f;
  }
  const V p = f - dot(f, normal) * normal;
  const double pmag2 = norm2(p);
  if constexpr (!Lanes) {
    if (pmag2 == 0.0) return V::Zero();
  }
  const V scaled = p * std::sqrt(mag2 / pmag2);
  if constexpr (Lanes)
    return select(mag2 == 0.0, f, select(pmag2 == 0.0, V(V::Zero()), scaled));
  else
    return scaled;
}

// f_ts: the stored spring, replaced by the new one; v_t: tangential relative velocity of body i
// with respect to body j at the contact point; kt: spring stiffness (N/m); beta_t: dashpot
// coefficient (N s/m); fct: Coulomb limit (N). Returns whether it slides and sets f_t, the total
// tangential force on body i. Sliding (|spring| > fct, tested without a root): the spring is
// capped at fct and is the whole force; sticking: spring plus dashpot. Lanes = false (one
// contact at a time): the root is taken only when sliding; Lanes = true (the batched kernel):
// both outcomes are computed and one selected. The same arithmetic either way.
template <bool Lanes = false, class V>
[[gnu::always_inline]] inline bool tangential_step(double kt, double beta_t, double fct, V& f_ts,
                                                   const V& normal, const V& v_t, double dt,
                                                   V& f_t) {
  const V r = project_spring<Lanes>(f_ts, normal) - (kt * dt) * v_t;
  const double mag2 = norm2(r);
  const bool slide = mag2 > fct * fct;
  if constexpr (Lanes) {
    const V capped = r * (fct / std::sqrt(mag2));
    const V stuck = r - beta_t * v_t;
    f_ts = select(slide, capped, r);
    f_t = select(slide, capped, stuck);
  } else if (slide) {
    f_ts = r * (fct / std::sqrt(mag2));
    f_t = f_ts;
  } else {
    f_ts = r;
    f_t = r - beta_t * v_t;
  }
  return slide;
}

[[gnu::always_inline]] inline TangentialForce
tangential_force(double kt, double beta_t, double fct, TangentialState& s,
                 const Eigen::Vector3d& normal, const Eigen::Vector3d& v_t, double dt) {
  TangentialForce r;
  r.sliding = tangential_step(kt, beta_t, fct, s.f_ts, normal, v_t, dt, r.f_t);
  return r;
}

}  // namespace demkit::ref
