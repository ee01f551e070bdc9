// The reference DEM solver: velocity Verlet over rigid bodies (spheres or clumps), EEPA between
// spheres of different bodies, walls with Hertz–Mindlin or linear laws and motion programs.
//
// One step:
//   1. v, L += dt/2 (F, T); x, q advance dt                 (integrate/rigid_body)
//   2. walls: stop conditions on the loads at t, then move   (walls/wall_set)
//   3. sphere world positions; neighbour list if the skin is exhausted (history carried over by
//      a sorted-key merge)
//   4. forces at t + dt: gravity, the pair kernel, then the wall contacts (one slot per sphere
//      and wall, added in sphere order)
//   5. v, L += dt/2 (F, T) (sphere scenes inside run(): done by the next step's phase 1, the
//      same operations in the same order)
// Dashpots see the predicted velocity v(t+dt/2) + dt/2 F(t)/m (and the same for an isotropic
// spin), which keeps the velocity-dependent forces second order.
//
// This file and solver.cpp are the step; how each phase runs fast lives below them, in engine/,
// behind four interfaces (docs/architecture.md; tests/dependency_direction.cmake enforces it):
//   BodyPass (engine/body_pass.hpp)  phases 1, 3 and 5 on a range of bodies or spheres: the
//                                    scalar loops, or the vectorised sphere and clump passes;
//   PairPass (engine/pair_pass.hpp)  phase 4's pairs: the kernel chosen for the scene (scalar or
//                                    batched across SIMD lanes), its scratch, and with threads the
//                                    stored slots or owner mode (mirrors, the cut's rebalancing);
//   WallPass (engine/wall_pass.hpp)  phase 4's walls: candidate lists, scalar and batched
//                                    contacts, the gather and the wall loads (and their relay);
//   Team (engine/team.hpp)           the threads: shares, barriers, the relay, busy clocks.
// The laws themselves are reference/contact/'s, which includes nothing of the solver.
//
// Threads: step() is one OpenMP parallel region, run(n) one region for all its steps
// (Solver::step_team and run_team). Every phase works on a static share of its items per thread
// (bodies, spheres, pairs, wall candidates), separated by spinning barriers (Team: no system call
// in a step); the rebuild of the neighbour and wall lists (only when the skin is exhausted) runs
// on one thread of the team. When each thread sums its own bodies, their cut follows the
// threads' measured busy times (every rebalance_every steps of run()), and the wall loads pass
// from thread to thread along a relay instead of a barrier. Nothing in the step allocates once
// the buffers have grown.
//
// Determinism: every body sums its contacts in pair order (pairs sorted by key), then its wall
// contacts wall by wall in sphere order. One thread fuses computing and summing; several threads
// either each sum the pairs of their own bodies in pair order (owner mode: a pair of two
// threads' bodies is computed by both, each keeping its own copy of the pair's state), or compute
// into per-pair slots and then each gather the contacts of its own bodies through a per-body
// list of its pairs (in pair order, built at each rebuild). The result does not depend
// on the number of threads or their schedule (bitwise), tested.
//
// Model only what the scene needs: the pair kernel is a template over <clumps, tangential,
// rolling, hertz_mindlin>, chosen once at construction from what the system holds (scenes whose
// pairs are all EEPA never see the per-pair law test of the Hertz–Mindlin instantiations);
// n = 1 skips pow() and a law without adhesion never evaluates the adhesive terms.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "reference/solver/engine/body_pass.hpp"
#include "reference/solver/engine/pair_pass.hpp"
#include "reference/solver/engine/team.hpp"
#include "reference/solver/engine/wall_pass.hpp"
#include "reference/solver/options.hpp"
#include "reference/solver/state.hpp"

namespace demkit::ref {

class Solver {
public:
  Solver(DemSystem sys, SolverOptions opt = {});

  void step() { step(false); }
  // `steps` steps, the same bits as calling step() as often. Sphere scenes: each step's second
  // half-kick is done by the next step's sphere pass. Several threads: one parallel region for
  // all the steps (run_team).
  void run(std::uint64_t steps);

  DemSystem& system() { return s_.sys; }
  const DemSystem& system() const { return s_.sys; }
  double time() const { return time_; }
  std::uint64_t steps() const { return steps_; }
  const Features& features() const { return s_.feat; }
  int threads() const { return s_.opt.threads; }
  // The pair kernel in use: scalar, or the batched kernel's width.
  SimdWidth simd_width() const { return pairs_.simd(); }
  // Several threads: true if each sums the pairs of its own bodies, false if pair slots are
  // gathered (decided at each neighbour build; both give the one-thread bits).
  bool owner_sums() const { return pairs_.owner_mode(); }
  // Owner mode: thread t's bodies are [body_cut()[t], body_cut()[t+1]); empty otherwise.
  const std::vector<std::size_t>& body_cut() const { return team_.cut(); }
  // Between steps, owner mode: move the cut as run() does when thread t was busy busy[t] (any
  // unit) in its last window (recut(), engine/balance.hpp, with no dead band). Results do not
  // depend on the cut; this lets a test choose one.
  void recut_bodies(const std::vector<double>& busy);

  // Observation (between steps).
  std::size_t listed_pairs() const { return s_.nlist.size(); }
  std::size_t sphere_contacts() const;  // touching sphere pairs
  std::size_t body_contacts() const;    // distinct touching body pairs (coordination: 2 x / N)
  double kinetic_energy() const;
  double potential_energy(double z_datum = 0) const;  // gravity, datum plane along -g
  // Force and torque (about the centre of mass, world frame) on each body at the latest force
  // evaluation (gravity, pairs, walls).
  const std::vector<Eigen::Vector3d>& body_force() const { return s_.force; }
  const std::vector<Eigen::Vector3d>& body_torque() const { return s_.torque; }
  std::size_t neighbor_builds() const { return s_.nlist.build_count(); }
  // Builds of the per-wall candidate lists (with every neighbour build, and when a wall has moved
  // more than half a skin since the last one).
  std::size_t wall_list_builds() const { return walls_.builds(); }
  // Tensile (attractive) normal contact forces: count and mean magnitude, pairs only.
  void tensile_contacts(std::size_t& count, double& mean_magnitude) const;

  // Checkpoint/restart: the whole dynamic state, so that continuing from a checkpoint
  // reproduces an uninterrupted run bitwise. The static scene (laws, wall programs) is not
  // stored: restore into a Solver built from the same scene.
  void save_checkpoint(std::ostream& out) const;
  void load_checkpoint(std::istream& in);

private:
  // more: another step follows inside run(), which may then take over this one's last half-kick.
  void step(bool more);
  // The phases of one step on the calling thread's share (every thread of a team, or the one
  // thread when fused). kick_first: the previous step's second half-kick is still to do
  // (kick_pending_ there); defer_kick: leave this one's to the next step.
  void step_team(bool fused, bool kick_first, bool defer_kick);
  // run() on several threads: the steps done (fewer when a rebuild leaves too few pairs).
  std::uint64_t run_team(std::uint64_t steps);
  bool team_step() const;  // this step runs on several threads
  bool defers_kick(bool more, std::uint64_t steps_after) const;
  // Pair slots (unless fused), then wall slots, into the bodies of r. all_loads (one thread, r
  // every body): the wall loads too.
  void gather_contacts(bool fused, BodyRange r, bool all_loads);
  void compute_forces();  // all phases on one thread (construction)
  void rebuild_lists(bool neighbours);
  void check_finite();  // finite_check.cpp
  // finite_check.cpp: the first sphere whose position is not finite (the sphere count if none)
  std::size_t first_nonfinite_sphere() const;

  SolverState s_;  // the system, options, lists, contact history and body buffers
  Team team_;
  BodyPass bodies_;
  PairPass pairs_;
  WallPass walls_;

  double time_ = 0;
  std::uint64_t steps_ = 0;
  std::uint64_t last_finite_step_ = 0;
  bool diverged_ = false;      // step_team found a non-finite position before a list rebuild
  bool kick_pending_ = false;  // inside run(): the last step's second half-kick is still to do
};

}  // namespace demkit::ref
