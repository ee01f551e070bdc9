#include "reference/solver/engine/balance.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#if defined(__x86_64__) || defined(__i386__)
#include <x86intrin.h>
#endif

namespace demkit::ref {

std::vector<std::size_t> recut(const std::vector<std::size_t>& cut, const std::vector<double>& busy,
                               std::size_t deadband) {
  const std::size_t nt = busy.size();
  if (nt < 2 || cut.size() != nt + 1 || cut.front() != 0) return cut;
  const std::size_t nb = cut.back();
  if (nb < nt) return cut;
  std::vector<double> speed(nt);
  double total_speed = 0;
  for (std::size_t t = 0; t < nt; ++t) {
    if (cut[t + 1] <= cut[t] || !(busy[t] > 0) || !std::isfinite(busy[t])) return cut;
    speed[t] = static_cast<double>(cut[t + 1] - cut[t]) / busy[t];
    total_speed += speed[t];
  }
  std::vector<std::size_t> next(nt + 1);
  next[0] = 0;
  next[nt] = nb;
  double even = 0;  // the boundary at which the threads before it are busy as long as the rest
  bool moved = false;
  for (std::size_t t = 1; t < nt; ++t) {
    even += static_cast<double>(nb) * speed[t - 1] / total_speed;
    const double half = 0.5 * (static_cast<double>(cut[t]) + even);
    const auto lo = static_cast<double>(next[t - 1] + 1), hi = static_cast<double>(nb - (nt - t));
    next[t] = static_cast<std::size_t>(std::llround(std::clamp(half, lo, hi)));
    const std::size_t d = next[t] > cut[t] ? next[t] - cut[t] : cut[t] - next[t];
    moved = moved || d > deadband;
  }
  return moved ? next : cut;
}

std::uint64_t team_ticks() {
#if defined(__x86_64__) || defined(__i386__)
  return __rdtsc();
#else
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::steady_clock::now().time_since_epoch())
                                        .count());
#endif
}

}  // namespace demkit::ref
