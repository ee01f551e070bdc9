// The calling thread's static share of n items (engine-internal: the phases of a step, Team).
#pragma once

#include <cstddef>

#include "reference/integrate/rigid_body.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace demkit::ref {

// The calling thread's number and the team's size (0 and 1 outside a parallel region).
struct TeamSlot {
  std::size_t me, size;
};
inline TeamSlot team_slot() {
#ifdef _OPENMP
  return {static_cast<std::size_t>(omp_get_thread_num()),
          static_cast<std::size_t>(omp_get_num_threads())};
#else
  return {0, 1};
#endif
}

// [begin, end): contiguous, in thread order, the same in every phase (so a thread keeps its
// bodies from the kick to the gather). Outside a parallel region: everything.
inline BodyRange share(std::size_t n, TeamSlot slot) {
  return {n * slot.me / slot.size, n * (slot.me + 1) / slot.size};
}
inline BodyRange share(std::size_t n) {
  return share(n, team_slot());
}

}  // namespace demkit::ref
