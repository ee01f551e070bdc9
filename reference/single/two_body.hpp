// Two-body drivers of the reference laws: the time integrators the single-contact cases run.
// Head-on collisions integrate the overlap with velocity Verlet (the dashpot sees the predicted
// end-of-step velocity, so the scheme stays second order with velocity-dependent forces). The
// contact starts exactly at delta = 0 with the one-sided force at 0+, and the step that leaves
// the contact is shortened to end exactly at delta = 0 (the drift is quadratic in the step
// length, so that length is solved for exactly). Without these two event corrections a constant
// f0 or a finite dashpot force at delta = 0 would make the restitution first order in dt.
#pragma once

#include <cstddef>
#include <vector>

#include "reference/contact/eepa.hpp"
#include "reference/contact/hertz_mindlin.hpp"

namespace demkit::ref {

struct TraceSample {
  double t, delta, delta_dot, f_hys, f_n;
  Branch branch;
  double delta_p;
};

struct CollisionOutcome {
  bool stuck = false;
  double restitution = 0, contact_time = 0, max_overlap = 0, max_force = 0;
  std::size_t steps = 0;
  std::vector<TraceSample> trace;  // every step, when requested
};

struct CollisionSetup {
  double mass_star = 0;  // kg
  double v0 = 0;         // approach speed at first touch, m/s (> 0)
  double dt = 0;         // time step, s
  double t_max = 0;      // give up (stuck) after this contact duration; 0: 1e6 steps
  bool want_trace = false;
};

CollisionOutcome collide_eepa(const EepaCoeffs& c, const CollisionSetup& s);

// Sphere of mass m (= m*) and radius R (= R*) against a fixed Hertz–Mindlin wall.
CollisionOutcome collide_hertz(const HertzMindlinCoeffs& c, double radius, const CollisionSetup& s);

// Largest v0 that sticks, by bisection on collide_eepa at a fixed dt (relative tolerance rel_tol
// on v0). Returns 0 when even a vanishing v0 rebounds.
double capture_velocity_eepa(const EepaCoeffs& c, double mass_star, double dt, double rel_tol);

// Prescribed-displacement tangential test (MercuryDPM loadingTest style): the normal overlap
// follows delta_of_step(k) (loaded through the EEPA law, so its branch and state are real), the
// tangential displacement grows at v_t per unit time. Returns the spring/dashpot force history.
struct TangentialOutcome {
  double slip_onset_displacement = 0;  // tangential displacement at the first sliding step, m
  double sliding_force = 0;            // |f_t| at the last step (sliding), N
  double limit = 0;                    // Coulomb limit at the last step, N
  std::vector<double> s, f_t;          // displacement and |f_t| per step
};
TangentialOutcome tangential_ramp(const EepaCoeffs& c, double mass_star,
                                  const std::vector<double>& normal_path, double hold_delta,
                                  double v_t, double dt, std::size_t steps);

// Rolling spin-down of one sphere (moment of inertia I, radius R) held at a fixed overlap on the
// loading branch: returns the time at which the spin first reaches exactly zero, and the spin
// after `extra` further steps.
struct SpinDownOutcome {
  double time_to_rest = -1;
  double final_spin = 0;
  std::vector<double> t, omega;
};
SpinDownOutcome rolling_spin_down(const EepaCoeffs& c, double delta, double radius, double inertia,
                                  double omega0, double dt, std::size_t max_steps);

}  // namespace demkit::ref
