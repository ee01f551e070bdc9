// Kinematics of a contact, written once for every path of the solver (the scalar pair kernel,
// the batched pair pass across SIMD lanes, the walls' general and batched passes): the normal,
// the overlap, the levers from the bodies' centres to the contact point, the relative velocity
// there, the torques of the contact force and the rolling arms. On Vec3 (vec3.hpp); no jump, so
// a lane loop and a scalar caller run the same operations and get the same bits.
//
// Pair (body i holds sphere i, body j sphere j): d = x_i - x_j, normal n = d / |d| from j to i,
// overlap delta = r_i + r_j - |d|, contact point in the middle of the overlap, at x_j + (r_j -
// delta / 2) n. Lone spheres: the levers are -a_i n and +a_j n with a = r - delta / 2, which folds
// both spin terms of the relative velocity into one cross product. Clumps: the levers l_i, l_j
// from each body's centre of mass to the contact point.
//
// Wall (the sphere at x of body centre c touches a wall of normal n, pointing to the sphere, with
// overlap delta): lever x - c, arm -(r - delta) n from the sphere centre to the contact point.
#pragma once

#include <cmath>

#include "reference/contact/vec3.hpp"

namespace demkit::ref {

// Members are plain doubles, read through the Vec3 accessors: a kernel's result inside an `omp
// simd` loop must not hold aggregates (GCC's vectoriser refuses the aggregate copies).
struct PairContact {
  double nx, ny, nz;     // unit normal, from sphere j to sphere i
  double delta;          // overlap (> 0 when touching; a rounding case may give <= 0)
  double ai, aj;         // lone spheres: distances from the contact point to each centre
  double lix, liy, liz;  // clumps: lever from body i's centre of mass to the contact point
  double ljx, ljy, ljz;  // and from body j's
  double vx, vy, vz;     // velocity of body i relative to body j at the contact point
  Vec3 n() const { return {nx, ny, nz}; }
  Vec3 li() const { return {lix, liy, liz}; }
  Vec3 lj() const { return {ljx, ljy, ljz}; }
  Vec3 v_rel() const { return {vx, vy, vz}; }
};

// Clumps = false: `vi` is v_i - v_j and vj, xj, ci, cj are not read. Otherwise vi, vj, wi, wj
// are the bodies' velocities and spins, xj the centre of sphere j and ci, cj the bodies' centres.
template <bool Clumps>
[[gnu::always_inline]] inline PairContact
pair_contact(const Vec3& d, double ri, double rj, const Vec3& vi, const Vec3& vj, const Vec3& wi,
             const Vec3& wj, const Vec3& xj, const Vec3& ci, const Vec3& cj) {
  const double dist = std::sqrt(norm2(d));
  const Vec3 n = d * (1.0 / dist);
  const double delta = (ri + rj) - dist;
  const double ai = ri - 0.5 * delta, aj = rj - 0.5 * delta;
  if constexpr (Clumps) {
    const Vec3 point = xj + (rj - 0.5 * delta) * n;
    const Vec3 li = point - ci, lj = point - cj;
    const Vec3 v = (vi + cross(wi, li)) - (vj + cross(wj, lj));
    return {n.x, n.y, n.z, delta, ai, aj, li.x, li.y, li.z, lj.x, lj.y, lj.z, v.x, v.y, v.z};
  } else {
    const Vec3 v = vi - cross(ai * wi + aj * wj, n);
    return {n.x, n.y, n.z, delta, ai, aj, 0, 0, 0, 0, 0, 0, v.x, v.y, v.z};
  }
}

// Torques of the force F on body i (and -F on body j) about their centres of mass.
struct PairTorques {
  double ix, iy, iz, jx, jy, jz;
  Vec3 ti() const { return {ix, iy, iz}; }
  Vec3 tj() const { return {jx, jy, jz}; }
};
template <bool Clumps>
[[gnu::always_inline]] inline PairTorques pair_torques(const PairContact& c, const Vec3& F) {
  if constexpr (Clumps) {
    const Vec3 ti = cross(c.li(), F), tj = -cross(c.lj(), F);
    return {ti.x, ti.y, ti.z, tj.x, tj.y, tj.z};
  } else {
    const Vec3 cn = cross(c.n(), F);
    const Vec3 ti = (-c.ai) * cn, tj = (-c.aj) * cn;
    return {ti.x, ti.y, ti.z, tj.x, tj.y, tj.z};
  }
}

// Rolling arms (SPEC §3): the distance from the contact point to each body's centre of mass.
template <bool Clumps> [[gnu::always_inline]] inline double rolling_arm_i(const PairContact& c) {
  return Clumps ? std::sqrt(norm2(c.li())) : c.ai;
}
template <bool Clumps> [[gnu::always_inline]] inline double rolling_arm_j(const PairContact& c) {
  return Clumps ? std::sqrt(norm2(c.lj())) : c.aj;
}

// Wall contact. The velocity of the body's material point at lever l from its centre.
[[gnu::always_inline]] inline Vec3 point_velocity(const Vec3& v, const Vec3& w, const Vec3& l) {
  return v + cross(w, l);
}
// The arm from the sphere centre to the contact point on the wall.
[[gnu::always_inline]] inline Vec3 wall_arm(double radius, double delta, const Vec3& n) {
  return (-(radius - delta)) * n;
}
// The sphere's velocity at the contact point relative to the wall's (v_centre: the sphere
// centre's velocity, w the body's spin).
[[gnu::always_inline]] inline Vec3 wall_relative_velocity(const Vec3& v_centre, const Vec3& w,
                                                          const Vec3& arm, const Vec3& v_wall) {
  return (v_centre + cross(w, arm)) - v_wall;
}
// The rolling arm of a wall contact: |lever + arm| for a clump sphere (lever: from the body's
// centre to the sphere's), r - delta for a lone sphere.
[[gnu::always_inline]] inline double wall_rolling_arm(bool clump, const Vec3& lever, double radius,
                                                      double delta, const Vec3& n) {
  return clump ? std::sqrt(norm2(lever - (radius - delta) * n)) : radius - delta;
}

}  // namespace demkit::ref
