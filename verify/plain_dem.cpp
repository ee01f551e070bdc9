#include "verify/plain_dem.hpp"

#include <algorithm>

#include "demkit/oracles/collision.hpp"
#include "verify/model.hpp"

namespace demkit::verify {

const char* scheme_name(Scheme s) {
  return s == Scheme::verlet_half_step ? "velocity Verlet, dashpot on v(n+1/2)"
                                       : "velocity Verlet, dashpot on the predicted v(n+1)";
}

PlainDemResult plain_dem_collision(const oracles::Law& law, double v0, double dt, double phase,
                                   Scheme scheme) {
  LawModel m(law);
  const double t_bound = oracles::collision_time_bound(law, v0);
  double x = -phase * v0 * dt, v = v0, a = 0;
  bool touched = false, rebounding = false;
  long in_contact = 0;
  PlainDemResult r;
  for (long step = 0;; ++step) {
    const double vh = v + 0.5 * dt * a;
    x += dt * vh;
    const double v_force = scheme == Scheme::verlet_half_step ? vh : vh + 0.5 * dt * a;
    a = -m.step(x, v_force).f_n / law.mass_star;
    v = vh + 0.5 * dt * a;
    if (x > 0) {
      touched = true;
      ++in_contact;
      r.max_overlap = std::max(r.max_overlap, x);
      if (v < 0) rebounding = true;
      if ((rebounding && v > 0) || in_contact * dt > t_bound) {
        r.stuck = true;
        break;
      }
    } else if (touched) {
      r.restitution = -v / v0;
      break;
    }
    if (!touched && step > 10) break;  // cannot happen for v0 > 0; guards a bad phase
  }
  r.contact_time = r.stuck ? 0 : in_contact * dt;
  return r;
}

}  // namespace demkit::verify
