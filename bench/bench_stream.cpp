// This machine's limits for bench/limit.py: memory bandwidth by a STREAM-like triad
// a[i] = b[i] + s c[i] (3 arrays of 2^24 doubles, 384 MiB, far beyond the caches; counted as 24
// bytes per element, no write-allocate traffic; best of 10) and the floating-point peak of this
// build (multiply-add chains on 24 independent accumulators (12 SSE2 registers) in the portable
// SSE2 build, 2 flops each; best of 10), on 1 and 2 OpenMP threads; and the round trip of a
// cache line between two threads (one atomic passed back and forth, median of 5 runs of 200 000
// round trips), the cost a two-thread step pays for every line the other thread last wrote.
//   bench_stream     prints {"triad_GBps": {"1": .., "2": ..}, "peak_GFlops": {"1": .., "2": ..},
//                            "round_trip_ns": ..}
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double triad(int threads) {
  const long n = 1L << 24;
  std::vector<double> a(n), b(n), c(n);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (long i = 0; i < n; ++i) {
    a[i] = 0;
    b[i] = 1.0 + 1e-9 * static_cast<double>(i);
    c[i] = 2.0;
  }
  double best = 1e300;
  for (int rep = 0; rep < 10; ++rep) {
    const double s = 0.5 + 1e-3 * rep, t0 = now();
#pragma omp parallel for num_threads(threads) schedule(static)
    for (long i = 0; i < n; ++i)
      a[i] = b[i] + s * c[i];
    best = std::min(best, now() - t0);
  }
  if (a[n / 2] == 42) std::puts("");
  return 24.0 * static_cast<double>(n) / best * 1e-9;
}

double peak(int threads) {
  const long iters = 10'000'000;
  double best = 1e300, sink = 0;
  for (int rep = 0; rep < 10; ++rep) {
    const double t0 = now();
#pragma omp parallel num_threads(threads) reduction(+ : sink)
    {
      double x[24];
      for (int k = 0; k < 24; ++k)
        x[k] = 1.0 + 1e-3 * k + omp_get_thread_num();
      const double m = 0.999999999, d = 1e-9;
      for (long i = 0; i < iters; ++i)
        for (int k = 0; k < 24; ++k)
          x[k] = x[k] * m + d;
      for (int k = 0; k < 24; ++k)
        sink += x[k];
    }
    best = std::min(best, now() - t0);
  }
  if (sink == 42) std::puts("");
  return 2.0 * 24 * static_cast<double>(iters) * threads / best * 1e-9;
}

double round_trip_ns() {
  const long n = 200'000;
  std::vector<double> runs;
  for (int rep = 0; rep < 5; ++rep) {
    alignas(64) std::atomic<long> flag{0};
    double t = 0;
#pragma omp parallel num_threads(2) proc_bind(spread)
    {
      if (omp_get_thread_num() == 0) {
        const double t0 = now();
        for (long i = 0; i < n; ++i) {
          flag.store(2 * i + 1, std::memory_order_release);
          while (flag.load(std::memory_order_acquire) != 2 * i + 2) {
          }
        }
        t = now() - t0;
      } else {
        for (long i = 0; i < n; ++i) {
          while (flag.load(std::memory_order_acquire) != 2 * i + 1) {
          }
          flag.store(2 * i + 2, std::memory_order_release);
        }
      }
    }
    runs.push_back(t / static_cast<double>(n) * 1e9);
  }
  std::sort(runs.begin(), runs.end());
  return runs[runs.size() / 2];
}

}  // namespace

int main() {
  nlohmann::json j;
  for (int t : {1, 2}) {
    j["triad_GBps"][std::to_string(t)] = triad(t);
    j["peak_GFlops"][std::to_string(t)] = peak(t);
  }
  j["round_trip_ns"] = round_trip_ns();
  std::cout << j.dump() << "\n";
  return 0;
}
