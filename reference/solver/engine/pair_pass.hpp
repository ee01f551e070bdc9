// The pair pass (an interface of the engine): the contact forces of the listed sphere pairs at
// t + dt, through the contact laws of reference/contact/, into the bodies' force sums. Below
// this interface, and owned by it: the kernel chosen once for the scene (the scalar one of
// pair_kernel.cpp, one specialisation per feature set, or the batched one of pair_batch.cpp at
// the CPU's vector width), its per-thread scratch, the per-pair caches (sqrt(m*), (ri + rj)^2),
// and with several threads either the stored pair slots with their per-body gather lists, or
// owner mode: each thread sums the pairs of its own bodies in pair order (a pair of two threads'
// bodies is computed by both, each keeping its own copy of the pair's state, its mirror), with
// the cut of the bodies moved by measured time (rebalance). Every way gives the one-thread bits.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "reference/solver/engine/team.hpp"
#include "reference/solver/state.hpp"

namespace demkit::ref {

class PairPass {
public:
  // Picks the kernel for the scene of s (once, at construction); false: the scalar kernel.
  void select(const SolverState& s);
  // The batched kernel's width (scalar: the scalar kernel).
  SimdWidth simd() const { return simd_; }
  // After each neighbour build (and a checkpoint's load): the pair slots, the per-pair caches,
  // and with several threads owner mode's lists (and the team's cut) or the per-body pair lists.
  void after_build(const SolverState& s, Team& team);
  // Several threads: true if each sums the pairs of its own bodies (decided at each build).
  bool owner_mode() const { return owner_mode_; }
  // Before a team's steps, owner mode: the shared pairs' copies from the pairs' history.
  void refresh_mirrors(const SolverState& s);
  // The forces of the calling thread's pairs: fused (one thread: computed and summed into the
  // bodies in pair order), else owner mode's own bodies, else into the pairs' slots.
  void compute(SolverState& s, const Team& team, bool fused) {
    (this->*(fused ? fused_ : owner_mode_ ? owner_ : stored_))(s, team);
  }
  // Stored slots (several threads, not owner mode): each body of r adds its pairs' slots in pair
  // order.
  void gather(SolverState& s, BodyRange r) const;
  // Owner mode, between steps: the cut moved as recut() (balance.hpp) says for the threads'
  // busy times (no move by less than `deadband` bodies); kept only if owner mode stays.
  void rebalance(const SolverState& s, Team& team, const std::vector<double>& busy,
                 std::size_t deadband);

private:
  using Kernel = void (PairPass::*)(SolverState&, const Team&);
  template <bool Clumps, bool Tangential, bool Rolling, bool HertzMindlin, bool Fused>
  void pair_forces(SolverState& s, const Team& team);  // pair_kernel.cpp
  template <bool C, bool T, bool R, bool H> void pick();
  template <bool H> void pick_for(int code);  // code: clumps 4 + tangential 2 + rolling 1
  // The batched kernel (pair_batch.cpp): touching test, law across SIMD lanes, sum in pair order.
  // How a thread's pair results reach the bodies: summed at once (one thread), stored in the
  // pair's slots and gathered per body, or summed by the thread that owns each body.
  enum class PairSum { fused, stored, owner };
  template <bool Clumps, bool Tangential, bool Rolling, PairSum Sum>
  void pair_batch(SolverState& s, const Team& team);
  template <bool C, bool T, bool R> void pick_batch();
  bool select_batch(const SolverState& s);  // false: the scene needs the scalar kernel
  void cache_pair_masses(const SolverState& s);
  void build_owner_lists(const SolverState& s, Team& team);  // pair_batch.cpp

  Kernel fused_ = nullptr;   // one thread: compute and accumulate
  Kernel stored_ = nullptr;  // threads: compute into slots
  Kernel owner_ = nullptr;   // threads: each sums its own bodies (batched only)
  bool owner_mode_ = false;  // owner_ in use (build_owner_lists)
  SimdWidth simd_ = SimdWidth::scalar;

  std::vector<Eigen::Vector3d> pf_, pti_, ptj_;  // per pair: force on first, torques on both bodies
  std::vector<double> sqrt_mstar_;               // per pair: sqrt(m*), cached at each build
  std::vector<double> rs2_;                      // per pair: (ri + rj)^2, cached at each build
  // Per body, its listed pairs in pair order as k << 1 | side (0: first, 1: second); CSR, built
  // at each neighbour build when threads > 1 and not owner mode (the parallel gather).
  std::vector<std::uint32_t> body_pair_start_, body_pair_;
  // Per thread: the compact list of its touching pairs and the law's rows (pair_batch).
  struct alignas(64) PairScratch {    // one per thread, on cache lines of its own
    std::vector<std::uint32_t> list;  // compact list of touching pairs
    std::vector<double> in;           // the batched law's input rows of a block (pack_block)
    std::vector<double> out;          // and its output rows
    // Owner mode (build_owner_lists): the pairs of this thread's bodies in pair order, cut into
    // runs whose first body is this thread's (it sums both of its own sides and keeps the
    // pair's state) or another thread's (a shared pair: it sums only the second body).
    std::vector<std::uint32_t> own;
    struct Run {
      std::uint32_t begin, end;  // entries of `own`
      std::uint32_t mirror;      // shared: index in the mirror of the run's first entry
      bool shared;
    };
    std::vector<Run> runs;
    // Shared pairs: this thread's own copy of their history (the mirrored fields of
    // history_record.hpp), in run order. The owner of the first body computes the same new state
    // from the same inputs, so the copies stay equal without either thread reading memory the
    // other writes in the step (copied from the pairs' history when a team starts).
    PairHistory mirror;
    std::vector<std::uint32_t> mirror_list;  // a shared block: mirror index per touching pair
  };
  std::vector<PairScratch> scratch_;
};

}  // namespace demkit::ref
