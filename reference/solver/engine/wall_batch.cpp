// The batched wall pass (wall_pass.hpp): the contacts of one plane or inside-cylinder wall with
// its candidate spheres, across SIMD lanes, for the linear (EEPA n = chi = 1) wall law without
// rolling friction — the walls of the shared bed and of most packing scenes. By blocks of
// kBlock candidates:
//
//   1. the candidates' input is gathered into rows in candidate order (scalar loads and stores);
//   2. geometry and law for every lane of the block (`omp simd`, the width of the pair kernel),
//      the wall_contact() geometry written as selections, then the kinematics and the law that
//      the scalar path calls too (kinematics.hpp, law.hpp: eepa_contact); a lane off the cylinder's
//      axial range (an end-circle contact) is marked for the scalar path;
//   3. in candidate order: the results into the wall slots (wall_forces' slots), the history of
//      a contact that ended reset, the marked lanes through the scalar path.
//
// Bits: every lane performs the IEEE operations of the scalar path in the same order (no
// contraction: -ffp-contract=off for this file), so the wall slots are the scalar path's bit for
// bit (BedChecksum and the every-width tests of test_bed_checksum.cpp cover it).
#include <algorithm>
#include <cmath>
#include <limits>

#include "reference/contact/kinematics.hpp"
#include "reference/contact/law.hpp"
#include "reference/contact/vec3.hpp"
#include "reference/solver/engine/simd_dispatch.hpp"
#include "reference/solver/engine/wall_pass.hpp"

namespace demkit::ref {

namespace {

constexpr std::size_t kBlock = 128;

enum InRow : int { Px, Py, Pz, R, Bx, By, Bz, Vx, Vy, Vz, Wx, Wy, Wz, M, S0x, S0y, S0z, kInRows };
enum OutRow : int { Mode, Fx, Fy, Fz, Qx, Qy, Qz, Fn, Sx, Sy, Sz, kOutRows };

// Mode of a lane: not touching, touching (results in the rows), or for the scalar path.
constexpr double kApart = 0, kTouching = 1, kScalar = 2;

constexpr std::size_t kScratch = (std::size_t{kInRows} + std::size_t{kOutRows}) * kBlock;

struct WallIn {
  std::size_t count;
  const double* rows;  // kInRows rows of kBlock
  const EepaCoeffs* c;
  const WallGeometry* g;
  Vec3 vw;  // wall velocity
  double dt;
  double* out;  // kOutRows rows of kBlock
};

[[gnu::always_inline]] inline Vec3 divide(const Vec3& a, double s) {
  return {a.x / s, a.y / s, a.z / s};
}

template <bool Cylinder, bool Tangential, bool TotalNormal>
[[gnu::always_inline]] inline void wall_lanes(const WallIn& in) {
  const EepaCoeffs c = *in.c;
  const WallGeometry& g = *in.g;
  const Vec3 gp = Vec3(g.point), gn = Vec3(g.normal);
  const double gR = g.radius, zmin = g.zmin, zmax = g.zmax;
  const Vec3 vw = in.vw;
  const double dt = in.dt;
  const double* const r = in.rows;
  double* const o = in.out;
#pragma omp simd
  for (std::size_t t = 0; t < in.count; ++t) {
    const Vec3 x = row3(r, kBlock, Px, t);
    const double rad = r[R * kBlock + t];
    const Vec3 rel = x - gp;
    // wall_contact(): plane_contact() or cylinder_inside_contact(), after surely_apart()
    double mode, delta;
    Vec3 n;
    if constexpr (Cylinder) {
      const double s = dot(rel, gn);
      const Vec3 radial = rel - s * gn;
      const double rho2 = norm2(radial);
      const bool in_range = (s >= zmin) & (s <= zmax);
      const double gap0 = gR - rad;
      const bool apart = in_range & !(gR <= rad) & (rho2 <= gap0 * gap0);  // surely_apart()
      const double rho = std::sqrt(rho2);
      const Vec3 u = divide(radial, rho);
      const double gap = gR - rho;
      const bool face = in_range & (gap < rad) & (rho2 != 0.0);
      mode = apart ? kApart : face ? kTouching : in_range || rho2 == 0.0 ? kApart : kScalar;
      delta = rad - gap;
      n = -u;
    } else {
      const double d = dot(rel, gn);
      mode = d < rad ? kTouching : kApart;
      delta = rad - d;
      n = gn;
    }
    // wall_contact_force(): the sphere centre's velocity, the arm, the relative velocity
    // (kinematics.hpp), then the law with a fresh normal state (the linear law keeps none)
    const Vec3 lever = x - row3(r, kBlock, Bx, t);
    const Vec3 wb = row3(r, kBlock, Wx, t);
    const Vec3 v_centre = point_velocity(row3(r, kBlock, Vx, t), wb, lever);
    const Vec3 arm = wall_arm(rad, delta, n);
    const Vec3 vrel = wall_relative_velocity(v_centre, wb, arm, vw);
    const double sqrt_m = std::sqrt(r[M * kBlock + t]);
    Vec3 spring = Tangential ? row3(r, kBlock, S0x, t) : Vec3{};
    const EepaContact e = eepa_contact<true, Tangential, true>(
        c, TotalNormal ? FrictionLimit::total_normal : FrictionLimit::eq13, n, vrel, delta, sqrt_m,
        0.0, spring, dt);
    const Vec3 F = e.force();
    const double f_n = e.normal.f_n;
    const Vec3 q = cross(arm, F) + cross(lever, F);
    o[Mode * kBlock + t] = mode;
    put_row3(o, kBlock, Fx, t, F);
    put_row3(o, kBlock, Qx, t, q);
    o[Fn * kBlock + t] = f_n;
    put_row3(o, kBlock, Sx, t, spring);
  }
}

template <bool C, bool T, bool N> struct Walls {
  [[gnu::always_inline]] static void run(const WallIn& in) { wall_lanes<C, T, N>(in); }
};
template <bool C> void wall_law_at(SimdWidth w, bool tangential, bool total, const WallIn& in) {
  if (!tangential)
    simd::run_at<Walls<C, false, false>>(w, in);
  else if (total)
    simd::run_at<Walls<C, true, true>>(w, in);
  else
    simd::run_at<Walls<C, true, false>>(w, in);
}

}  // namespace

bool WallPass::batch_takes(const SolverState& s, std::size_t w) const {
  if (simd_ == SimdWidth::scalar) return false;
  const WallLaw& law = s.sys.walls.law[w];
  const WallKind kind = s.sys.walls.geometry[w].kind;
  return law.kind == LawKind::eepa && law.eepa.n_is_one && law.eepa.chi_is_n && !(law.mu_r > 0) &&
         law.eepa.friction_limit != FrictionLimit::positive_normal &&
         (kind == WallKind::plane || kind == WallKind::cylinder_inside);
}

void WallPass::batch(SolverState& st, const Team& team, std::size_t w) {
  const auto& W = st.sys.walls;
  const std::size_t nw = W.size();
  const auto& S = st.sys.spheres;
  const auto& bodies = st.sys.bodies;
  const WallLaw& law = W.law[w];
  const auto& cand = cand_[w];
  const BodyRange mine = share(st, team, cand, Team::slot());
  std::vector<double>& rows = scratch_[Team::slot().me];
  if (rows.size() < kScratch) rows.resize(kScratch);
  double* const r = rows.data();
  double* const o = r + kInRows * kBlock;
  const WallIn in0{0, r, &law.eepa, &W.geometry[w], Vec3(W.velocity[w]), st.sys.dt, o};
  const bool cylinder = W.geometry[w].kind == WallKind::cylinder_inside;
  const bool tangential = law.tangential;
  const bool total = law.eepa.friction_limit == FrictionLimit::total_normal;
  std::uint8_t* const wtouch = st.wall_history.data<history::Touching>();
  TangentialState* const wt = st.wall_history.data<history::Spring>();
  for (std::size_t b0 = mine.begin; b0 < mine.end; b0 += kBlock) {
    const std::size_t nb = std::min(kBlock, mine.end - b0);
    // 1. gather
    for (std::size_t t = 0; t < nb; ++t) {
      const std::size_t s = cand[b0 + t];
      const std::uint32_t b = S.body[s];
      put_row3(r, kBlock, Px, t, Vec3(S.position[s]));
      r[R * kBlock + t] = S.radius[s];
      put_row3(r, kBlock, Bx, t, Vec3(bodies.position[b]));
      put_row3(r, kBlock, Vx, t, Vec3(st.vpred[b]));
      put_row3(r, kBlock, Wx, t, Vec3(st.wpred[b]));
      r[M * kBlock + t] = bodies.mass[b];
      if (tangential) put_row3(r, kBlock, S0x, t, Vec3(wt[s * nw + w].f_ts));
    }
    // 2. the lanes
    WallIn in = in0;
    in.count = nb;
    if (cylinder)
      wall_law_at<true>(simd_, tangential, total, in);
    else
      wall_law_at<false>(simd_, tangential, total, in);
    // 3. into the slots, in candidate order
    for (std::size_t t = 0; t < nb; ++t) {
      const std::size_t s = cand[b0 + t];
      const std::size_t slot = s * nw + w;
      const double mode = o[Mode * kBlock + t];
      if (mode == kScalar) {
        contact_scalar(st, w, s);
        continue;
      }
      if (mode == kApart) {
        end_contact(st, slot);
        continue;
      }
      wtouch[slot] = 1;
      if (tangential) wt[slot].f_ts = {o[Sx * kBlock + t], o[Sy * kBlock + t], o[Sz * kBlock + t]};
      wf_[slot] = {o[Fx * kBlock + t], o[Fy * kBlock + t], o[Fz * kBlock + t]};
      wtq_[slot] = {o[Qx * kBlock + t], o[Qy * kBlock + t], o[Qz * kBlock + t]};
      wfn_[slot] = o[Fn * kBlock + t];
    }
  }
}

}  // namespace demkit::ref
