// Rolling friction: EDEM's constant directional torque (SPEC §3, paper eq. 14), with its
// no-reversal cap. The only copy of the rolling torque and of the caps: the solver's scalar and
// batched pair passes, the walls' general path and the per-body passes (which compute the cap of
// every body) call these. Templates over the vector type (Vec3 for the solver's kernels, Eigen
// for one contact at a time: dot() and norm2() sum left to right for both, so the two give the
// same bits) and, as tangential_step, over Lanes: selections instead of early returns.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "reference/contact/vec3.hpp"

namespace demkit::ref {

// Torque on one body of a contact: -mu_r |f_hys| R omega_hat, R the distance from the contact
// point to the body's centre of mass, omega_hat its own spin direction (0 when it does not spin).
// [choice] No reversal within a step: the magnitude is capped at tau_stop, the torque that brings
// the spin to zero in exactly one step (see rolling_stop_torque).
template <bool Lanes = false, class V>
requires std::is_same_v<V, Vec3> || std::is_same_v<V, Eigen::Vector3d>
[[gnu::always_inline]] inline V rolling_torque(double mu_r, double f_hys, double R, const V& omega,
                                               double tau_stop) {
  const double w = std::sqrt(norm2(omega));
  const bool none = w == 0.0 || mu_r == 0.0;
  if constexpr (!Lanes) {
    if (none) return V::Zero();
  }
  const double tau = std::min(mu_r * std::abs(f_hys) * R, tau_stop);
  const V t = (-tau / w) * omega;
  if constexpr (Lanes)
    return select(none, V(V::Zero()), t);
  else
    return t;
}

// Eigen expressions (a Zero(), a sum) as a vector.
[[gnu::always_inline]] inline Eigen::Vector3d
rolling_torque(double mu_r, double f_hys, double R, const Eigen::Vector3d& omega, double tau_stop) {
  return rolling_torque<false, Eigen::Vector3d>(mu_r, f_hys, R, omega, tau_stop);
}

// Torque magnitude along -omega_hat that stops a spin |omega| in one step dt, for a body whose
// moment of inertia about the spin axis is I_axis (omega_hat^T I omega_hat).
[[gnu::always_inline]] inline double rolling_stop_torque(double I_axis, double omega_mag,
                                                         double dt) {
  return I_axis * omega_mag / dt;
}

// The same for a rigid body with principal moments 1/inv_inertia spinning at omega_body (its
// spin in the principal frame): a torque tau along -omega_hat changes the spin by
// -tau dt I^-1 omega_hat, whose component along omega_hat is -tau dt omega_hat^T I^-1 omega_hat;
// it brings that component to zero for tau = |omega| / (dt omega_hat^T I^-1 omega_hat). For a spin
// about a principal axis this is I_axis |omega| / dt. (The largest principal moment in its place
// lets a spin about a smaller axis reverse and grow step after step.) 0 for a body at rest.
template <bool Lanes = false>
[[gnu::always_inline]] inline double rolling_stop_torque_rigid(const Vec3& omega_body,
                                                               const Vec3& inv_inertia, double dt) {
  const double w2 = norm2(omega_body);
  if constexpr (!Lanes) {
    if (w2 == 0.0) return 0.0;
  }
  const Vec3 w_sq{omega_body.x * omega_body.x, omega_body.y * omega_body.y,
                  omega_body.z * omega_body.z};
  const double d = dot(w_sq, inv_inertia);  // |omega|^2 omega_hat^T I^-1 omega_hat
  const double tau = w2 * std::sqrt(w2) / (dt * d);
  if constexpr (Lanes)
    return w2 == 0.0 ? 0.0 : tau;
  else
    return tau;
}
template <bool Lanes = false>
[[gnu::always_inline]] inline double rolling_stop_torque_rigid(const Eigen::Vector3d& omega_body,
                                                               const Eigen::Vector3d& inv_inertia,
                                                               double dt) {
  return rolling_stop_torque_rigid<Lanes>(Vec3(omega_body), Vec3(inv_inertia), dt);
}

}  // namespace demkit::ref
