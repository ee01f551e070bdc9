// Particle–wall contact force: the kinematics of a sphere touching a wall, on top of the one
// contact law of reference/contact/law.hpp (Hertz–Mindlin, SPEC §4, or the linear
// spring–dashpot). Inline, no allocation, no exception.
//
// Kinematics. v_centre is the velocity of the material point at the sphere centre (for a clump
// sphere: v_body + omega x (x_sphere - x_com)), omega the body spin. The sphere's velocity at the
// contact point is v_c = v_centre + omega x arm with arm = point - x = -(r - delta) normal (see
// wall_geometry.hpp). Relative velocity v_rel = v_c - v_wall; the wall is an infinite mass, so
// m* = the body mass and R* = the sphere radius.
//
// Forces on the sphere: `force` (the wall receives -force). Torque about the sphere centre:
// arm x (the tangential force) for Hertz–Mindlin; arm x (the whole force) for the linear law
// (its normal part has no moment up to round-off; kept as written so that the throughput bed's
// trajectory stays bitwise the same). A solver adds (x_sphere - x_com) x force for the torque about
// a clump's centre of mass.
//
// Rolling friction (WallLaw::mu_r > 0): the constant directional torque -mu_r |F_elastic| R
// omega_hat of SPEC §3 with R = `rolling_arm`, the distance from the contact point to the body's
// centre of mass (r - delta for a lone sphere, the default when rolling_arm < 0; for a clump
// sphere |x_sphere - x_com + arm|), capped at `tau_stop` (rolling_stop_torque: the spin may not
// reverse within a step; default no cap). The couple acts along the spin `rolling_omega` (default
// `omega`): the solver passes the body's spin at the force evaluation, as for pair contacts, while
// the dashpots see the predicted spin.
//
// [choice] Viscous tension: the literal SPEC §4 formulas let the dashpot pull at the end of a
// damped rebound (f_n < 0 while delta > 0). That is the default (as the two-body driver
// collide_hertz does); WallLaw::clamp_tension = true gives f_n = max(f_n, 0) ("no adhesion with
// geometry" read strictly). Results must say which was used.
//
// A call with !g.touching returns zero force and resets the tangential history (the contact
// ended: SPEC §1 "all its history is lost").
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <limits>

#include "reference/contact/kinematics.hpp"
#include "reference/contact/law.hpp"
#include "reference/walls/wall_geometry.hpp"

namespace demkit::ref {

struct WallForce {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // on the sphere, N (wall receives -force)
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // on the sphere about its centre, N m
  double f_n = 0.0;    // normal force applied (after clamp_tension), N, + repulsive
  double f_hys = 0.0;  // elastic (Hertz) or spring (linear) part of the normal force, N
  bool sliding = false;
};

// Tangential = false: the caller knows the law has no tangential force (then `history` is not
// touched); Eepa / Hertz: the law kinds compiled (see contact_force).
template <bool Tangential = true, bool Eepa = true, bool Hertz = true>
[[gnu::always_inline]] inline WallForce
wall_contact_force(const WallLaw& law, double mass, double radius, const WallContact& g,
                   const Eigen::Vector3d& v_centre, const Eigen::Vector3d& omega,
                   TangentialState& history, double dt, double rolling_arm = -1.0,
                   double tau_stop = std::numeric_limits<double>::infinity(),
                   const Eigen::Vector3d* rolling_omega = nullptr) {
  WallForce out;
  if (!g.touching) {
    history.f_ts.setZero();
    return out;
  }
  const Eigen::Vector3d& n = g.normal;
  const Vec3 arm3 = wall_arm(radius, g.delta, Vec3(n));
  const Eigen::Vector3d arm = arm3.eigen();
  ContactKinematics k;
  k.normal = n;
  k.v_rel =
      wall_relative_velocity(Vec3(v_centre), Vec3(omega), arm3, Vec3(g.wall_velocity)).eigen();
  k.delta = g.delta;
  k.m_star = mass;
  k.sqrt_m_star = Eepa ? std::sqrt(mass) : 0.0;
  k.R_star = radius;
  k.dt = dt;
  NormalState elastic;  // Hertz–Mindlin and the linear law (k1 = k2) keep no normal history
  const ContactForce f = contact_force<Tangential, Eepa, Hertz>(law, k, elastic, history);
  out.force = f.force;
  out.f_n = f.f_n;
  out.f_hys = f.f_hys;
  out.sliding = f.sliding;
  out.torque = law.kind == LawKind::hertz_mindlin ? arm.cross(f.f_t) : arm.cross(f.force);
  if (law.mu_r > 0.0) {
    const double R = rolling_arm >= 0.0 ? rolling_arm : radius - g.delta;
    out.torque += rolling_couple(law, f, R, rolling_omega ? *rolling_omega : omega, tau_stop);
  }
  return out;
}

}  // namespace demkit::ref
