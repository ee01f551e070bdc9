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
// Threads: step() is one OpenMP parallel region, run(n) one region for all its steps
// (solver.cpp, Solver::step_team and run_team). Every phase works on a static share of its items
// per thread (bodies, spheres, pairs, wall candidates), separated by spinning barriers
// (team_barrier.hpp: no system call in a step); the rebuild of the neighbour and wall lists (only
// when the skin is exhausted) runs on one thread of the team. When each thread sums its own
// bodies, their cut follows the threads' measured busy times (every rebalance_every steps of
// run(), balance.hpp), and the wall loads pass from thread to thread along a relay instead of a
// barrier. Nothing in the step allocates once the buffers have grown.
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

#include "reference/contact/eepa.hpp"
#include "reference/contact/tangential.hpp"
#include "reference/neighbor/history.hpp"
#include "reference/neighbor/neighbor_list.hpp"
#include "reference/solver/history_record.hpp"
#include "reference/solver/share.hpp"
#include "reference/solver/system.hpp"
#include "reference/solver/team_barrier.hpp"

namespace demkit::ref {

// Vector width of the batched pair kernel (pair_batch.cpp). best: the widest the CPU has
// (AVX-512, AVX2, else SSE2); scalar: the one-pair-at-a-time kernel (pair_kernel.cpp). Every
// width gives the same bits. A width the CPU lacks falls back to scalar.
enum class SimdWidth { best, scalar, sse2, avx2, avx512 };
// What the CPU gives for `want` (scalar if it cannot run it).
SimdWidth simd_width_available(SimdWidth want);
const char* simd_width_name(SimdWidth w);  // "best", "scalar", "sse2", "avx2", "avx512"
// The width of a name of simd_width_name(); std::invalid_argument naming the choices otherwise.
SimdWidth simd_width_from_name(const std::string& name);

struct SolverOptions {
  int threads = 1;   // OpenMP threads for the force loops
  double skin = -1;  // neighbour skin (m); < 0: 0.1 x the smallest sphere diameter
  // A step with fewer listed pairs and fewer bodies than this runs on one thread: a parallel
  // region costs microseconds, more on a loaded machine. Results are bitwise the same either way.
  long min_parallel = 2048;
  // Use the most general pair kernel (clumps + tangential + rolling) whatever the scene holds:
  // only for measuring what the specialisation saves (bench/bench_solver).
  bool generic_kernel = false;
  // Width of the batched pair kernel (one particle type, EEPA with n = chi = 1; other scenes run
  // the scalar kernel whatever this says).
  SimdWidth simd = SimdWidth::best;
  // Every this many steps the bodies' state is checked for NaN/inf (one pass over the bodies);
  // a non-finite state throws NumericalError (numerical_error.hpp). 0: never.
  std::uint64_t finite_check_every = 64;
  // Several threads summing their own bodies (owner mode): every this many steps of run() the
  // cut of the bodies between the threads moves toward equal measured busy times (balance.hpp).
  // 0: the even split. Results are bitwise the same either way.
  std::uint64_t rebalance_every = 256;
};

struct Features {
  bool clumps = false;         // any body with more than one sphere or an offset sphere
  bool tangential = false;     // any pair law with mu > 0 and kt > 0
  bool rolling = false;        // any pair law with mu_r > 0
  bool adhesion = false;       // any pair law with f0 < 0 or kadh > 0 (reported only)
  bool hertz_mindlin = false;  // any type pair with the Hertz–Mindlin law
  bool walls = false;
  std::string name() const;  // e.g. "spheres+tangential"
};

struct BodyRows;  // body_rows.hpp

class Solver {
public:
  Solver(DemSystem sys, SolverOptions opt = {});

  void step() { step(false); }
  // `steps` steps, the same bits as calling step() as often. Sphere scenes: each step's second
  // half-kick is done by the next step's sphere pass. Several threads: one parallel region for
  // all the steps (run_team).
  void run(std::uint64_t steps);

  DemSystem& system() { return sys_; }
  const DemSystem& system() const { return sys_; }
  double time() const { return time_; }
  std::uint64_t steps() const { return steps_; }
  const Features& features() const { return feat_; }
  int threads() const { return opt_.threads; }
  // The pair kernel in use: scalar, or the batched kernel's width.
  SimdWidth simd_width() const { return simd_; }
  // Several threads: true if each sums the pairs of its own bodies, false if pair slots are
  // gathered (decided at each neighbour build; both give the one-thread bits).
  bool owner_sums() const { return owner_mode_; }
  // Owner mode: thread t's bodies are [body_cut()[t], body_cut()[t+1]); empty otherwise.
  const std::vector<std::size_t>& body_cut() const { return body_cut_; }
  // Between steps, owner mode: move the cut as run() does when thread t was busy busy[t] (any
  // unit) in its last window (recut(), balance.hpp, with no dead band). Results do not depend on
  // the cut; this lets a test choose one.
  void recut_bodies(const std::vector<double>& busy);

  // Observation (between steps).
  std::size_t listed_pairs() const { return nlist_.size(); }
  std::size_t sphere_contacts() const;  // touching sphere pairs
  std::size_t body_contacts() const;    // distinct touching body pairs (coordination: 2 x / N)
  double kinetic_energy() const;
  double potential_energy(double z_datum = 0) const;  // gravity, datum plane along -g
  // Force and torque (about the centre of mass, world frame) on each body at the latest force
  // evaluation (gravity, pairs, walls).
  const std::vector<Eigen::Vector3d>& body_force() const { return force_; }
  const std::vector<Eigen::Vector3d>& body_torque() const { return torque_; }
  std::size_t neighbor_builds() const { return nlist_.build_count(); }
  // Builds of the per-wall candidate lists (with every neighbour build, and when a wall has moved
  // more than half a skin since the last one).
  std::size_t wall_list_builds() const { return wall_list_builds_; }
  // Tensile (attractive) normal contact forces: count and mean magnitude, pairs only.
  void tensile_contacts(std::size_t& count, double& mean_magnitude) const;

  // Checkpoint/restart: the whole dynamic state, so that continuing from a checkpoint
  // reproduces an uninterrupted run bitwise. The static scene (laws, wall programs) is not
  // stored: restore into a Solver built from the same scene.
  void save_checkpoint(std::ostream& out) const;
  void load_checkpoint(std::istream& in);

private:
  template <bool Clumps, bool Tangential, bool Rolling, bool HertzMindlin, bool Fused>
  void pair_forces();
  template <bool C, bool T, bool R, bool H> void pick();
  template <bool H> void pick_for(int code);  // code: clumps 4 + tangential 2 + rolling 1
  void select_kernels();
  // The batched kernel (pair_batch.cpp): touching test, law across SIMD lanes, sum in pair order.
  // How a thread's pair results reach the bodies: summed at once (one thread), stored in the
  // pair's slots and gathered per body, or summed by the thread that owns each body.
  enum class PairSum { fused, stored, owner };
  template <bool Clumps, bool Tangential, bool Rolling, PairSum Sum> void pair_batch();
  void build_owner_lists();  // at each neighbour build (pair_batch.cpp)
  void refresh_mirrors();    // before a team's steps: the shared pairs' copies
  template <bool C, bool T, bool R> void pick_batch();
  bool select_batch_kernels();  // false: the scene needs the scalar kernel
  // Phases of a step, each on the calling thread's share (solver.cpp).
  // more: another step follows inside run(), which may then take over this one's last half-kick.
  void step(bool more);
  // kick_first: the previous step's second half-kick is still to do (kick_pending_ there).
  void step_team(bool fused, bool kick_first, bool defer_kick);
  // run() on several threads: the steps done (fewer when a rebuild leaves too few pairs).
  std::uint64_t run_team(std::uint64_t steps);
  bool team_step() const;  // this step runs on several threads
  bool defers_kick(bool more, std::uint64_t steps_after) const;
  void predict(BodyRange r);  // dashpot velocities, force = gravity, torque = 0
  // Spheres with isotropic spin (no clumps): the first half-kick and drift, predict(), the sphere
  // centres and the skin test of each body of r in one pass; true if one moved past half a skin.
  // kick_first: the previous step's second half-kick first (it was deferred: kick_pending_).
  bool advance_spheres(BodyRange r, bool kick_first);
  void kick_spheres(BodyRange r);  // the second half-kick of the same scenes (sphere_pass.cpp)
  // Clumps (rigid rotation), rigid_pass.cpp: the first half-kick, drift and predict() of each
  // body of r in one vectorised pass; the sphere centres and the skin test of spheres [lo, hi)
  // (true if one moved past half a skin, or no list is built); the second half-kick.
  void advance_rigid(BodyRange r);
  // The body arrays, range and constants those passes read (body_rows.hpp; sphere_pass.cpp).
  BodyRows body_rows(BodyRange r);
  bool place_clump_spheres(std::size_t lo, std::size_t hi);
  void kick_rigid(BodyRange r);
  bool rigid_fast_path() const { return rigid_simd_ != SimdWidth::scalar; }
  bool spheres_fast_path() const {
    return !feat_.clumps && sys_.rotation == RotationMode::isotropic;
  }
  void refresh_positions(std::size_t lo, std::size_t hi);
  void wall_forces();                                      // into the per-slot buffers
  void wall_contact_scalar(std::size_t w, std::size_t s);  // one candidate, every kind and law
  void end_wall_contact(std::size_t slot);  // not touching: slot and its history cleared
  // This thread's part of a wall's candidate list: the spheres of its own bodies when spheres
  // are numbered body by body (its slots are then written and gathered by the same thread),
  // otherwise an even share.
  BodyRange wall_share(const std::vector<std::uint32_t>& cand, TeamSlot slot) const;
  BodyRange wall_share(const std::vector<std::uint32_t>& cand) const {
    return wall_share(cand, team_slot());
  }
  bool wall_batch_takes(std::size_t w) const;  // plane or cylinder, linear law, no rolling
  void wall_batch(std::size_t w);              // this thread's candidates of w (wall_batch.cpp)
  // Pair slots (unless fused), then wall slots, into the bodies of r. all_loads (one thread, r
  // every body): the wall loads too, summed in the same loop for sphere scenes.
  void gather_contacts(bool fused, BodyRange r, bool all_loads);
  // Wall loads, wall by wall in sphere order, of the candidates that threads [from, to) of a
  // team of `team` take in the wall pass (wall_share): thread 0 adds its own at once, the last
  // thread the rest after the barrier, so the sums keep the one-thread order.
  void add_wall_loads(std::size_t from, std::size_t to, std::size_t team);
  void add_wall_loads() { add_wall_loads(0, 1, 1); }  // every candidate (one thread)
  void compute_forces();                              // all phases on one thread (construction)
  void rebuild_lists(bool neighbours);
  void after_neighbor_build();  // pair buffers, sqrt(m*), per-body pair lists
  void build_wall_candidates();
  bool walls_moved_past_half_skin() const;
  void cache_pair_masses();
  void check_finite();  // finite_check.cpp
  // finite_check.cpp: the first sphere whose position is not finite (the sphere count if none)
  std::size_t first_nonfinite_sphere() const;

  DemSystem sys_;
  SolverOptions opt_;
  Features feat_;
  void (Solver::*pair_fused_)() = nullptr;   // one thread: compute and accumulate
  void (Solver::*pair_stored_)() = nullptr;  // threads: compute into slots
  void (Solver::*pair_owner_)() = nullptr;   // threads: each sums its own bodies (batched only)
  bool owner_mode_ = false;                  // pair_owner_ in use (build_owner_lists)
  // Owner mode: the threads' contiguous body ranges, thread t's [body_cut_[t], body_cut_[t+1]),
  // even at first, then moved by measured time (run_team, recut_bodies); empty: the even split
  // share(). Every phase takes a thread's bodies from body_share().
  std::vector<std::size_t> body_cut_;
  BodyRange body_share(TeamSlot slot) const;
  BodyRange body_share() const { return body_share(team_slot()); }
  // Per thread of a team in run_team: the start of the current window of rebalance_every steps,
  // the ticks it waited in it (barriers, the rebuild's single, the finite check) and its busy
  // ticks at the window's end (team_ticks(), balance.hpp).
  struct alignas(64) TeamClock {
    std::uint64_t start = 0, waited = 0;
    double busy = 0;
  };
  std::vector<TeamClock> team_clock_;
  // Runs wait() (a barrier, the relay, another thread's single) and counts its ticks as the
  // calling thread's waiting time (solver.cpp only).
  template <class Wait> void count_wait(Wait&& wait);
  void team_wait();  // barrier_.wait(), its time counted as waited
  void move_cut(const std::vector<std::size_t>& next);  // body_cut_ = next, if owner mode stays
  SimdWidth simd_ = SimdWidth::scalar;
  SimdWidth wall_simd_ = SimdWidth::scalar;        // scalar: every wall by the general path
  SimdWidth rigid_simd_ = SimdWidth::scalar;       // scalar: bodies by rigid_body.cpp's loops
  std::vector<std::vector<double>> wall_scratch_;  // per thread: the batched wall pass's rows
  // Per thread: the compact list of its touching pairs and the law's output rows (pair_batch).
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
  std::vector<PairScratch> pair_scratch_;
  TeamBarrier barrier_;   // between the phases of a step on several threads
  TeamRelay load_relay_;  // the wall loads, thread after thread (step_team)

  double time_ = 0;
  std::uint64_t steps_ = 0;
  std::uint64_t last_finite_step_ = 0;
  bool diverged_ = false;      // step_team found a non-finite position before a list rebuild
  bool kick_pending_ = false;  // inside run(): the last step's second half-kick is still to do

  NeighborList nlist_;
  HistoryMap hmap_;
  // Per listed pair, its contact history (history_record.hpp): plastic overlap, spring, f_n,
  // f_hys, touching; carried at each build, reset at separation.
  PairHistory pair_history_;
  std::vector<Eigen::Vector3d> pf_, pti_, ptj_;  // per pair: force on first, torques on both bodies
  std::vector<double> pair_sqrt_mstar_;          // per pair: sqrt(m*), cached at each build
  std::vector<double> pair_rs2_;                 // per pair: (ri + rj)^2, cached at each build
  std::vector<Eigen::Vector3d> vpred_, wpred_;   // predicted body velocities and spins
  std::vector<double> roll_stop_;                // per body: rolling no-reversal cap (rolling only)
  // Per body, its listed pairs in pair order as k << 1 | side (0: first, 1: second); CSR, built
  // at each neighbour build when threads > 1 (the parallel gather).
  std::vector<std::uint32_t> body_pair_start_, body_pair_;
  // Per body, its spheres in ascending order (CSR; clumps only).
  std::vector<std::uint32_t> body_sphere_start_, body_sphere_;
  bool spheres_in_body_order_ = false;  // S.body non-decreasing
  int moved_ = 0;  // a sphere of some thread's share moved past half a skin (step_team)
  // Per thread, the same flag written by advance_spheres() every step (no reset needed, so the
  // sphere path has no barrier between the drift and the skin test).
  std::vector<std::uint8_t> moved_by_thread_;

  // sphere-wall contacts: slot s * nwalls + w
  WallHistory wall_history_;  // per slot: spring, touching (history_record.hpp)
  std::vector<std::vector<std::uint32_t>> wall_cand_;  // per wall: spheres that may touch it
  std::vector<std::uint8_t> wall_cand_flag_;           // per slot: listed (scratch of the build)
  std::vector<Eigen::Vector3d> wall_cand_pos_;         // wall positions when those were listed
  std::size_t wall_list_builds_ = 0;
  std::vector<Eigen::Vector3d> wf_, wtq_;  // force on the sphere, torque about its body centre
  std::vector<double> wfn_;                // normal force (0 when apart)

  std::vector<Eigen::Vector3d> force_, torque_;
};

}  // namespace demkit::ref
