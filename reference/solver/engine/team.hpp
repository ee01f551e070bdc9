// The threads of a step (an interface of the engine: the step, solver.cpp, reaches the threads
// only through this): which bodies each thread takes (the cut, even or moved by measured time),
// the barrier between phases, the relay of the wall loads, the busy clocks of run()'s windows and
// the per-thread skin-test flags. Nothing here knows a contact law. Outside a parallel region
// every call is that of a team of one: the whole share, no wait.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "reference/solver/engine/balance.hpp"
#include "reference/solver/engine/share.hpp"
#include "reference/solver/engine/team_barrier.hpp"

namespace demkit::ref {

class Team {
public:
  // For up to `threads` threads (the Solver's construction): barrier, relay, clocks, flags.
  void reset(int threads);

  // The calling thread's number and the team's size; its static share of n items (spheres,
  // pairs, wall candidates).
  static TeamSlot slot() { return team_slot(); }
  static BodyRange share(std::size_t n) { return ref::share(n); }

  // The bodies of thread slot.me out of n: [cut()[me], cut()[me+1]) when a cut for this team is
  // set (owner mode, PairPass), otherwise the even share.
  BodyRange bodies(std::size_t n, TeamSlot slot) const;
  BodyRange bodies(std::size_t n) const { return bodies(n, slot()); }
  const std::vector<std::size_t>& cut() const { return cut_; }
  void set_cut(std::vector<std::size_t> cut) { cut_ = std::move(cut); }

  // Every thread of the team arrives before any goes on (nothing on a team of one); the wait is
  // counted as the calling thread's waiting time.
  void sync() {
    if (slot().size > 1) wait();
  }
  void wait();  // the same, whatever the team's size
  void wait_uncounted() { barrier_.wait(); }
  // f() on one thread of the team, the others going on at once (omp single nowait).
  template <class F> void single_nowait(F&& f) {
#pragma omp single nowait
    { f(); }
  }
  // f() on one thread while the others wait for it (omp single); waiting time on every thread.
  template <class F> void single(F&& f) {
    count_wait([&] {
#pragma omp single
      { f(); }
    });
  }
  // The wall loads' relay: thread me's turn (counted as waiting), then its pass.
  void relay_wait_turn(std::size_t me) {
    count_wait([this, me] { relay_.wait_turn(me); });
  }
  void relay_pass(std::size_t me) {
    relay_.pass(me);
  }

  // The skin test of a step: each thread notes whether one of its spheres moved past half a
  // skin; after a sync every thread reads whether any did (no reset needed: each writes its own
  // flag every step).
  void note_moved(bool moved) {
    moved_by_thread_[slot().me] = moved ? 1 : 0;
  }
  bool anyone_moved() const;

  // run()'s windows of rebalance_every steps: open a window on the calling thread, close it
  // (its busy time: the window's ticks less its waits), and every thread's busy time of the
  // last closed window (thread 0, between two barriers).
  void open_window();
  void close_window();
  std::vector<double> busy(std::size_t team) const;

private:
  template <class Wait> void count_wait(Wait&& wait) {
    const std::uint64_t t0 = team_ticks();
    wait();
    clock_[slot().me].waited += team_ticks() - t0;
  }

  // Owner mode: the threads' contiguous body ranges, thread t's [cut_[t], cut_[t+1]), even at
  // first, then moved by measured time; empty: the even split.
  std::vector<std::size_t> cut_;
  // Per thread: the start of the current window, the ticks it waited in it (barriers, the
  // rebuild's single, the finite check, the relay) and its busy ticks at the window's end.
  struct alignas(64) Clock {
    std::uint64_t start = 0, waited = 0;
    double busy = 0;
  };
  std::vector<Clock> clock_;
  std::vector<std::uint8_t> moved_by_thread_;
  TeamBarrier barrier_;  // between the phases of a step on several threads
  TeamRelay relay_;      // the wall loads, thread after thread (WallPass)
};

}  // namespace demkit::ref
