// The calling thread's static share of n items (solver-internal: the phases of Solver::step).
#pragma once

#include <cstddef>

#include "reference/integrate/rigid_body.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace demkit::ref {

// [begin, end): contiguous, in thread order, the same in every phase (so a thread keeps its
// bodies from the kick to the gather). Outside a parallel region: everything.
inline BodyRange share(std::size_t n) {
#ifdef _OPENMP
  const auto t = static_cast<std::size_t>(omp_get_thread_num());
  const auto nt = static_cast<std::size_t>(omp_get_num_threads());
#else
  const std::size_t t = 0, nt = 1;
#endif
  return {n * t / nt, n * (t + 1) / nt};
}

}  // namespace demkit::ref
