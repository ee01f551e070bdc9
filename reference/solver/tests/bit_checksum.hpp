// FNV-1a over the bytes of every double: the bitwise checksums of the solver tests (a change of
// any bit of any state value changes the sum).
#pragma once

#include <cstdint>
#include <cstring>

#include <Eigen/Core>

#include "reference/solver/solver.hpp"

namespace demkit::ref::test {

struct Fnv {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void add(double x) {
    std::uint64_t u;
    std::memcpy(&u, &x, sizeof u);
    for (int b = 0; b < 8; ++b) {
      h ^= (u >> (8 * b)) & 0xffu;
      h *= 0x100000001b3ull;
    }
  }
  void add(const Eigen::Vector3d& v) {
    for (int c = 0; c < 3; ++c)
      add(v[c]);
  }
};

// Every wall's load (total force, sum of f_n, contact count): the wall loads are summed partly on
// each thread (the wall pass's relay), in the one-thread order.
inline void add_wall_loads(Fnv& f, const Solver& solver) {
  for (const WallLoad& l : solver.system().walls.load) {
    f.add(l.force);
    f.add(l.normal_sum);
    f.add(static_cast<double>(l.contacts));
  }
}

// A run at width w on `threads` threads that really splits even a small scene between them.
inline SolverOptions split(SimdWidth w, int threads) {
  SolverOptions opt;
  opt.simd = w;
  opt.threads = threads;
  opt.min_parallel = 0;
  return opt;
}

}  // namespace demkit::ref::test
