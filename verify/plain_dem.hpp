// A plain DEM head-on collision, integrated the way most DEM codes do it, to measure how far a
// correct time-stepped code may sit from the oracle at a given dt (the Delta-t study behind
// verify collision's tolerance). Velocity Verlet with the law evaluated at the new overlap and
// either the half-step velocity (LAMMPS/LIGGGHTS; symplectic Euler/leapfrog codes are the same
// sequence) or the velocity predicted at the full step, v(n+1/2) + a(n) dt/2 (codes that update
// the dashpot with an estimate of the current velocity). Contact detected as delta > 0 at a step
// (no event location), contact time = number of steps in contact x dt, restitution from the
// velocity after the first step out of contact. The law is verify's LawModel (the oracle's SPEC
// §1). First order in dt wherever the force jumps at the contact edges (f0, dashpot at touch)
// or depends on the velocity (the dashpot, evaluated on a velocity that lags or is predicted).
#pragma once

#include "demkit/oracles/law.hpp"

namespace demkit::verify {

struct PlainDemResult {
  bool stuck = false;
  double restitution = 0;  // 0 when stuck
  double contact_time = 0;
  double max_overlap = 0;
};

enum class Scheme { verlet_half_step, verlet_predicted };
const char* scheme_name(Scheme s);

// The bodies start apart by phase * v0 * dt (phase in (0, 1]: where in a step the touch falls).
PlainDemResult plain_dem_collision(const oracles::Law& law, double v0, double dt, double phase,
                                   Scheme scheme = Scheme::verlet_half_step);

}  // namespace demkit::verify
