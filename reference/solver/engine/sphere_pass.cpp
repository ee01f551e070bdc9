// The per-body pass of a sphere scene (no clumps, isotropic spin): the first half-kick and
// drift, the dashpot prediction, force = gravity, the sphere centres and the skin test, in one
// loop over the calling thread's bodies that the compiler vectorises across bodies (`omp simd`,
// the widths of the batched pair kernel, chosen with it). Per body, the same IEEE operations in
// the same order as verlet_first_half() (kick_drift), predict(), refresh_positions() and
// NeighborList::needs_rebuild(); compiled like pair_batch.cpp (no contraction, no errno, no
// trapping) so that every width gives the same bits.
#include <cmath>
#include <limits>
#include <utility>

#include "reference/contact/rolling.hpp"
#include "reference/contact/vec3.hpp"
#include "reference/solver/engine/body_pass.hpp"
#include "reference/solver/engine/body_rows.hpp"
#include "reference/solver/engine/simd_dispatch.hpp"

namespace demkit::ref {

namespace {

struct SphereIn : BodyRows {  // x: the body centres, also the sphere centres' source
  double* xs;                 // sphere centres
  const double* ref;          // sphere centres at the last neighbour build (nullptr: not built)
  double limit2;
};

// KickFirst: the previous step's second half-kick (kick_lanes) deferred to here, done first with
// the same operations, so that v, w, F and T are read once for both half-kicks.
template <bool Rolling, bool Check, bool KickFirst>
[[gnu::always_inline]] inline bool sphere_lanes(const SphereIn& in) {
  const double dt = in.dt, h = 0.5 * dt, limit2 = in.limit2;
  const Vec3 g{in.g[0], in.g[1], in.g[2]};
  constexpr double inf = std::numeric_limits<double>::infinity();
  // Every pointer in a local: stores through them could otherwise alias `in` for the compiler.
  double* const __restrict x = in.x;
  double* const __restrict v = in.v;
  double* const __restrict w = in.w;
  double* const __restrict F = in.F;
  double* const __restrict T = in.T;
  double* const __restrict vp = in.vp;
  double* const __restrict wp = in.wp;
  double* const __restrict xs = in.xs;
  double* const __restrict roll_stop = in.roll_stop;
  const double* const __restrict inv_mass = in.inv_mass;
  const double* const __restrict mass = in.mass;
  const double* const __restrict inv_inertia = in.inv_inertia;
  const double* const __restrict inertia = in.inertia;
  const double* const __restrict ref = in.ref;
  const std::size_t begin = in.begin, end = in.end;
  int moved = 0;
#pragma omp simd reduction(| : moved)
  for (std::size_t b = begin; b < end; ++b) {
    const double hm = h * inv_mass[b], hi = h * inv_inertia[3 * b];
    const Vec3 f = at3(F, b);
    const Vec3 t = at3(T, b);
    const Vec3 v0 = KickFirst ? at3(v, b) + hm * f : at3(v, b);
    const Vec3 w0 = KickFirst ? at3(w, b) + hi * t : at3(w, b);
    const Vec3 vb = v0 + hm * f;
    const Vec3 xb = at3(x, b) + dt * vb;
    const Vec3 wb = w0 + hi * t;
    const Vec3 vpb = vb + hm * f, wpb = wb + hi * t;
    const double m = mass[b];
    const bool finite = std::abs(m) < inf;  // std::isfinite(m)
    const Vec3 fg = m * g;
    put3(v, b, vb);
    put3(x, b, xb);
    put3(w, b, wb);
    put3(vp, b, vpb);
    put3(wp, b, wpb);
    put3(F, b, select(finite, fg, Vec3{}));
    put3(T, b, Vec3{});
    if constexpr (Rolling)
      roll_stop[b] = rolling_stop_torque(inertia[3 * b], std::sqrt(norm2(wb)), dt);
    put3(xs, b, xb);
    if constexpr (Check) {
      const Vec3 d = xb - at3(ref, b);
      moved |= norm2(d) > limit2 ? 1 : 0;
    }
  }
  return moved != 0;
}

template <bool R, bool C, bool K> struct Spheres {
  [[gnu::always_inline]] static bool run(const SphereIn& in) { return sphere_lanes<R, C, K>(in); }
};

// The second half-kick, isotropic (kick() of rigid_body.cpp): v += (h / m) F, w += (h / I) T.
[[gnu::always_inline]] inline void kick_lanes(const BodyRows& in) {
  const double h = 0.5 * in.dt;
  double* const __restrict v = in.v;
  double* const __restrict w = in.w;
  const double* const __restrict F = in.F;
  const double* const __restrict T = in.T;
  const double* const __restrict inv_mass = in.inv_mass;
  const double* const __restrict inv_inertia = in.inv_inertia;
  const std::size_t begin = in.begin, end = in.end;
#pragma omp simd
  for (std::size_t b = begin; b < end; ++b) {
    const double hm = h * inv_mass[b], hi = h * inv_inertia[3 * b];
    for (int c = 0; c < 3; ++c) {
      v[3 * b + c] += hm * F[3 * b + c];
      w[3 * b + c] += hi * T[3 * b + c];
    }
  }
}

struct Kick {
  [[gnu::always_inline]] static void run(const BodyRows& in) { kick_lanes(in); }
};

}  // namespace

BodyRows BodyPass::body_rows(SolverState& s, BodyRange r) {
  auto& B = s.sys.bodies;
  BodyRows in{};
  in.x = B.position.data()->data();
  in.v = B.velocity.data()->data();
  in.w = B.omega.data()->data();
  in.F = s.force.data()->data();
  in.T = s.torque.data()->data();
  in.vp = s.vpred.data()->data();
  in.wp = s.wpred.data()->data();
  in.roll_stop = s.roll_stop.data();
  in.inv_mass = B.inv_mass.data();
  in.mass = B.mass.data();
  in.inv_inertia = B.inv_inertia.data()->data();
  in.inertia = B.inertia.data()->data();
  in.g[0] = s.sys.gravity.x();
  in.g[1] = s.sys.gravity.y();
  in.g[2] = s.sys.gravity.z();
  in.dt = s.sys.dt;
  in.begin = r.begin;
  in.end = r.end;
  return in;
}

void BodyPass::kick_spheres(SolverState& s, BodyRange r) {
  simd::run_at<Kick>(simd_, body_rows(s, r));
}

bool BodyPass::advance_spheres(SolverState& s, BodyRange r, bool kick_first) {
  const std::size_t ns = s.sys.spheres.size();
  const bool built = s.nlist.built_for(ns);
  const SphereIn in{body_rows(s, r), s.sys.spheres.position.data()->data(),
                    built ? s.nlist.reference_positions().data()->data() : nullptr,
                    s.nlist.move_limit2()};
  // The scalar kernel's scenes take the SSE2 loop (the width only decides speed, not bits).
  const SimdWidth w = simd_ == SimdWidth::scalar ? SimdWidth::sse2 : simd_;
  const int code = (s.roll_stop.empty() ? 0 : 4) + (built ? 2 : 0) + (kick_first ? 1 : 0);
  bool moved = false;
  const auto pick = [&]<int... K>(std::integer_sequence<int, K...>) {
    ((code == K
          ? void(moved = simd::run_at<Spheres<(K & 4) != 0, (K & 2) != 0, (K & 1) != 0>>(w, in))
          : void()),
     ...);
  };
  pick(std::make_integer_sequence<int, 8>{});
  return moved || !built;
}

}  // namespace demkit::ref
