// The scalar pair kernel of the pair pass (one pair at a time, through contact_force(); scenes the
// batched kernel of pair_batch.cpp does not take, and its bitwise reference in the tests): one
// specialisation per scene feature set (clumps, tangential, rolling, Hertz–Mindlin), chosen once
// at construction; sqrt(m*) cached per listed pair.
#include <algorithm>
#include <cmath>
#include <utility>

#include "reference/contact/kinematics.hpp"
#include "reference/contact/law.hpp"
#include "reference/contact/rolling.hpp"
#include "reference/contact/vec3.hpp"
#include "reference/solver/engine/pair_pass.hpp"

namespace demkit::ref {

namespace {
using V3 = Eigen::Vector3d;
}  // namespace

template <bool C, bool T, bool R, bool H> void PairPass::pick() {
  fused_ = &PairPass::pair_forces<C, T, R, H, true>;
  stored_ = &PairPass::pair_forces<C, T, R, H, false>;
}

// Every code 0..7 is instantiated; the one equal to `code` is picked (any other code: 7, the
// most general kernel).
template <bool H> void PairPass::pick_for(int code) {
  const int c = code >= 0 && code < 7 ? code : 7;
  const auto pick_code = [&]<int... K>(std::integer_sequence<int, K...>) {
    ((c == K ? pick<(K & 4) != 0, (K & 2) != 0, (K & 1) != 0, H>() : void()), ...);
  };
  pick_code(std::make_integer_sequence<int, 8>{});
}

void PairPass::select(const SolverState& s) {
  if (select_batch(s)) return;
  simd_ = SimdWidth::scalar;
  // generic_kernel: the most general EEPA kernel; a scene with Hertz–Mindlin pairs always gets
  // a Hertz–Mindlin instantiation (the EEPA ones do not know the law).
  const Features& feat = s.feat;
  const int code = s.opt.generic_kernel
                       ? 7
                       : (feat.clumps ? 4 : 0) + (feat.tangential ? 2 : 0) + (feat.rolling ? 1 : 0);
  if (feat.hertz_mindlin)
    pick_for<true>(code);
  else
    pick_for<false>(code);
}

void PairPass::cache_pair_masses(const SolverState& s) {
  // sqrt(m*) of every listed pair (the dashpots scale with it; body masses never change) and
  // (ri + rj)^2 (the batched kernel's touching test, no radius load per pair).
  const auto first = s.nlist.first(), second = s.nlist.second();
  const auto& B = s.sys.spheres.body;
  const auto& rad = s.sys.spheres.radius;
  const auto& inv = s.sys.bodies.inv_mass;
  sqrt_mstar_.resize(s.nlist.size());
  rs2_.resize(s.nlist.size());
  for (std::size_t k = 0; k < s.nlist.size(); ++k) {
    const double inv_sum = inv[B[first[k]]] + inv[B[second[k]]];
    sqrt_mstar_[k] = inv_sum > 0 ? std::sqrt(1.0 / inv_sum) : 0.0;
    const double rs = rad[first[k]] + rad[second[k]];
    rs2_[k] = rs * rs;
  }
}

template <bool Clumps, bool Tangential, bool Rolling, bool HertzMindlin, bool Fused>
[[gnu::flatten]] void PairPass::pair_forces(SolverState& s, const Team& team) {
  const auto first = s.nlist.first(), second = s.nlist.second();
  const auto& S = s.sys.spheres;
  const auto& bodies = s.sys.bodies;
  const double dt = s.sys.dt;
  // One particle type (most scenes): the law is read once, not looked up per pair.
  const PairLaw* const only_law = s.sys.types == 1 ? &s.sys.pair_law[0] : nullptr;
  // Data pointers held in locals: the per-pair byte store to `touching` may alias any object, so
  // members read through `this` would be reloaded after it on every pair; locals are not.
  const V3* const pos = S.position.data();
  const double* const rad = S.radius.data();
  const std::uint32_t* const body = S.body.data();
  const V3* const vpred = s.vpred.data();
  const V3* const wpred = s.wpred.data();
  const double* const sqrt_mstar = sqrt_mstar_.data();
  std::uint8_t* const touching = s.pair_history.data<history::Touching>();
  NormalState* const pn = s.pair_history.data<history::Normal>();
  TangentialState* const pt = s.pair_history.data<history::Spring>();
  double* const pfn = s.pair_history.data<history::NormalForce>();
  double* const pfhys = s.pair_history.data<history::HysteresisForce>();
  V3* const force = s.force.data();
  V3* const torque = s.torque.data();
  V3* const pf = pf_.data();
  V3* const pti = pti_.data();
  V3* const ptj = ptj_.data();
  // Fused: one thread computes and accumulates in pair order. Otherwise each thread stores the
  // results of its share of the pairs in their slots and gather_contacts() adds them to every
  // body in the same pair order, so both give the same bits.
  const BodyRange mine = team.share(s.nlist.size());
  for (std::size_t k = mine.begin; k < mine.end; ++k) {
    const std::uint32_t i = first[k], j = second[k];
    const V3 d = pos[i] - pos[j];
    const double dist2 = d.squaredNorm();
    const double ri = rad[i], rj = rad[j], rs = ri + rj;
    if (dist2 >= rs * rs) {
      if (touching[k]) {  // separation: the contact and its history end
        s.pair_history.reset(k);
        if constexpr (!Fused) {  // slots back to +0 (gather_contacts)
          pf_[k].setZero();
          pti_[k].setZero();
          ptj_[k].setZero();
        }
      }
      continue;
    }
    touching[k] = 1;
    const std::uint32_t bi = Clumps ? body[i] : i, bj = Clumps ? body[j] : j;
    // Normal, overlap, levers and relative velocity (kinematics.hpp, as the batched pass).
    const Vec3 vi = load(vpred[bi]), vj = load(vpred[bj]);
    const PairContact pc =
        Clumps
            ? pair_contact<true>(Vec3(d), ri, rj, vi, vj, load(wpred[bi]), load(wpred[bj]),
                                 load(pos[j]), load(bodies.position[bi]), load(bodies.position[bj]))
            : pair_contact<false>(Vec3(d), ri, rj, vi - vj, Vec3{}, load(wpred[bi]),
                                  load(wpred[bj]), Vec3{}, Vec3{}, Vec3{});
    const PairLaw& law = only_law ? *only_law : s.sys.law(S.type[i], S.type[j]);
    ContactKinematics kin;
    kin.normal = pc.n().eigen();
    kin.v_rel = pc.v_rel().eigen();
    kin.delta = pc.delta;
    kin.sqrt_m_star = sqrt_mstar[k];
    if constexpr (HertzMindlin) {  // SPEC §4 between two particles: R* and m* of this pair
      kin.m_star = kin.sqrt_m_star * kin.sqrt_m_star;
      kin.R_star = ri * rj / rs;
    }
    kin.dt = dt;
    TangentialState no_spring;
    const ContactForce cf = contact_force<Tangential, true, HertzMindlin>(
        law, kin, pn[k], Tangential ? pt[k] : no_spring);
    const Vec3 F(cf.force);
    const PairTorques tq = pair_torques<Clumps>(pc, F);
    Vec3 ti = tq.ti(), tj = tq.tj();
    if constexpr (Rolling) {
      if (law.mu_r > 0) {
        ti = ti + rolling_torque(law.mu_r, cf.f_hys, rolling_arm_i<Clumps>(pc),
                                 load(bodies.omega[bi]), s.roll_stop[bi]);
        tj = tj + rolling_torque(law.mu_r, cf.f_hys, rolling_arm_j<Clumps>(pc),
                                 load(bodies.omega[bj]), s.roll_stop[bj]);
      }
    }
    pfn[k] = cf.f_n;
    pfhys[k] = cf.f_hys;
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
