// demkit oracles — oblique impact of a sphere on a fixed target with stick–slip friction and spin.
//
// A sphere (mass m, moment of inertia I, radius R) meets a fixed, infinitely heavy target: a
// plane, or a sphere of radius R_target. The motion is planar: the plane of the motion holds the
// initial contact normal w (from the target into the sphere) and the initial tangent u; the spin
// is a scalar about e3 = u x w. Integrated in continuous time (Boost.Odeint, Runge–Kutta–Fehlberg
// 7(8)), with the contact normal and overlap following the sphere (so a curved target turns the
// normal during the contact), the contact point at R - lambda delta from the sphere's centre
// (lambda = 1 on a wall, 1/2 between two spheres: the middle of the overlap).
//
// Laws (the continuous-time limit of SPEC §1, §2, §4):
//   normal     Hertz–Mindlin: F_el = (4/3) E* sqrt(R* delta) delta, F_d = 2 sqrt(5/6) |beta|
//              sqrt(S_n m*) delta', S_n = 2 E* sqrt(R* delta); or EEPA without plastic history
//              (k1 = k2): f0 + k1 delta^n + beta_n delta'. Viscous tension allowed; the contact
//              ends when delta returns to 0.
//   tangential the incremental spring f_s' = -k_t s' (s' the slip velocity of the contact point;
//              k_t = S_t = 8 G* sqrt(R* delta) for Hertz–Mindlin, constant for EEPA), carried in
//              the tangent frame as the normal turns (the limit of SPEC's R), with dashpot
//              -beta_t s' while sticking; Coulomb limit f_ct = mu F_el (Hertz–Mindlin) or SPEC
//              eq13 mu |f_hys + kadh delta^chi - f0| = mu k1 delta^n (EEPA).
//   sliding    |f_s| = f_ct, f_t = f_s (no dashpot), for as long as the spring would otherwise
//              grow past the limit: sigma (-k_t s') >= d f_ct/dt, sigma = sign f_s.
// Stick -> slip (|f_s| reaches f_ct) and slip -> stick (sigma (-k_t s') falls below d f_ct/dt)
// are located as events and the integration restarts there with the other mode's right-hand side.
#pragma once

#include <vector>

namespace demkit::oracles {

struct ObliqueLaw {
  enum class Kind { hertz_mindlin, eepa_elastic } kind = Kind::hertz_mindlin;
  // Hertz–Mindlin (SPEC §4)
  double E_star = 0;  ///< Pa
  double G_star = 0;  ///< Pa
  double R_star = 0;  ///< m (the sphere's radius on a wall; R1 R2 / (R1 + R2) between spheres)
  // EEPA without plastic history (SPEC §1 with k1 = k2; kadh has no effect then)
  double k1 = 0;  ///< N/m^n
  double f0 = 0;  ///< N, <= 0
  double n = 1;
  double kt = 0;  ///< N/m
  // both
  double e = 1;   ///< restitution parameter of the dashpots, (0, 1]
  double mu = 0;  ///< Coulomb coefficient (0: no tangential force at all)
};

struct ObliqueImpact {
  double mass = 0;            ///< kg, the moving sphere (m* = mass: the target is fixed)
  double inertia = 0;         ///< kg m^2, about its centre
  double radius = 0;          ///< m
  double target_radius = 0;   ///< m; 0 = a plane
  double lever_fraction = 1;  ///< lambda: contact point at R - lambda delta from the centre
  double v_normal = 0;        ///< m/s, initial approach speed along -w (> 0)
  double v_tangent = 0;       ///< m/s, initial centre velocity along u
  double omega = 0;           ///< rad/s, initial spin about e3 = u x w
};

struct ObliqueEvent {
  double t;      ///< s from first touch
  bool to_slip;  ///< true: stick -> slip; false: slip -> stick
  double delta;  ///< m, overlap there
};

struct ObliqueResult {
  double contact_time = 0;  ///< s
  double max_overlap = 0;   ///< m
  /// Final (at separation) centre velocity along u and w of the frame of the initial contact,
  /// and spin about e3.
  double v_tangent = 0, v_normal = 0, omega = 0;
  /// Tangential velocity along u of the sphere's surface point at -R w (the initial contact
  /// point's direction), initial and final: the slip of Chung & Ooi's beta.
  double surface_slip_initial = 0, surface_slip_final = 0;
  bool starts_sliding = false;
  std::vector<ObliqueEvent> events;
  double slide_time = 0;  ///< s spent sliding
};

struct ObliqueOptions {
  double rel_tol = 1e-11;  ///< Odeint tolerance on the scaled state
};

/// Throws std::invalid_argument for a non-physical input, std::runtime_error when the contact
/// does not end within 1000 L/V, or when the motion stays on the stick–slip boundary (two
/// switches within 1e-6 of the elapsed time: the dashpot's switching holds the slip at the rate
/// where the spring just follows the shrinking limit, a Filippov sliding motion whose force is a
/// convex combination of the two modes; not modelled).
ObliqueResult oblique_impact(const ObliqueLaw& law, const ObliqueImpact& imp,
                             const ObliqueOptions& opt = {});

}  // namespace demkit::oracles
