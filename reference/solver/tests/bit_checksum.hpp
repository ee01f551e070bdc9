// FNV-1a over the bytes of every double: the bitwise checksums of the solver tests (a change of
// any bit of any state value changes the sum).
#pragma once

#include <cstdint>
#include <cstring>

#include <Eigen/Core>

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

}  // namespace demkit::ref::test
