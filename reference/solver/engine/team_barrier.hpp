// The barrier between the phases of a step (engine-internal: Team).
//
// An OpenMP barrier costs a system call at every use (libgomp's last thread to arrive wakes the
// others with futex(), whether or not any of them sleeps), and so does the start of a parallel
// region. On this project's VM the pass after a system call runs slower (a TLB refill: with
// transparent huge pages for the whole process most of the loss went): a step run inside a
// two-thread region whose second thread did nothing was 12 % slower than the same step outside
// it, most of it in the sphere pass that follows the region's start (performance-notes.md,
// "Issue 9, 2026-12-23 (third session)"). This barrier spins on two atomics instead and enters
// the kernel only when a thread has waited long (sched_yield, so that an oversubscribed machine
// still makes progress).
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <thread>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace demkit::ref {

class TeamBarrier {
public:
  TeamBarrier() = default;
  // A copy is a new barrier for a team of the same size (copied or moved with its Solver, never
  // while a thread waits).
  TeamBarrier(const TeamBarrier& o) : n_(o.n_) {}
  TeamBarrier& operator=(const TeamBarrier& o) {
    reset(o.n_);
    return *this;
  }

  // For a team of n threads; not while any thread waits.
  void reset(std::size_t n) {
    n_ = n;
    arrived_.store(0, std::memory_order_relaxed);
  }

  // Returns when all n threads have called it; writes made before it by any of them are seen
  // after it by all (acquire/release through the two atomics).
  void wait() {
    if (n_ < 2) return;
    // Read before arriving: the generation cannot move on until this thread has arrived.
    const unsigned gen = generation_.load(std::memory_order_acquire);
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == n_) {
      arrived_.store(0, std::memory_order_relaxed);
      generation_.store(gen + 1, std::memory_order_release);
      return;
    }
    for (unsigned spins = 0; generation_.load(std::memory_order_acquire) == gen; ++spins) {
      if (spins < kSpinsBeforeYield)
        relax();
      else
        std::this_thread::yield();
    }
  }

private:
  // About 40 microseconds of pause instructions (19 ns each on this project's VM): longer than
  // most of a step's waits on the bed, and short, because a machine running more threads than
  // cores pays for every spin. Two 2-thread bed runs at once on the 2 vCPUs: 1.23e7 sphere-steps/s
  // each with this (libgomp's barriers: 8.2e6, and 2.9e5 in one of two tries), 5.5e6 with
  // 10 000 pauses; alone, both spin counts ran at 4.01e7.
  static constexpr unsigned kSpinsBeforeYield = 2000;
  static void relax() {
#if defined(__x86_64__) || defined(__i386__)
    _mm_pause();
#endif
  }

  alignas(64) std::atomic<std::size_t> arrived_{0};
  alignas(64) std::atomic<unsigned> generation_{0};
  std::size_t n_ = 1;
};

// A relay along the team, for work that must be done thread after thread (a sum continued in
// thread order) while the rest of the team goes on: thread t's turn comes when thread t - 1 has
// passed; thread 0's at once. Every thread takes each turn once, in the same order of uses.
// Only the two neighbours meet: no thread waits for the whole team.
class TeamRelay {
public:
  TeamRelay() = default;
  // A copy is a new relay for a team of the same size (as TeamBarrier's).
  TeamRelay(const TeamRelay& o) { reset(o.n_); }
  TeamRelay& operator=(const TeamRelay& o) {
    reset(o.n_);
    return *this;
  }

  // For a team of n threads; not while any thread waits.
  void reset(std::size_t n) {
    n_ = n;
    slots_ = n > 1 ? std::make_unique<Slot[]>(n) : nullptr;
  }

  // Returns when thread me - 1 has passed as often as thread me has waited (this wait
  // included); what it wrote before passing is seen after it.
  void wait_turn(std::size_t me) {
    if (me == 0 || n_ < 2) return;
    const std::uint64_t turn = ++slots_[me].turns;
    for (unsigned spins = 0; slots_[me - 1].passed.load(std::memory_order_acquire) < turn;
         ++spins) {
      if (spins < 2000)  // TeamBarrier's spin count
        relax();
      else
        std::this_thread::yield();
    }
  }
  // Thread me's part is done: the next thread's turn.
  void pass(std::size_t me) {
    if (n_ < 2) return;
    Slot& s = slots_[me];
    s.passed.store(s.passed.load(std::memory_order_relaxed) + 1, std::memory_order_release);
  }

private:
  struct alignas(64) Slot {
    std::atomic<std::uint64_t> passed{0};  // written by its thread, read by the next
    std::uint64_t turns = 0;               // its thread's waits (its own)
  };
  static void relax() {
#if defined(__x86_64__) || defined(__i386__)
    _mm_pause();
#endif
  }
  std::unique_ptr<Slot[]> slots_;
  std::size_t n_ = 1;
};

}  // namespace demkit::ref
