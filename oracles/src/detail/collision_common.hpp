// demkit oracles — private helpers shared by the two collision oracles.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "demkit/oracles/collision.hpp"
#include "demkit/oracles/law.hpp"
#include "detail/event_ode.hpp"

namespace demkit::oracles::detail {

/// Undamped load scale: the larger of ((n+1) m* v0^2 / (2 k1))^(1/(n+1)) (the energy balance of
/// virgin loading without f0) and (|f0|/k1)^(1/n) (where k1 delta^n balances the pull-off).
double length_scale(const Law& law, double v0);

/// sqrt(m* / (k1 L^(n-1))), the k1 time scale at the load scale L.
double k1_time_scale(const Law& law, double v0);

/// Uniform sample times over [0, t_end].
std::vector<double> sample_times(double t_end, std::size_t samples);

/// Near delta = 0 the right-hand side of a power law (delta^n, delta^chi, Hertz delta^(3/2) and
/// delta^(1/4)) is not smooth. The Odeint oracles therefore (i) start at tau0 = kEdge (scaled) from
/// the two-term series delta = v0 t + a0 t^2/2, (ii) cap the step at kGrade delta/|delta'| while
/// delta < 0.5 (scaled), so that steps shrink geometrically towards delta = 0 and no step straddles
/// it, and (iii) stop at delta = kEdge and finish with constant acceleration (the neglected jerk
/// term is O(kEdge^2)); see edge_finish.
inline constexpr double kEdge = 1e-9;
inline constexpr double kGrade = 0.25;

/// Time to go from x = kEdge (y < 0) to x = 0 under constant acceleration a, and the velocity
/// there; false if the body turns back first.
bool edge_finish(double y, double a, double& dtau, double& y_end);

/// edge_finish with the acceleration rhs(x) at the edge event: on success the scaled state x
/// becomes (0, y_end) and tau advances by the time to get there.
bool finish_at_edge(const Rhs2& rhs, State2& x, double& tau);

/// Step cap (ii) above, for EventIntegrator::dt_limit (scaled state).
double graded_dt_limit(const State2& s);

/// The outcome of a collision that ended at end_time: separated (restitution as given, unless
/// already stuck) or stuck (restitution and contact time NaN).
void set_outcome(CollisionResult& res, bool separated, double end_time, double restitution);

/// Events of the collision state machine (shared vocabulary of both oracles).
enum class Ev {
  separation,   ///< delta reaches 0 from above
  to_unload,    ///< load: delta' turns negative (maximum overlap)
  to_adhesive,  ///< unload: the k2 line reaches the adhesive branch (delta_min), delta decreasing
  to_load,      ///< unload: the k2 line meets the k1 curve again, delta increasing
  turn,         ///< unload: delta' turns positive inside the contact (stuck)
  reload,       ///< adhesive: delta' turns positive (stuck; a new k2 line starts here)
  clamp_on,     ///< f_hys + beta delta' falls through 0 (limit_force)
  clamp_off,    ///< f_hys + beta delta' rises through 0 while clamped
};

/// The state of the collision state machine: the SPEC §1 branch, and whether limit_force holds
/// f_n at 0.
struct Mode {
  Branch br;
  bool clamped;
};

/// What an event does besides changing the mode (apply_event), for the integrator to carry out.
struct EventEffect {
  bool separated = false;        ///< the contact has ended
  bool at_rest = false;          ///< delta' is exactly 0 here (a turning point)
  bool stuck = false;            ///< delta' turned positive inside the contact
  bool virgin_update = false;    ///< delta_p^n <- lambda_p delta^n (maximum overlap on k1)
  bool adhesive_update = false;  ///< delta_p^n <- delta^n + (kadh/k2) delta^chi (reload)
};

/// The transitions of the state machine (both oracles): mode after event e, and its effects.
EventEffect apply_event(Ev e, Mode& mode);

}  // namespace demkit::oracles::detail
