// demkit oracles — two-body normal collision under the EEPA law.
//
//   m* delta'' = -f_n(delta, delta'),  f_n = f_hys + beta_n delta'
//   (fn = max(fn, 0) when clamp_active(law)), delta(0) = 0, delta'(0) = v0 > 0.
//
// The contact ends when delta returns to 0 (restitution = -delta'(end)/v0). The collision is
// "stuck" when delta' crosses from negative to positive while delta > 0, or when the bodies do
// not separate before a generous time bound (see collision_time_bound).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "demkit/oracles/law.hpp"

namespace demkit::oracles {

/// One smooth piece of a collision: a branch of the law, with or without the limit_force clamp.
struct CollisionSegment {
  Branch branch;
  bool clamped;    ///< limit_force clamp active (free flight, fn = 0)
  double t_begin;  ///< s
  double t_end;    ///< s
};

struct CollisionResult {
  bool stuck = false;
  double restitution = 0;   ///< -delta'(end)/v0; NaN when stuck
  double contact_time = 0;  ///< s; NaN when stuck
  double max_overlap = 0;   ///< m, over the computed part of the motion
  double max_force = 0;     ///< N, largest (signed) f_n over the computed part of the motion
  /// Dense samples (delta, delta_dot, f_n), uniform in time over [0, end_time]; only when
  /// requested.
  std::vector<std::array<double, 3>> trajectory;
  std::vector<double> trajectory_time;  ///< sample times (s), same length as trajectory
  // Extensions beyond the brief:
  double end_time = 0;                     ///< separation time, or where the integration stopped
  std::vector<CollisionSegment> segments;  ///< branch sequence with switch times
};

struct CollisionOptions {
  double rel_tol = 1e-12;  ///< integrator tolerance (odeint); the analytic oracle ignores it
  bool want_trajectory = false;
  std::size_t samples = 400;
  /// Extension: when false, keep integrating a stuck collision (reload paths included) until
  /// t_end (required > 0 then) or separation; stuck is still reported.
  bool stop_when_stuck = true;
  double t_end = 0;
};

/// The generous time bound after which a contact that has not separated counts as stuck:
/// 200 (pi sqrt(m* L^(1-n)/k1) + m*/beta_n) with L the undamped load scale (see source).
double collision_time_bound(const Law& law, double v0);

/// Exact piecewise solution for n = chi = 1; throws std::invalid_argument otherwise.
CollisionResult collide_analytic(const Law& law, double v0, const CollisionOptions& opt = {});
/// Boost.Odeint (Runge–Kutta–Fehlberg 7(8), event location at every branch switch); any n, chi.
CollisionResult collide_odeint(const Law& law, double v0, const CollisionOptions& opt = {});
/// collide_analytic where it applies (n = chi = 1), else collide_odeint.
CollisionResult collide(const Law& law, double v0, const CollisionOptions& opt = {});

}  // namespace demkit::oracles
