// The per-body and per-sphere passes of a clump scene (rigid rotation), vectorised across bodies
// (`omp simd`, the widths of the batched pair kernel, chosen with it):
//
//   advance_rigid  the first half-kick and drift with the NO_SQUISH free rotor, the dashpot
//                  prediction, force = gravity, torque = 0 and the rolling cap, per body: the
//                  operations of verlet_first_half() (kick_drift) and predict();
//   place_clump_spheres  the sphere centres from their bodies and the skin test: those of
//                  refresh_positions() and NeighborList::needs_rebuild();
//   kick_rigid     the second half-kick: that of verlet_second_half() (kick).
//
// Per body the same IEEE operations in the same order as those functions (the rotor's are the
// same source, free_rotor.hpp; Eigen's quaternion rotation and reductions are written out with
// Vec3 in Eigen's order), compiled like pair_batch.cpp (no contraction, no errno, no trapping),
// so every width gives the scalar path's bits (BedChecksum's clump tests run each width against
// SimdWidth::scalar, which keeps the scalar path). A share of bodies any of which could turn by
// more than half a radian in the step (where the scalar rotor calls std::sin; checked first, from
// the norms of momentum and torque: rotor::lanes_safe) takes the scalar path.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "reference/contact/rolling.hpp"
#include "reference/contact/vec3.hpp"
#include "reference/integrate/free_rotor.hpp"
#include "reference/solver/engine/body_pass.hpp"
#include "reference/solver/engine/body_rows.hpp"
#include "reference/solver/engine/simd_dispatch.hpp"

namespace demkit::ref {

namespace {

// q v q* for a unit quaternion q = (w, u), as Eigen's _transformVector computes it:
// t = 2 (u × v), then (v + w t) + u × t.
[[gnu::always_inline]] inline Vec3 rotate(double w, const Vec3& u, const Vec3& v) {
  Vec3 uv = cross(u, v);
  uv = uv + uv;
  return (v + w * uv) + cross(u, uv);
}

// A quaternion of a std::vector<Eigen::Quaterniond>'s storage: coefficients x, y, z, w.
[[gnu::always_inline]] inline Vec3 quat_vec(const double* q, std::size_t b) {
  return {q[4 * b], q[4 * b + 1], q[4 * b + 2]};
}

struct RigidIn : BodyRows {
  double* q;  // orientations, xyzw per body
  double* L;  // angular momenta in the body frame
};

// Every body of the share within the lanes' rotor's angle bound.
[[gnu::always_inline]] inline bool safe_lanes(const RigidIn& in) {
  const double dt = in.dt, h = 0.5 * dt;
  const double* const __restrict L = in.L;
  const double* const __restrict T = in.T;
  const double* const __restrict inv_inertia = in.inv_inertia;
  const std::size_t begin = in.begin, end = in.end;
  int unsafe = 0;
#pragma omp simd reduction(| : unsafe)
  for (std::size_t b = begin; b < end; ++b) {
    const double i0 = inv_inertia[3 * b], i1 = inv_inertia[3 * b + 1], i2 = inv_inertia[3 * b + 2];
    const double imax = std::max(i0, std::max(i1, i2));
    const bool ok =
        rotor::lanes_safe(std::sqrt(norm2(at3(L, b))), std::sqrt(norm2(at3(T, b))), imax, h, dt);
    unsafe |= ok ? 0 : 1;
  }
  return unsafe == 0;
}

struct Safe {
  [[gnu::always_inline]] static bool run(const RigidIn& in) { return safe_lanes(in); }
};

template <bool Rolling> [[gnu::always_inline]] inline void rigid_lanes(const RigidIn& in) {
  const double dt = in.dt, h = 0.5 * dt;
  const Vec3 g{in.g[0], in.g[1], in.g[2]};
  constexpr double inf = std::numeric_limits<double>::infinity();
  double* const __restrict x = in.x;
  double* const __restrict v = in.v;
  double* const __restrict q = in.q;
  double* const __restrict L = in.L;
  double* const __restrict w = in.w;
  double* const __restrict F = in.F;
  double* const __restrict T = in.T;
  double* const __restrict vp = in.vp;
  double* const __restrict wp = in.wp;
  double* const __restrict roll_stop = in.roll_stop;
  const double* const __restrict inv_mass = in.inv_mass;
  const double* const __restrict mass = in.mass;
  const double* const __restrict inv_inertia = in.inv_inertia;
  const std::size_t begin = in.begin, end = in.end;
#pragma omp simd
  for (std::size_t b = begin; b < end; ++b) {
    const double hm = h * inv_mass[b];
    const Vec3 f = at3(F, b);
    // kick_drift(): v += (h / m) F, x += dt v, L += h q* T q, then the free rotor.
    const Vec3 vb = at3(v, b) + hm * f;
    put3(v, b, vb);
    put3(x, b, at3(x, b) + dt * vb);
    const Vec3 Lk = at3(L, b) + h * rotate(q[4 * b + 3], -quat_vec(q, b), at3(T, b));
    const double i0 = inv_inertia[3 * b], i1 = inv_inertia[3 * b + 1], i2 = inv_inertia[3 * b + 2];
    double qw = q[4 * b + 3], qx = q[4 * b], qy = q[4 * b + 1], qz = q[4 * b + 2];
    double L0 = Lk.x, L1 = Lk.y, L2 = Lk.z;
    rotor::free_rotor_lanes(qw, qx, qy, qz, L0, L1, L2, i0, i1, i2, dt);
    q[4 * b] = qx;
    q[4 * b + 1] = qy;
    q[4 * b + 2] = qz;
    q[4 * b + 3] = qw;
    put3(L, b, Vec3{L0, L1, L2});
    const Vec3 wbody{i0 * L0, i1 * L1, i2 * L2};  // I^-1 L
    const Vec3 spin = rotate(qw, Vec3{qx, qy, qz}, wbody);
    put3(w, b, spin);
    // predict(): dashpot velocities, then force = gravity (finite mass), torque = 0.
    put3(vp, b, vb + hm * f);
    put3(wp, b, spin);
    const double m = mass[b];
    const bool finite = std::abs(m) < inf;  // std::isfinite(m)
    put3(F, b, select(finite, m * g, Vec3{}));
    put3(T, b, Vec3{});
    if constexpr (Rolling)
      roll_stop[b] = rolling_stop_torque_rigid<true>(wbody, Vec3{i0, i1, i2}, dt);
  }
}

template <bool R> struct Rigid {
  [[gnu::always_inline]] static void run(const RigidIn& in) { rigid_lanes<R>(in); }
};

// kick(), rigid: v += (h / m) F, L += h q* T q, spin = q (I^-1 L) q*.
[[gnu::always_inline]] inline void kick_lanes(const RigidIn& in) {
  const double h = 0.5 * in.dt;
  double* const __restrict v = in.v;
  double* const __restrict q = in.q;
  double* const __restrict L = in.L;
  double* const __restrict w = in.w;
  const double* const __restrict F = in.F;
  const double* const __restrict T = in.T;
  const double* const __restrict inv_mass = in.inv_mass;
  const double* const __restrict inv_inertia = in.inv_inertia;
  const std::size_t begin = in.begin, end = in.end;
#pragma omp simd
  for (std::size_t b = begin; b < end; ++b) {
    const double hm = h * inv_mass[b];
    put3(v, b, at3(v, b) + hm * at3(F, b));
    const double qw = q[4 * b + 3];
    const Vec3 qv = quat_vec(q, b);
    const Vec3 Lb = at3(L, b) + h * rotate(qw, -qv, at3(T, b));
    put3(L, b, Lb);
    const Vec3 wbody{inv_inertia[3 * b] * Lb.x, inv_inertia[3 * b + 1] * Lb.y,
                     inv_inertia[3 * b + 2] * Lb.z};
    put3(w, b, rotate(qw, qv, wbody));
  }
}

struct Kick {
  [[gnu::always_inline]] static void run(const RigidIn& in) { kick_lanes(in); }
};

struct PlaceIn {
  const double* x;  // body centres
  const double* q;  // orientations, xyzw
  const std::uint32_t* body;
  const double* offset;  // sphere offsets in the body frame
  double* xs;            // sphere centres
  const double* ref;     // sphere centres at the last neighbour build
  double limit2;
  std::size_t begin, end;
};

// sphere_world_positions(), rigid: x_s = x_b + q offset_s q*; then needs_rebuild()'s test.
[[gnu::always_inline]] inline bool place_lanes(const PlaceIn& in) {
  const double* const __restrict x = in.x;
  const double* const __restrict q = in.q;
  const std::uint32_t* const __restrict body = in.body;
  const double* const __restrict offset = in.offset;
  double* const __restrict xs = in.xs;
  const double* const __restrict ref = in.ref;
  const double limit2 = in.limit2;
  const std::size_t begin = in.begin, end = in.end;
  int moved = 0;
#pragma omp simd reduction(| : moved)
  for (std::size_t s = begin; s < end; ++s) {
    const std::size_t k = body[s];
    const Vec3 p = at3(x, k) + rotate(q[4 * k + 3], quat_vec(q, k), at3(offset, s));
    put3(xs, s, p);
    moved |= norm2(p - at3(ref, s)) > limit2 ? 1 : 0;
  }
  return moved != 0;
}

struct Place {
  [[gnu::always_inline]] static bool run(const PlaceIn& in) { return place_lanes(in); }
};

RigidIn rigid_in(const BodyRows& rows, BodyArrays& B) {
  return {rows, B.orientation.data()->coeffs().data(), B.angular_momentum_body.data()->data()};
}

static_assert(sizeof(Eigen::Quaterniond) == 4 * sizeof(double));
static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double));

}  // namespace

void BodyPass::advance_rigid(SolverState& s, BodyRange r) {
  const RigidIn in = rigid_in(body_rows(s, r), s.sys.bodies);
  if (!simd::run_at<Safe>(rigid_simd_, in)) {  // rare: a body may turn half a radian in a step
    verlet_first_half(s.sys.bodies, s.force, s.torque, s.sys.dt, s.sys.rotation, 1, r);
    predict(s, r);
    return;
  }
  if (s.roll_stop.empty())
    simd::run_at<Rigid<false>>(rigid_simd_, in);
  else
    simd::run_at<Rigid<true>>(rigid_simd_, in);
}

void BodyPass::kick_rigid(SolverState& s, BodyRange r) {
  simd::run_at<Kick>(rigid_simd_, rigid_in(body_rows(s, r), s.sys.bodies));
}

bool BodyPass::place_clump_spheres(SolverState& s, std::size_t lo, std::size_t hi) {
  const auto& B = s.sys.bodies;
  auto& S = s.sys.spheres;
  const std::size_t ns = S.size();
  if (!s.nlist.built_for(ns)) {  // no list yet: the positions, and a build
    refresh_positions(s, lo, hi);
    return true;
  }
  const PlaceIn in{B.position.data()->data(),
                   B.orientation.data()->coeffs().data(),
                   S.body.data(),
                   S.offset.data()->data(),
                   S.position.data()->data(),
                   s.nlist.reference_positions().data()->data(),
                   s.nlist.move_limit2(),
                   lo,
                   hi};
  return simd::run_at<Place>(rigid_simd_, in);
}

}  // namespace demkit::ref
