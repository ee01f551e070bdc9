// The body pass (an interface of the engine): the per-body and per-sphere phases of a step on a
// range of bodies or spheres — the first half-kick and drift, the dashpot prediction (SPEC §5:
// v(t+dt/2) + dt/2 F(t)/m), force = gravity, the rolling cap, the sphere centres with the skin
// test, the second half-kick. Below this interface: the scalar paths (rigid_body.cpp's loops,
// predict, refresh_positions) and the vectorised passes that do the same operations across
// bodies (sphere_pass.cpp for sphere scenes, rigid_pass.cpp for clumps), chosen once.
#pragma once

#include <cstddef>

#include "reference/solver/state.hpp"

namespace demkit::ref {

struct BodyRows;  // body_rows.hpp

class BodyPass {
public:
  // At construction, for the scene of s; `pair_simd`: the pair pass's width (the sphere pass
  // takes it, SSE2 for the scalar kernel's scenes).
  void select(const SolverState& s, SimdWidth pair_simd);
  // Sphere scenes with isotropic spin (no clumps): advance() also places the spheres and tests
  // the skin, and kick() may be deferred into the next step's advance() (kick_first).
  bool spheres_fast_path(const SolverState& s) const {
    return !s.feat.clumps && s.sys.rotation == RotationMode::isotropic;
  }
  // First half-kick and drift, predict() and force = gravity for the bodies of r. Sphere scenes
  // (spheres_fast_path): also the sphere centres and the skin test (true: one moved past half a
  // skin, or no list is built); kick_first: the previous step's second half-kick first (it was
  // deferred). Other scenes: false, and place_spheres() follows.
  bool advance(SolverState& s, BodyRange r, bool kick_first);
  // The sphere centres of spheres r from their bodies and the skin test (not spheres_fast_path).
  bool place_spheres(SolverState& s, BodyRange r);
  // The second half-kick of the bodies of r.
  void kick(SolverState& s, BodyRange r);
  // Dashpot velocities, force = gravity, torque = 0, the rolling cap, for the bodies of r.
  void predict(SolverState& s, BodyRange r);
  // Sphere centres [lo, hi) from their bodies.
  void refresh_positions(SolverState& s, std::size_t lo, std::size_t hi);

private:
  bool rigid_fast_path() const { return rigid_simd_ != SimdWidth::scalar; }
  // The body arrays, range and constants the vectorised passes read (body_rows.hpp).
  BodyRows body_rows(SolverState& s, BodyRange r);
  bool advance_spheres(SolverState& s, BodyRange r, bool kick_first);  // sphere_pass.cpp
  void kick_spheres(SolverState& s, BodyRange r);
  void advance_rigid(SolverState& s, BodyRange r);  // rigid_pass.cpp
  bool place_clump_spheres(SolverState& s, std::size_t lo, std::size_t hi);
  void kick_rigid(SolverState& s, BodyRange r);

  SimdWidth simd_ = SimdWidth::scalar;        // the pair pass's width
  SimdWidth rigid_simd_ = SimdWidth::scalar;  // scalar: bodies by rigid_body.cpp's loops
};

}  // namespace demkit::ref
