// The pair kernel of the Solver: one specialisation per scene feature set (clumps, tangential,
// rolling, Hertz–Mindlin), chosen once at construction; sqrt(m*) cached per listed pair.
#include <cmath>
#include <utility>

#include "reference/contact/law.hpp"
#include "reference/contact/rolling.hpp"
#include "reference/contact/vec3.hpp"
#include "reference/solver/share.hpp"
#include "reference/solver/solver.hpp"

namespace demkit::ref {

namespace {
using V3 = Eigen::Vector3d;
}  // namespace

template <bool C, bool T, bool R, bool H> void Solver::pick() {
  pair_fused_ = &Solver::pair_forces<C, T, R, H, true>;
  pair_stored_ = &Solver::pair_forces<C, T, R, H, false>;
}

// Every code 0..7 is instantiated; the one equal to `code` is picked (any other code: 7, the
// most general kernel).
template <bool H> void Solver::pick_for(int code) {
  const int c = code >= 0 && code < 7 ? code : 7;
  const auto pick_code = [&]<int... K>(std::integer_sequence<int, K...>) {
    ((c == K ? pick<(K & 4) != 0, (K & 2) != 0, (K & 1) != 0, H>() : void()), ...);
  };
  pick_code(std::make_integer_sequence<int, 8>{});
}

void Solver::select_kernels() {
  if (select_batch_kernels()) return;
  simd_ = SimdWidth::scalar;
  // generic_kernel: the most general EEPA kernel; a scene with Hertz–Mindlin pairs always gets
  // a Hertz–Mindlin instantiation (the EEPA ones do not know the law).
  const int code = opt_.generic_kernel ? 7
                                       : (feat_.clumps ? 4 : 0) + (feat_.tangential ? 2 : 0) +
                                             (feat_.rolling ? 1 : 0);
  if (feat_.hertz_mindlin)
    pick_for<true>(code);
  else
    pick_for<false>(code);
}

void Solver::cache_pair_masses() {
  // sqrt(m*) of every listed pair (the dashpots scale with it); body masses never change.
  const auto first = nlist_.first(), second = nlist_.second();
  const auto& B = sys_.spheres.body;
  const auto& inv = sys_.bodies.inv_mass;
  pair_sqrt_mstar_.resize(nlist_.size());
  for (std::size_t k = 0; k < nlist_.size(); ++k) {
    const double inv_sum = inv[B[first[k]]] + inv[B[second[k]]];
    pair_sqrt_mstar_[k] = inv_sum > 0 ? std::sqrt(1.0 / inv_sum) : 0.0;
  }
}

template <bool Clumps, bool Tangential, bool Rolling, bool HertzMindlin, bool Fused>
[[gnu::flatten]] void Solver::pair_forces() {
  const auto first = nlist_.first(), second = nlist_.second();
  const auto& S = sys_.spheres;
  const auto& bodies = sys_.bodies;
  const double dt = sys_.dt;
  // One particle type (most scenes): the law is read once, not looked up per pair.
  const PairLaw* const only_law = sys_.types == 1 ? &sys_.pair_law[0] : nullptr;
  // Data pointers held in locals: the per-pair byte store to touching_ may alias any object, so
  // members read through `this` would be reloaded after it on every pair; locals are not.
  const V3* const pos = S.position.data();
  const double* const rad = S.radius.data();
  const std::uint32_t* const body = S.body.data();
  const V3* const vpred = vpred_.data();
  const V3* const wpred = wpred_.data();
  const double* const sqrt_mstar = pair_sqrt_mstar_.data();
  std::uint8_t* const touching = touching_.data();
  NormalState* const pn = pn_.data();
  TangentialState* const pt = pt_.data();
  double* const pfn = pfn_.data();
  double* const pfhys = pfhys_.data();
  V3* const force = force_.data();
  V3* const torque = torque_.data();
  V3* const pf = pf_.data();
  V3* const pti = pti_.data();
  V3* const ptj = ptj_.data();
  // Fused: one thread computes and accumulates in pair order. Otherwise each thread stores the
  // results of its share of the pairs in their slots and gather_contacts() adds them to every
  // body in the same pair order, so both give the same bits.
  const BodyRange mine = share(nlist_.size());
  for (std::size_t k = mine.begin; k < mine.end; ++k) {
    const std::uint32_t i = first[k], j = second[k];
    const Vec3 pi = load(pos[i]), pj = load(pos[j]);
    const Vec3 d = pi - pj;
    const double dist2 = norm2(d);
    const double ri = rad[i], rj = rad[j], rs = ri + rj;
    if (dist2 >= rs * rs) {
      if (touching[k]) {  // separation: the contact and its history end
        touching[k] = 0;
        pn[k] = NormalState{};
        if constexpr (Tangential) pt[k] = TangentialState{};
        pfn[k] = 0;
        pfhys[k] = 0;
        if constexpr (!Fused) {  // slots back to +0 (gather_contacts)
          pf_[k].setZero();
          pti_[k].setZero();
          ptj_[k].setZero();
        }
      }
      continue;
    }
    touching[k] = 1;
    const double dist = std::sqrt(dist2);
    const Vec3 n = d * (1.0 / dist);  // from j to i
    const double delta = rs - dist;
    const std::uint32_t bi = Clumps ? body[i] : i, bj = Clumps ? body[j] : j;
    // Levers from the body centres to the contact point (the middle of the overlap). For
    // spheres they are -ai n and +aj n, which folds both spin terms into one cross product.
    Vec3 li, lj, vrel;
    double ai = 0, aj = 0;
    const Vec3 vi = load(vpred[bi]), vj = load(vpred[bj]);
    const Vec3 wi = load(wpred[bi]), wj = load(wpred[bj]);
    if constexpr (Clumps) {
      const Vec3 c = pj + (rj - 0.5 * delta) * n;
      li = c - load(bodies.position[bi]);
      lj = c - load(bodies.position[bj]);
      vrel = (vi + cross(wi, li)) - (vj + cross(wj, lj));
    } else {
      ai = ri - 0.5 * delta;
      aj = rj - 0.5 * delta;
      vrel = (vi - vj) - cross(ai * wi + aj * wj, n);
    }
    const PairLaw& law = only_law ? *only_law : sys_.law(S.type[i], S.type[j]);
    Vec3 F;
    double f_n, f_hys;
    if (HertzMindlin && law.kind == LawKind::hertz_mindlin) {
      // SPEC §4 between two particles: R* and m* of this pair
      ContactKinematics kin;
      kin.normal = n.eigen();
      kin.v_rel = vrel.eigen();
      kin.delta = delta;
      kin.sqrt_m_star = sqrt_mstar[k];
      kin.m_star = kin.sqrt_m_star * kin.sqrt_m_star;
      kin.R_star = ri * rj / rs;
      kin.dt = dt;
      TangentialState no_spring;
      const ContactForce cf =
          contact_force<Tangential, false, true>(law, kin, pn[k], Tangential ? pt[k] : no_spring);
      F = Vec3(cf.force);
      f_n = cf.f_n;
      f_hys = cf.f_hys;
    } else {
      // EEPA (SPEC §1–3): the arithmetic of contact_force() on Vec3.
      const EepaCoeffs& c = law.eepa;
      const double sqrt_m = sqrt_mstar[k];
      const double vn = dot(vrel, n);
      const NormalForce nf = eepa_normal(c, c.damping_n * sqrt_m, pn[k], delta, -vn);
      f_n = nf.f_n;
      f_hys = nf.f_hys;
      F = nf.f_n * n;
      if constexpr (Tangential) {
        if (law.tangential) {
          const double fct = friction_limit(c, nf, delta);
          Vec3 f_ts = load(pt[k].f_ts), f_t;
          tangential_step(c.kt, c.damping_t * sqrt_m, fct, f_ts, n, vrel - vn * n, dt, f_t);
          store(pt[k].f_ts, f_ts);
          F = F + f_t;
        }
      }
    }
    Vec3 ti, tj;
    if constexpr (Clumps) {
      ti = cross(li, F);
      tj = -cross(lj, F);
    } else {
      const Vec3 c = cross(n, F);
      ti = (-ai) * c;
      tj = (-aj) * c;
    }
    if constexpr (Rolling) {
      if (law.mu_r > 0) {
        const double Ri = Clumps ? std::sqrt(norm2(li)) : ai,
                     Rj = Clumps ? std::sqrt(norm2(lj)) : aj;
        ti = ti + Vec3(rolling_torque(law.mu_r, f_hys, Ri, bodies.omega[bi], roll_stop_[bi]));
        tj = tj + Vec3(rolling_torque(law.mu_r, f_hys, Rj, bodies.omega[bj], roll_stop_[bj]));
      }
    }
    pfn[k] = f_n;
    pfhys[k] = f_hys;
    if constexpr (Fused) {
      add_to(force[bi], F);
      sub_from(force[bj], F);
      add_to(torque[bi], ti);
      add_to(torque[bj], tj);
    } else {
      store(pf[k], F);
      store(pti[k], ti);
      store(ptj[k], tj);
    }
  }
}

}  // namespace demkit::ref
