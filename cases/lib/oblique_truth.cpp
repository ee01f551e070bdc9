// Truth "oblique_impact": maps a scene's sphere and target onto oracles::oblique_impact and its
// planar result back onto the probes' 3-D quantities (see oblique_truth.hpp).
#include "cases/lib/oblique_truth.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <sstream>

#include "demkit/oracles/oblique.hpp"
#include "input/input_error.hpp"

namespace demkit::cases {

using V3 = Eigen::Vector3d;

ObliqueAnswer oblique_truth(const ObliqueSetupIn& in, const ObliqueQuery& q,
                            const std::string& where) {
  using input::InputError;
  const double R = in.radius;
  const V3 w =
      in.wall ? in.wall_normal.normalized() : V3((in.position - in.target_position).normalized());
  // the contact-point slip at first touch fixes the tangent u; e3 = u x w is the spin axis
  V3 slip = in.velocity + in.omega.cross(-R * w);
  slip -= slip.dot(w) * w;
  V3 vt = in.velocity - in.velocity.dot(w) * w;
  const V3 u_raw = slip.norm() > 0 ? slip : vt;
  if (!(u_raw.norm() > 0))
    throw InputError(where + ": no tangential motion (use oracle_collision)");
  const V3 u = u_raw.normalized();
  const V3 e3 = u.cross(w);
  const double vscale = in.velocity.norm() + R * in.omega.norm();
  if (std::abs(in.velocity.dot(e3)) > 1e-12 * vscale ||
      (in.omega - in.omega.dot(e3) * e3).norm() * R > 1e-12 * vscale)
    throw InputError(
        where +
        ": the motion is not planar (velocity along, or spin about an axis other than, u x n)");

  oracles::ObliqueLaw law;
  law.kind = oracles::ObliqueLaw::Kind::hertz_mindlin;
  law.E_star = in.E_star;
  law.G_star = in.G_star;
  law.R_star = in.wall ? R : R * in.target_radius / (R + in.target_radius);
  law.e = in.e;
  law.mu = in.mu;
  oracles::ObliqueImpact imp;
  imp.mass = in.mass;
  imp.inertia = in.inertia;
  imp.radius = R;
  imp.target_radius = in.wall ? 0.0 : in.target_radius;
  imp.lever_fraction =
      in.wall ? 1.0 : 0.5;  // the solver's contact point: on the wall / mid-overlap
  imp.v_normal = -in.velocity.dot(w);
  imp.v_tangent = in.velocity.dot(u);
  imp.omega = in.omega.dot(e3);
  if (!(imp.v_normal > 0)) throw InputError(where + ": the sphere does not approach the target");
  const auto r = oracles::oblique_impact(law, imp);

  const V3 v1 = r.v_tangent * u + r.v_normal * w, w1 = r.omega * e3;
  ObliqueAnswer a;
  auto surface = [&](const V3& v, const V3& om) { return V3(v + om.cross(-R * q.normal)); };
  if (q.of == "velocity")
    a.value = v1.dot(q.along);
  else if (q.of == "omega")
    a.value = w1.dot(q.along);
  else if (q.of == "tangential_restitution")
    a.value = v1.dot(q.along) / in.velocity.dot(q.along);
  else if (q.of == "rebound_angle") {
    const V3 vc = surface(v1, w1);
    a.value = std::atan2(vc.dot(q.tangent), vc.dot(q.normal)) * 180 / std::numbers::pi;
  } else if (q.of == "slip_beta") {
    a.value = -surface(v1, w1).dot(q.tangent) / surface(in.velocity, in.omega).dot(q.tangent);
  } else {
    throw InputError(
        where + ".of: must be velocity, omega, tangential_restitution, rebound_angle or slip_beta");
  }
  std::ostringstream why;
  why.precision(4);
  why << "oracle: oracles::oblique_impact (Odeint RK78, continuous-time SPEC §4 Hertz–Mindlin "
         "normal and incremental "
         "Mindlin spring with dashpot, Coulomb cap mu F_el, sliding without dashpot; stick/slip "
         "switches located as events; "
         "the normal follows the sphere, contact point at R - "
      << imp.lever_fraction << " delta); E* = " << law.E_star << " Pa, G* = " << law.G_star
      << " Pa, R* = " << law.R_star << " m, m = " << imp.mass << " kg, e = " << law.e
      << ", mu = " << law.mu << "; v_n = " << imp.v_normal << " m/s, v_t = " << imp.v_tangent
      << " m/s, omega = " << imp.omega << " rad/s; "
      << (r.starts_sliding ? "starts sliding" : "starts sticking") << ", " << r.events.size()
      << " stick/slip switches";
  for (const auto& ev : r.events)
    why << (ev.to_slip ? ", slip at " : ", stick at ") << ev.t / r.contact_time << " tc";
  a.why = why.str();
  return a;
}

}  // namespace demkit::cases
