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

// Both functions below are written as selections (no data-dependent jump) so that the solver's
// batched kernel runs them across pairs; a scalar caller gets the same bits.

// Rotate the stored spring into the tangent plane of the new normal: remove its normal
// component, then rescale to the previous magnitude ([choice] R of SPEC §2). A zero spring stays
// as it is; a spring along the normal becomes zero.
[[gnu::always_inline]] inline Vec3 project_spring(const Vec3& f, const Vec3& normal) {
  const double mag2 = norm2(f);
  const Vec3 p = f - dot(f, normal) * normal;
  const double pmag2 = norm2(p);
  const Vec3 scaled = p * std::sqrt(mag2 / pmag2);
  const bool keep = mag2 == 0.0, zero = pmag2 == 0.0;
  return {keep ? f.x : (zero ? 0.0 : scaled.x), keep ? f.y : (zero ? 0.0 : scaled.y),
          keep ? f.z : (zero ? 0.0 : scaled.z)};
}

[[gnu::always_inline]] inline Eigen::Vector3d project_spring(const Eigen::Vector3d& f,
                                                             const Eigen::Vector3d& normal) {
  return project_spring(Vec3(f), Vec3(normal)).eigen();
}

struct TangentialStep {
  Vec3 f_ts;  // the new stored spring
  Vec3 f_t;   // the total tangential force on body i
  bool sliding;
};

// f_ts: the stored spring; v_t: tangential relative velocity of body i with respect to body j at
// the contact point; kt: spring stiffness (N/m); beta_t: dashpot coefficient (N s/m); fct:
// Coulomb limit (N). Sliding (|spring| > fct, tested without a root): the spring is capped at fct
// and is the whole force; sticking: spring plus dashpot.
[[gnu::always_inline]] inline TangentialStep tangential_step(double kt, double beta_t, double fct,
                                                             const Vec3& f_ts, const Vec3& normal,
                                                             const Vec3& v_t, double dt) {
  const Vec3 r = project_spring(f_ts, normal) - (kt * dt) * v_t;
  const double mag2 = norm2(r);
  const bool slide = mag2 > fct * fct;
  const Vec3 capped = r * (fct / std::sqrt(mag2));
  const Vec3 stick = r - beta_t * v_t;
  return {{slide ? capped.x : r.x, slide ? capped.y : r.y, slide ? capped.z : r.z},
          {slide ? capped.x : stick.x, slide ? capped.y : stick.y, slide ? capped.z : stick.z},
          slide};
}

[[gnu::always_inline]] inline TangentialForce
tangential_force(double kt, double beta_t, double fct, TangentialState& s,
                 const Eigen::Vector3d& normal, const Eigen::Vector3d& v_t, double dt) {
  const TangentialStep st =
      tangential_step(kt, beta_t, fct, Vec3(s.f_ts), Vec3(normal), Vec3(v_t), dt);
  s.f_ts = st.f_ts.eigen();
  TangentialForce r;
  r.f_t = st.f_t.eigen();
  r.sliding = st.sliding;
  return r;
}

}  // namespace demkit::ref
