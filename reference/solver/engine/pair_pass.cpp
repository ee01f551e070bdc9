// The pair pass's lists at each neighbour build, its gather of the stored slots and owner mode's
// rebalancing (the kernels: pair_kernel.cpp, pair_batch.cpp).
#include "reference/solver/engine/pair_pass.hpp"

namespace demkit::ref {

namespace {
using V3 = Eigen::Vector3d;
}  // namespace

void PairPass::after_build(const SolverState& s, Team& team) {
  const std::size_t np = s.nlist.size();
  // Pair slots start at +0 and a pair's slots are set back to +0 when it separates, so the
  // parallel gather adds every listed pair without a touching test (gather).
  pf_.assign(np, V3::Zero());
  pti_.assign(np, V3::Zero());
  ptj_.assign(np, V3::Zero());
  cache_pair_masses(s);
  if (s.opt.threads < 2) return;
  build_owner_lists(s, team);
  if (owner_mode_) return;  // no per-body pair lists needed
  // Per body, its pairs in pair order (k << 1 | side), for the parallel gather.
  const auto first = s.nlist.first(), second = s.nlist.second();
  const auto& B = s.sys.spheres.body;
  const std::size_t nb = s.sys.bodies.size();
  body_pair_start_.assign(nb + 1, 0);
  for (std::size_t k = 0; k < np; ++k) {
    ++body_pair_start_[B[first[k]] + 1];
    ++body_pair_start_[B[second[k]] + 1];
  }
  for (std::size_t b = 0; b < nb; ++b)
    body_pair_start_[b + 1] += body_pair_start_[b];
  body_pair_.resize(2 * np);
  // Fill with running offsets kept in body_pair_start_[b] (shifted back afterwards).
  for (std::size_t k = 0; k < np; ++k) {
    const auto key = static_cast<std::uint32_t>(k << 1);
    body_pair_[body_pair_start_[B[first[k]]]++] = key;
    body_pair_[body_pair_start_[B[second[k]]]++] = key | 1u;
  }
  for (std::size_t b = nb; b > 0; --b)
    body_pair_start_[b] = body_pair_start_[b - 1];
  body_pair_start_[0] = 0;
}

void PairPass::gather(SolverState& s, BodyRange r) const {
  const auto* start = body_pair_start_.data();
  const auto* entry = body_pair_.data();
  for (std::size_t b = r.begin; b < r.end; ++b) {
    V3 f = s.force[b], t = s.torque[b];
    // Every listed pair, touching or not: a pair that does not touch holds +0 in its slots
    // (after_build, and the kernels at separation), and adding +0 leaves a sum as it is, bit for
    // bit (the sums start at gravity or +0 and a sum of them is never -0), so no data-dependent
    // jump on touching is needed.
    for (std::uint32_t e = start[b]; e < start[b + 1]; ++e) {
      const std::uint32_t k = entry[e] >> 1;
      if (entry[e] & 1u) {
        f -= pf_[k];
        t += ptj_[k];
      } else {
        f += pf_[k];
        t += pti_[k];
      }
    }
    s.force[b] = f;
    s.torque[b] = t;
  }
}

void PairPass::rebalance(const SolverState& s, Team& team, const std::vector<double>& busy,
                         std::size_t deadband) {
  // Between steps, owner mode. The owner lists again (and the shared pairs' copies, from the
  // state between steps); a cut that would share more than a quarter of the pairs is not taken:
  // the stored slots it would fall back to need the per-body pair lists, which only a neighbour
  // build makes.
  if (!owner_mode_) return;
  const std::vector<std::size_t> next = recut(team.cut(), busy, deadband);
  if (next == team.cut()) return;
  const std::vector<std::size_t> old = team.cut();
  team.set_cut(next);
  build_owner_lists(s, team);
  if (owner_mode_) return;
  team.set_cut(old);
  build_owner_lists(s, team);
}

}  // namespace demkit::ref
