// Incremental tangential spring with dashpot and Coulomb cap (SPEC §2, paper eq. 8–13). Shared by
// the EEPA particle–particle law and the Hertz–Mindlin wall law (which passes its own St).
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace demkit::ref {

struct TangentialState {
  Eigen::Vector3d f_ts = Eigen::Vector3d::Zero();  // stored spring force on body i, N
};

struct TangentialForce {
  Eigen::Vector3d f_t = Eigen::Vector3d::Zero();  // total tangential force on body i, N
  bool sliding = false;
};

// Rotate the stored spring into the tangent plane of the new normal: remove its normal
// component, then rescale to the previous magnitude ([choice] R of SPEC §2).
[[gnu::always_inline]] inline Eigen::Vector3d project_spring(const Eigen::Vector3d& f,
                                                             const Eigen::Vector3d& normal) {
  const double mag2 = f.squaredNorm();
  if (mag2 == 0.0) return f;
  Eigen::Vector3d p = f - f.dot(normal) * normal;
  const double pmag2 = p.squaredNorm();
  if (pmag2 == 0.0) return Eigen::Vector3d::Zero();
  return p * std::sqrt(mag2 / pmag2);
}

// v_t: tangential relative velocity of body i with respect to body j at the contact point.
// kt: spring stiffness (N/m); beta_t: dashpot coefficient (N s/m); fct: Coulomb limit (N).
[[gnu::always_inline]] inline TangentialForce
tangential_force(double kt, double beta_t, double fct, TangentialState& s,
                 const Eigen::Vector3d& normal, const Eigen::Vector3d& v_t, double dt) {
  TangentialForce r;
  s.f_ts = project_spring(s.f_ts, normal) - kt * dt * v_t;
  const double mag2 = s.f_ts.squaredNorm();
  if (mag2 > fct * fct) {  // |f_ts| > fct without a root on the sticking path
    s.f_ts *= fct / std::sqrt(mag2);
    r.f_t = s.f_ts;
    r.sliding = true;
  } else {
    r.f_t = s.f_ts - beta_t * v_t;
  }
  return r;
}

}  // namespace demkit::ref
