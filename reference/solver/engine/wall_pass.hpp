// The wall pass (an interface of the engine): the sphere–wall contacts at t + dt through the
// wall laws of reference/contact/ and reference/walls/, into per-slot buffers (slot s * walls +
// w), then gathered into the bodies wall by wall in sphere order, and the walls' loads. Below
// this interface, and owned by it: the per-wall candidate lists (spheres within two skins, built
// with every neighbour build and when a wall has moved half a skin), the batched pass of
// wall_batch.cpp for plane and inside-cylinder walls with the linear law (its per-thread rows),
// each thread's share of the candidates, and the loads' relay from thread to thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "reference/solver/engine/team.hpp"
#include "reference/solver/state.hpp"

namespace demkit::ref {

class WallPass {
public:
  // At construction, for the scene of s: the slots, the batched width, the spheres of each body.
  void setup(const SolverState& s);
  // The per-wall candidate lists (one thread; with every neighbour build, and when a wall has
  // moved more than half a skin since the last one: moved_past_half_skin).
  void build_candidates(SolverState& s);
  bool moved_past_half_skin(const SolverState& s) const;
  std::size_t builds() const { return builds_; }
  // The contacts of the calling thread's share of every active wall's candidates, into slots.
  void compute(SolverState& s, const Team& team);
  // The wall contacts of the bodies of r, wall by wall in sphere order. all_loads (one thread, r
  // every body): the wall loads too, summed in the same loop for sphere scenes.
  void gather(SolverState& s, const Team& team, BodyRange r, bool all_loads);
  // The wall loads of a team, one sum per wall in sphere order. relay (owner mode with spheres
  // in body order: each thread's gather reads only what it wrote): thread 0 adds its own before
  // its gather (loads_first), thread t after its own once thread t - 1 has passed (loads_rest),
  // so no barrier is needed before the gathers. Otherwise thread 0 adds its own before the
  // barrier that the step puts before the gathers, and the last thread the rest after it.
  bool relays(bool owner_mode) const {
    return Team::slot().size > 1 && owner_mode && spheres_in_body_order_;
  }
  void loads_first(SolverState& s, Team& team, bool relay);
  void loads_rest(SolverState& s, Team& team, bool relay);
  // Normal force of a slot at the latest evaluation (0 when apart).
  double normal_force(std::size_t slot) const { return wfn_[slot]; }

private:
  // This thread's part of a wall's candidate list: the spheres of its own bodies when spheres
  // are numbered body by body (its slots are then written and gathered by the same thread),
  // otherwise an even share.
  BodyRange share(const SolverState& s, const Team& team, const std::vector<std::uint32_t>& cand,
                  TeamSlot slot) const;
  void contact_scalar(SolverState& s, std::size_t w, std::size_t sphere);  // every kind and law
  void end_contact(SolverState& s, std::size_t slot);           // not touching: its history cleared
  bool batch_takes(const SolverState& s, std::size_t w) const;  // plane or cylinder, linear law
  void batch(SolverState& s, const Team& team, std::size_t w);  // wall_batch.cpp
  // Wall loads, wall by wall in sphere order, of the candidates that threads [from, to) of a
  // team of `team` take (share).
  void add_loads(SolverState& s, const Team& team, std::size_t from, std::size_t to,
                 std::size_t size);

  SimdWidth simd_ = SimdWidth::scalar;            // scalar: every wall by the general path
  std::vector<std::vector<double>> scratch_;      // per thread: the batched pass's rows
  std::vector<std::vector<std::uint32_t>> cand_;  // per wall: spheres that may touch it
  std::vector<std::uint8_t> cand_flag_;           // per slot: listed (scratch of the build)
  std::vector<Eigen::Vector3d> cand_pos_;         // wall positions when those were listed
  std::size_t builds_ = 0;
  std::vector<Eigen::Vector3d> wf_, wtq_;  // force on the sphere, torque about its body centre
  std::vector<double> wfn_;                // normal force (0 when apart)
  // Per body, its spheres in ascending order (CSR; clumps only).
  std::vector<std::uint32_t> body_sphere_start_, body_sphere_;
  bool spheres_in_body_order_ = false;  // S.body non-decreasing
};

}  // namespace demkit::ref
