// The batched pair kernel of the pair pass (one particle type, EEPA with n = chi = 1: the bed and
// the paper's cases). Three passes over the calling thread's share of the listed pairs:
//
//   A. touching test on every listed pair (one compare, no root): the touching ones are written
//      to a compact list without a data-dependent jump, and for spheres their centre offset to
//      the law's input rows, which pass B's gather then skips; a pair that has just separated
//      gets its history reset (rare, predictable);
//   B. the contact law on the compact list, one loop that the compiler vectorises across pairs
//      (`omp simd`: 2 pairs per SSE2 instruction, 4 with AVX2, 8 with AVX-512, chosen once at
//      run time from the CPU). The EEPA branches, the spring projection and the Coulomb cap are
//      evaluated for every lane and selected, so no pair waits for a mispredicted jump. Results
//      go to structure-of-arrays rows, one per quantity;
//   C. in pair order, on one lane at a time: the new history and forces are written back, the
//      rolling couple added (its cap needs the body's spin), and the forces summed into the
//      bodies (one thread) or stored in the pair's slots (several threads).
//
// Bits: pass B performs, per pair, the same IEEE operations in the same order as the scalar
// kernel (pair_kernel.cpp) — selection instead of jumps changes which results are kept, not how
// they are computed; no multiply-add is contracted (-ffp-contract=off for this file, see
// CMakeLists.txt); pass C sums in pair order. So every width gives the scalar kernel's bits
// (BedChecksum and test_solver's SimdWidths tests run each width the CPU has).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "reference/contact/kinematics.hpp"
#include "reference/contact/law.hpp"
#include "reference/contact/rolling.hpp"
#include "reference/contact/vec3.hpp"
#include "reference/solver/engine/pair_pass.hpp"
#include "reference/solver/engine/simd_dispatch.hpp"

namespace demkit::ref {

namespace {

// Touching pairs per block of passes B and C: the output rows of a block (kRows x kBlock
// doubles, 17 kB) stay in L1 between the law and the sums.
constexpr std::size_t kBlock = 128;

// Rows of pass B's output, each `cap` doubles.
enum Row : int {
  Fx,
  Fy,
  Fz,  // force on the first sphere's body
  Tix,
  Tiy,
  Tiz,  // torque on the first body
  Tjx,
  Tjy,
  Tjz,  // torque on the second body
  Fn,
  Fhys,  // normal force, hysteretic force
  Dpn,   // new plastic history delta_p^n
  Sx,
  Sy,
  Sz,  // new tangential spring
  ArmI,
  ArmJ,  // rolling arms (contact point to each body's centre of mass)
  kRows
};

// Rows of a block's input, gathered in pair order by pack_block() so that the law reads every
// quantity with whole-vector loads (the compiler would otherwise emulate a gather per lane).
enum InRow : int {
  Dx,
  Dy,
  Dz,  // centre of the first sphere minus centre of the second
  Ri,
  Rj,  // radii
  Vix,
  Viy,
  Viz,
  Vjx,
  Vjy,
  Vjz,  // predicted body velocities
  Wix,
  Wiy,
  Wiz,
  Wjx,
  Wjy,
  Wjz,  // predicted body spins
  SqM,  // sqrt of the pair's effective mass
  Dp0,  // plastic history delta_p^n
  S0x,
  S0y,
  S0z,  // tangential spring
  kSphereRows,
  Pjx = kSphereRows,  // clumps: centre of the second sphere, and both body centres
  Pjy,
  Pjz,
  Bix,
  Biy,
  Biz,
  Bjx,
  Bjy,
  Bjz,
  kInRows
};

struct BatchIn {
  std::size_t count;
  const double* rows;  // kInRows rows of `cap` doubles (pack_block)
  const EepaCoeffs* c;
  double dt;
  double* out;  // kRows rows of `cap` doubles
  std::size_t cap;
};

static_assert(sizeof(NormalState) == sizeof(double));
static_assert(sizeof(TangentialState) == 3 * sizeof(double));

// One pair of pass B: the kinematics (kinematics.hpp) and the law (law.hpp, eepa_contact) that
// pair_forces() calls too, here across lanes. Every Vec3 is initialised once (the vectoriser
// cannot take a reassigned aggregate), and what depends on the law is a template parameter or a
// value, not a branch.
template <bool Clumps, bool Tangential, bool TotalNormal>
[[gnu::always_inline]] inline void law_lanes(const BatchIn& in) {
  const EepaCoeffs c = *in.c;
  const double dt = in.dt;
  double* const o = in.out;
  const std::size_t cap = in.cap;
  const double* const r = in.rows;
#pragma omp simd
  for (std::size_t t = 0; t < in.count; ++t) {
    const double ri = r[Ri * cap + t], rj = r[Rj * cap + t];
    // Spheres: the Vix rows hold vi - vj (pack_block), the Vjx rows are not written.
    const Vec3 wi = row3(r, cap, Wix, t);
    const Vec3 wj = row3(r, cap, Wjx, t);
    const PairContact pc =
        Clumps ? pair_contact<true>(row3(r, cap, Dx, t), ri, rj, row3(r, cap, Vix, t),
                                    row3(r, cap, Vjx, t), wi, wj, row3(r, cap, Pjx, t),
                                    row3(r, cap, Bix, t), row3(r, cap, Bjx, t))
               : pair_contact<false>(row3(r, cap, Dx, t), ri, rj, row3(r, cap, Vix, t), Vec3{}, wi,
                                     wj, Vec3{}, Vec3{}, Vec3{});
    const double sqrt_m = r[SqM * cap + t];
    // The law (law.hpp: eepa_contact, n = chi = 1); delta <= 0 (a rounding case) ends the contact.
    Vec3 spring = Tangential ? row3(r, cap, S0x, t) : Vec3{};
    const EepaContact e = eepa_contact<true, Tangential, true>(
        c, TotalNormal ? FrictionLimit::total_normal : FrictionLimit::eq13, pc.n(), pc.v_rel(),
        pc.delta, sqrt_m, r[Dp0 * cap + t], spring, dt);
    const Vec3 F = e.force();
    const PairTorques tq = pair_torques<Clumps>(pc, F);
    const Vec3 ti = tq.ti(), tj = tq.tj();
    const double f_n = e.normal.f_n, f_hys = e.normal.f_hys, dpn_new = e.normal.delta_p_n;
    put_row3(o, cap, Fx, t, F);
    put_row3(o, cap, Tix, t, ti);
    put_row3(o, cap, Tjx, t, tj);
    o[Fn * cap + t] = f_n;
    o[Fhys * cap + t] = f_hys;
    o[Dpn * cap + t] = dpn_new;
    if constexpr (Tangential) {
      put_row3(o, cap, Sx, t, spring);
    }
    o[ArmI * cap + t] = rolling_arm_i<Clumps>(pc);
    o[ArmJ * cap + t] = rolling_arm_j<Clumps>(pc);
  }
}

// Gathers a block's input rows in pair order, one pair at a time: plain loads and stores, which
// cost less than the per-lane emulated gathers the vectoriser would otherwise emit in the law.
struct PackIn {
  const std::uint32_t* first;
  const std::uint32_t* second;
  const std::uint32_t* list;
  const std::uint32_t* hist;  // Mirror: per pair of `list`, the index of its state in pn and pt
  std::size_t count;
  const double* pos;
  const double* rad;
  const std::uint32_t* body;
  const double* bpos;
  const double* vpred;
  const double* wpred;
  const double* sqrt_mstar;
  const double* pn;  // delta_p^n per listed pair
  const double* pt;  // tangential springs, xyz per listed pair
  double* rows;      // kInRows rows of `cap` doubles
  std::size_t cap;
};

// Mirror: the pairs' state is read at p.hist[t] (shared pairs, owner mode), otherwise at the pair.
template <bool Clumps, bool Tangential, bool Mirror> void pack_block(const PackIn& p) {
  double* const r = p.rows;
  const std::size_t cap = p.cap;
  for (std::size_t t = 0; t < p.count; ++t) {
    const std::uint32_t k = p.list[t], h = Mirror ? p.hist[t] : k;
    const std::uint32_t i = p.first[k], j = p.second[k];
    const std::uint32_t bi = Clumps ? p.body[i] : i, bj = Clumps ? p.body[j] : j;
    if constexpr (Clumps) {
      const Vec3 pj = at3(p.pos, j);
      put_row3(r, cap, Dx, t, at3(p.pos, i) - pj);
      put_row3(r, cap, Pjx, t, pj);
      put_row3(r, cap, Bix, t, at3(p.bpos, bi));
      put_row3(r, cap, Bjx, t, at3(p.bpos, bj));
      put_row3(r, cap, Vix, t, at3(p.vpred, bi));
      put_row3(r, cap, Vjx, t, at3(p.vpred, bj));
    } else {  // pass A wrote the Dx rows; the law's vi - vj, formed here once
      put_row3(r, cap, Vix, t, at3(p.vpred, bi) - at3(p.vpred, bj));
    }
    r[Ri * cap + t] = p.rad[i];
    r[Rj * cap + t] = p.rad[j];
    put_row3(r, cap, Wix, t, at3(p.wpred, bi));
    put_row3(r, cap, Wjx, t, at3(p.wpred, bj));
    r[SqM * cap + t] = p.sqrt_mstar[k];
    r[Dp0 * cap + t] = p.pn[h];
    if constexpr (Tangential) put_row3(r, cap, S0x, t, at3(p.pt, h));
  }
}

// The law for one combination of features, for simd::run_at (one copy per vector width).
template <bool C, bool T, bool N> struct Law {
  [[gnu::always_inline]] static void run(const BatchIn& in) { law_lanes<C, T, N>(in); }
};

}  // namespace

SimdWidth simd_width_available(SimdWidth want) {
  if (want == SimdWidth::scalar || want == SimdWidth::sse2) return want;
#if defined(__x86_64__) || defined(__i386__)
  __builtin_cpu_init();
  const bool avx512 = __builtin_cpu_supports("avx512f");
  const bool avx2 = __builtin_cpu_supports("avx2");
#else
  const bool avx512 = false, avx2 = false;
#endif
  if (want == SimdWidth::best)
    return avx512 ? SimdWidth::avx512 : avx2 ? SimdWidth::avx2 : SimdWidth::sse2;
  if (want == SimdWidth::avx512) return avx512 ? want : SimdWidth::scalar;
  return avx2 ? want : SimdWidth::scalar;  // avx2
}

namespace {
constexpr std::array<const char*, 5> kSimdNames{"best", "scalar", "sse2", "avx2", "avx512"};
}  // namespace

const char* simd_width_name(SimdWidth w) {
  return kSimdNames[static_cast<std::size_t>(w)];
}

SimdWidth simd_width_from_name(const std::string& name) {
  for (std::size_t i = 0; i < kSimdNames.size(); ++i)
    if (name == kSimdNames[i]) return static_cast<SimdWidth>(i);
  throw std::invalid_argument("simd: must be best, scalar, sse2, avx2 or avx512 (got " + name +
                              ")");
}

template <bool Clumps, bool Tangential, bool Rolling, PairPass::PairSum Sum>
void PairPass::pair_batch(SolverState& s, const Team& team) {
  constexpr bool Fused = Sum == PairSum::fused, Owner = Sum == PairSum::owner;
  const auto first = s.nlist.first(), second = s.nlist.second();
  const auto& S = s.sys.spheres;
  const auto& bodies = s.sys.bodies;
  const PairLaw& law = s.sys.pair_law[0];
  PairScratch& scratch = scratch_[Team::slot().me];
  if (scratch.list.size() < kBlock) scratch.list.resize(kBlock);
  if (scratch.mirror_list.size() < kBlock) scratch.mirror_list.resize(kBlock);
  if (scratch.out.size() < kRows * kBlock) scratch.out.resize(kRows * kBlock);
  if (scratch.in.size() < kInRows * kBlock) scratch.in.resize(kInRows * kBlock);
  std::uint32_t* const list = scratch.list.data();
  std::uint32_t* const mlist = scratch.mirror_list.data();
  double* const in_rows = scratch.in.data();
  const std::uint32_t* const own = scratch.own.data();
  const Eigen::Vector3d* const pos = S.position.data();
  const double* const rad = S.radius.data();
  const double* const rs2 = rs2_.data();  // (ri + rj)^2 per pair
  double* const pfn = s.pair_history.data<history::NormalForce>();
  double* const pfhys = s.pair_history.data<history::HysteresisForce>();
  const double* const o = scratch.out.data();
  Eigen::Vector3d* const force = s.force.data();
  Eigen::Vector3d* const torque = s.torque.data();
  const std::uint32_t* const body = S.body.data();
  // Owner: the thread's bodies (as build_owner_lists cut them): whether it sums a second body.
  const BodyRange own_bodies = team.bodies(bodies.size());

  // Entries [begin, end) of one run: the listed pairs mine.begin + e (fused, stored) or own[e]
  // (owner). Shared (owner mode, a pair whose first body is another thread's): the state is
  // this thread's copy (mirror index m0 + e - begin) and only the second body is summed.
  const auto run = [&]<bool Shared>(std::size_t begin, std::size_t end, std::size_t base,
                                    std::uint32_t m0) {
    // The pairs' history, or this thread's copy of the shared pairs' (its mirrored fields).
    PairHistory& hist = Shared ? scratch.mirror : s.pair_history;
    std::uint8_t* const touching = hist.data<history::Touching>();
    NormalState* const pn = hist.data<history::Normal>();
    TangentialState* const pt = hist.data<history::Spring>();
    // A pair that has just separated (rare): the contact and its history end.
    const auto separate = [&](std::uint32_t k, std::uint32_t h) {
      hist.reset(h);
      if constexpr (Sum == PairSum::stored) {  // slots back to +0 (gather_contacts)
        pf_[k].setZero();
        pti_[k].setZero();
        ptj_[k].setZero();
      }
    };
    // Blocks of up to kBlock touching pairs, each through A, B and C before the next: the
    // spheres the touching test has just read are still in L1 when the block's input is
    // gathered, and the law's output rows between being written and being read.
    for (std::size_t e = begin; e < end;) {
      // A. touching test and compact list (list: the pair; mirror list: its state's index).
      std::size_t nb = 0;
      for (; e < end && nb < kBlock; ++e) {
        const std::uint32_t k = Owner ? own[e] : static_cast<std::uint32_t>(base + e);
        const std::uint32_t h = Shared ? static_cast<std::uint32_t>(m0 + (e - begin)) : k;
        const std::uint32_t i = first[k], j = second[k];
        const Vec3 d = load(pos[i]) - load(pos[j]);
        const bool touch = !(norm2(d) >= rs2[k]);  // as pair_forces(): NaN counts as touching
        list[nb] = k;
        if constexpr (!Clumps) put_row3(in_rows, kBlock, Dx, nb, d);  // the law's centre offset
        if constexpr (Shared) mlist[nb] = h;
        nb += touch;
        if (touch != touching[h]) {  // rare: a change
          if (!touch) separate(k, h);
          touching[h] = touch;
        }
      }
      if (nb == 0) continue;
      // B. the block's input rows, then the law across lanes.
      pack_block<Clumps, Tangential, Shared>(
          {first.data(), second.data(), list, Shared ? mlist : list, nb, pos->data(), rad,
           S.body.data(), bodies.position.data()->data(), s.vpred.data()->data(),
           s.wpred.data()->data(), sqrt_mstar_.data(), reinterpret_cast<const double*>(pn),
           reinterpret_cast<const double*>(pt), scratch.in.data(), kBlock});
      const BatchIn in{nb, scratch.in.data(), &law.eepa, s.sys.dt, scratch.out.data(), kBlock};
      if (law.eepa.friction_limit == FrictionLimit::total_normal)
        simd::run_at<Law<Clumps, Tangential, true>>(simd_, in);
      else
        simd::run_at<Law<Clumps, Tangential, false>>(simd_, in);

      // C. write back and sum, in pair order. The first body's force and torque are summed in
      // registers while consecutive pairs share it (the list is sorted by first sphere, and a
      // pair's second body is never its first), stored when it changes or is met as a second
      // body: the same additions in the same order as adding into memory, without a
      // store-to-load chain per pair.
      constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
      std::uint32_t cur = kNone;
      Vec3 f_cur, t_cur;
      const auto flush = [&] {
        if (cur == kNone) return;
        store(force[cur], f_cur);
        store(torque[cur], t_cur);
      };
      for (std::size_t t = 0; t < nb; ++t) {
        const std::uint32_t k = list[t];
        const std::uint32_t h = Shared ? mlist[t] : k;
        const std::uint32_t i = first[k], j = second[k];
        const std::uint32_t bi = Clumps ? body[i] : i, bj = Clumps ? body[j] : j;
        constexpr bool own_i = !Shared;
        const bool own_j = Shared || !Owner || (bj >= own_bodies.begin && bj < own_bodies.end);
        pn[h].delta_p_n = o[Dpn * kBlock + t];
        if constexpr (Tangential)
          store(pt[h].f_ts, Vec3{o[Sx * kBlock + t], o[Sy * kBlock + t], o[Sz * kBlock + t]});
        if constexpr (own_i) {
          pfn[k] = o[Fn * kBlock + t];
          pfhys[k] = o[Fhys * kBlock + t];
        }
        const Vec3 F{o[Fx * kBlock + t], o[Fy * kBlock + t], o[Fz * kBlock + t]};
        Vec3 ti{o[Tix * kBlock + t], o[Tiy * kBlock + t], o[Tiz * kBlock + t]};
        Vec3 tj{o[Tjx * kBlock + t], o[Tjy * kBlock + t], o[Tjz * kBlock + t]};
        if constexpr (Rolling) {
          if (law.mu_r > 0) {
            const double f_hys = o[Fhys * kBlock + t];
            if (own_i)
              ti = ti + rolling_torque(law.mu_r, f_hys, o[ArmI * kBlock + t],
                                       load(bodies.omega[bi]), s.roll_stop[bi]);
            if (own_j)
              tj = tj + rolling_torque(law.mu_r, f_hys, o[ArmJ * kBlock + t],
                                       load(bodies.omega[bj]), s.roll_stop[bj]);
          }
        }
        if constexpr (Fused || Owner) {  // owner: each body's pairs in pair order, as fused
          if constexpr (own_i) {
            if (bi != cur) {
              flush();
              cur = bi;
              f_cur = load(force[bi]);
              t_cur = load(torque[bi]);
            }
            f_cur = f_cur + F;
            t_cur = t_cur + ti;
          }
          if (own_j) {
            if (bj == cur) {  // owner mode, spheres out of body order: a pair of another
              flush();        // thread's first body whose second is the one in registers
              cur = kNone;
            }
            sub_from(force[bj], F);
            add_to(torque[bj], tj);
          }
        } else {
          store(pf_[k], F);
          store(pti_[k], ti);
          store(ptj_[k], tj);
        }
      }
      flush();
    }
  };
  if constexpr (Owner) {
    for (const PairScratch::Run& r : scratch.runs) {
      if (r.shared)
        run.template operator()<true>(r.begin, r.end, 0, r.mirror);
      else
        run.template operator()<false>(r.begin, r.end, 0, 0);
    }
  } else {
    const BodyRange mine = team.share(s.nlist.size());
    run.template operator()<false>(0, mine.end - mine.begin, mine.begin, 0);
  }
}

template <bool C, bool T, bool R> void PairPass::pick_batch() {
  fused_ = &PairPass::pair_batch<C, T, R, PairSum::fused>;
  stored_ = &PairPass::pair_batch<C, T, R, PairSum::stored>;
  owner_ = &PairPass::pair_batch<C, T, R, PairSum::owner>;
}

void PairPass::build_owner_lists(const SolverState& s, Team& team) {
  // Per thread, the listed pairs that touch one of its bodies (in pair order), cut into runs of
  // pairs whose first body is its own or another thread's (shared), and its copy of the shared
  // pairs' state. Taken when at most a quarter of the pairs are computed twice (the shares are
  // contiguous body ranges: true when bodies are numbered along space, as a rainfall fill or a
  // sorted scene is); otherwise the stored slots, the gather and the even split. Also after
  // run_team has moved the cut (recut_bodies), between steps.
  owner_mode_ = false;
  if (!owner_ || s.opt.threads < 2) {
    team.set_cut({});
    return;
  }
  const auto first = s.nlist.first(), second = s.nlist.second();
  const auto& B = s.sys.spheres.body;
  const std::size_t nt = static_cast<std::size_t>(s.opt.threads), np = s.nlist.size();
  const std::size_t nb = s.sys.bodies.size();
  // The cut of the last build when it is one for these bodies and threads (run_team moves it by
  // measured time, balance.hpp), otherwise the even split.
  std::vector<std::size_t> even(nt + 1);
  for (std::size_t t = 0; t <= nt; ++t)
    even[t] = nb * t / nt;
  if (team.cut().size() != nt + 1 || team.cut().back() != nb) team.set_cut(even);
  std::size_t total = 0;
  for (std::size_t t = 0; t < nt; ++t) {
    PairScratch& sc = scratch_[t];
    sc.own.clear();
    sc.runs.clear();
    sc.mirror.enable_mirrored_of(s.pair_history);
    sc.mirror.clear();
    const auto [lo, hi] = team.bodies(nb, {t, nt});  // the thread's bodies, as in every phase
    std::uint32_t shared_count = 0;
    for (std::size_t k = 0; k < np; ++k) {
      const std::uint32_t bi = B[first[k]], bj = B[second[k]];
      const bool mine_i = bi >= lo && bi < hi, mine_j = bj >= lo && bj < hi;
      if (!mine_i && !mine_j) continue;
      const bool shared = !mine_i;
      const auto e = static_cast<std::uint32_t>(sc.own.size());
      if (sc.runs.empty() || sc.runs.back().shared != shared)
        sc.runs.push_back({e, e, shared_count, shared});
      sc.own.push_back(static_cast<std::uint32_t>(k));
      sc.runs.back().end = e + 1;
      shared_count += shared;
    }
    sc.mirror.resize(shared_count);
    total += sc.own.size();
  }
  owner_mode_ = 4 * total <= 5 * np;
  if (!owner_mode_ && team.cut() != even) {  // a moved cut shares too many pairs: the even one
    team.set_cut(even);
    build_owner_lists(s, team);
    return;
  }
  if (!owner_mode_) team.set_cut({});  // the stored slots and the gather: the even split
  refresh_mirrors(s);
}

void PairPass::refresh_mirrors(const SolverState& s) {
  // The shared pairs' copies from the pairs' state, which is whole between steps (the owner of a
  // pair's first body writes it at once) and which one-thread passes (construction, a step of a
  // scene too small for threads) update alone: taken again whenever a team starts.
  if (!owner_mode_) return;
  for (PairScratch& sc : scratch_)
    for (const PairScratch::Run& r : sc.runs) {
      if (!r.shared) continue;
      for (std::uint32_t e = r.begin, m = r.mirror; e < r.end; ++e, ++m) {
        const std::uint32_t k = sc.own[e];
        s.pair_history.copy_to(sc.mirror, k, m);
      }
    }
}

bool PairPass::select_batch(const SolverState& s) {
  // One particle type, EEPA with n = chi = 1, and a width the CPU has.
  const Features& feat = s.feat;
  if (s.opt.generic_kernel || feat.hertz_mindlin || s.sys.pair_law.size() != 1) return false;
  const EepaCoeffs& c = s.sys.pair_law[0].eepa;
  if (!c.n_is_one || !c.chi_is_n) return false;
  // The positive-normal friction limit (a kit variant beyond SPEC, params.hpp) runs the scalar
  // kernel.
  if (c.friction_limit == FrictionLimit::positive_normal) return false;
  simd_ = simd_width_available(s.opt.simd);
  if (simd_ == SimdWidth::scalar) return false;
  scratch_.resize(static_cast<std::size_t>(s.opt.threads));
  const int code = (feat.clumps ? 4 : 0) + (feat.tangential ? 2 : 0) + (feat.rolling ? 1 : 0);
  const auto pick_code = [&]<int... K>(std::integer_sequence<int, K...>) {
    ((code == K ? pick_batch<(K & 4) != 0, (K & 2) != 0, (K & 1) != 0>() : void()), ...);
  };
  pick_code(std::make_integer_sequence<int, 8>{});
  return true;
}

}  // namespace demkit::ref
