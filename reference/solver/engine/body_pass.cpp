// The body pass's choice of path and its scalar phases (body_pass.hpp; the vectorised ones:
// sphere_pass.cpp, rigid_pass.cpp).
#include "reference/solver/engine/body_pass.hpp"

#include <cmath>
#include <span>

#include "reference/contact/rolling.hpp"
#include "reference/integrate/rigid_body.hpp"

namespace demkit::ref {

namespace {
using V3 = Eigen::Vector3d;
}  // namespace

void BodyPass::select(const SolverState& s, SimdWidth pair_simd) {
  // The clump bodies' pass: the widest width allowed (scalar: the general paths).
  const SimdWidth lanes =
      s.opt.generic_kernel ? SimdWidth::scalar : simd_width_available(s.opt.simd);
  rigid_simd_ = s.sys.rotation == RotationMode::rigid ? lanes : SimdWidth::scalar;
  simd_ = pair_simd;
}

bool BodyPass::advance(SolverState& s, BodyRange r, bool kick_first) {
  if (spheres_fast_path(s)) return advance_spheres(s, r, kick_first);
  if (rigid_fast_path()) {
    advance_rigid(s, r);
  } else {
    verlet_first_half(s.sys.bodies, s.force, s.torque, s.sys.dt, s.sys.rotation, 1, r);
    predict(s, r);
  }
  return false;
}

bool BodyPass::place_spheres(SolverState& s, BodyRange r) {
  if (rigid_fast_path()) return place_clump_spheres(s, r.begin, r.end);
  refresh_positions(s, r.begin, r.end);
  return s.nlist.needs_rebuild(s.sys.spheres.position, r.begin, r.end);
}

void BodyPass::kick(SolverState& s, BodyRange r) {
  if (spheres_fast_path(s)) {
    kick_spheres(s, r);
  } else if (rigid_fast_path()) {
    kick_rigid(s, r);
  } else {
    verlet_second_half(s.sys.bodies, s.force, s.torque, s.sys.dt, s.sys.rotation, r);
  }
}

void BodyPass::predict(SolverState& s, BodyRange r) {
  // Predicted velocities for the dashpots: v(t+dt/2) + dt/2 F(t)/m; then the force buffers start
  // the new evaluation with gravity.
  const auto& bodies = s.sys.bodies;
  const double h = 0.5 * s.sys.dt;
  const bool iso = s.sys.rotation == RotationMode::isotropic;
  auto& vpred = s.vpred;
  auto& wpred = s.wpred;
  auto& force = s.force;
  auto& torque = s.torque;
  for (std::size_t b = r.begin; b < r.end; ++b) {
    vpred[b] = bodies.velocity[b] + (h * bodies.inv_mass[b]) * force[b];
    wpred[b] =
        iso ? V3(bodies.omega[b] + (h * bodies.inv_inertia[b].x()) * torque[b]) : bodies.omega[b];
    force[b] = std::isfinite(bodies.mass[b]) ? V3(bodies.mass[b] * s.sys.gravity) : V3::Zero();
    torque[b].setZero();
    // Rolling: the torque that stops the spin in one step (the no-reversal cap, SPEC §3).
    if (!s.roll_stop.empty())
      s.roll_stop[b] =
          iso ? rolling_stop_torque(bodies.inertia[b].x(), bodies.omega[b].norm(), s.sys.dt)
              : rolling_stop_torque_rigid(
                    bodies.inv_inertia[b].cwiseProduct(bodies.angular_momentum_body[b]),
                    bodies.inv_inertia[b], s.sys.dt);
  }
}

void BodyPass::refresh_positions(SolverState& s, std::size_t lo, std::size_t hi) {
  auto& S = s.sys.spheres;
  if (!s.feat.clumps) {
    for (std::size_t i = lo; i < hi; ++i)
      S.position[i] = s.sys.bodies.position[i];
    return;
  }
  const std::span<Eigen::Vector3d> out(S.position);
  sphere_world_positions(s.sys.bodies, std::span(S.body).subspan(lo, hi - lo),
                         std::span(S.offset).subspan(lo, hi - lo), out.subspan(lo, hi - lo),
                         s.sys.rotation);
}

}  // namespace demkit::ref
