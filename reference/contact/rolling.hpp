// Rolling friction: EDEM's constant directional torque (SPEC §3, paper eq. 14).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace demkit::ref {

// Torque on one body of a contact: -mu_r |f_hys| R omega_hat, R the distance from the contact
// point to the body's centre of mass, omega_hat its own spin direction (0 when it does not spin).
// [choice] No reversal within a step: the magnitude is capped at tau_stop, the torque that brings
// the spin to zero in exactly one step (see rolling_stop_torque).
inline Eigen::Vector3d rolling_torque(double mu_r, double f_hys, double R,
                                      const Eigen::Vector3d& omega, double tau_stop) {
  const double w = omega.norm();
  if (w == 0.0 || mu_r == 0.0) return Eigen::Vector3d::Zero();
  const double tau = std::min(mu_r * std::abs(f_hys) * R, tau_stop);
  return (-tau / w) * omega;
}

// Torque magnitude along -omega_hat that stops a spin |omega| in one step dt, for a body whose
// moment of inertia about the spin axis is I_axis (omega_hat^T I omega_hat).
inline double rolling_stop_torque(double I_axis, double omega_mag, double dt) {
  return I_axis * omega_mag / dt;
}

// The same for a rigid body with principal moments 1/inv_inertia spinning at omega_body (its
// spin in the principal frame): a torque tau along -omega_hat changes the spin by
// -tau dt I^-1 omega_hat, whose component along omega_hat is -tau dt omega_hat^T I^-1 omega_hat;
// it brings that component to zero for tau = |omega| / (dt omega_hat^T I^-1 omega_hat). For a spin
// about a principal axis this is I_axis |omega| / dt. (The largest principal moment in its place
// lets a spin about a smaller axis reverse and grow step after step.)
inline double rolling_stop_torque_rigid(const Eigen::Vector3d& omega_body,
                                        const Eigen::Vector3d& inv_inertia, double dt) {
  const double w2 = omega_body.squaredNorm();
  if (w2 == 0.0) return 0.0;
  const double d = omega_body.cwiseAbs2().dot(inv_inertia);  // |omega|^2 omega_hat^T I^-1 omega_hat
  return w2 * std::sqrt(w2) / (dt * d);
}

}  // namespace demkit::ref
