// Google Benchmark: neighbour-list build, rebuild check and history merge for a packing of
// paired particles (SPEC §5: d = 1 mm spheres, centres 0.5 mm apart) at a solid fraction of
// about 0.55 in a bounded column, polydisperse radii ±5 %.
#include "reference/neighbor/history.hpp"
#include "reference/neighbor/neighbor_list.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

using demkit::ref::HistoryMap;
using demkit::ref::NeighborList;

struct Packing {
  std::vector<Eigen::Vector3d> x;
  std::vector<double> r;
  std::vector<std::uint32_t> body;
};

// Bodies on a jittered cubic lattice of spacing a (one dimer per site), random orientations.
Packing dimers(std::size_t spheres, std::uint64_t seed = 42) {
  const double d = 1e-3, a = 1.05e-3;
  const std::size_t bodies = spheres / 2;
  const int side = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(bodies) / 2.0)));
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Packing p;
  std::size_t b = 0;
  for (int k = 0; b < bodies; ++k)
    for (int j = 0; j < side && b < bodies; ++j)
      for (int i = 0; i < 2 * side && b < bodies; ++i, ++b) {
        const Eigen::Vector3d c(i * a * 0.75 + 0.05 * d * U(g), j * a * 1.2 + 0.05 * d * U(g),
                                k * a * 1.2 + 0.05 * d * U(g));
        Eigen::Vector3d dir(U(g), U(g), U(g));
        dir.normalize();
        for (int s = -1; s <= 1; s += 2) {
          p.x.push_back(c + s * 0.25e-3 * dir);
          p.r.push_back(0.5 * d * (1.0 + 0.05 * U(g)));
          p.body.push_back(static_cast<std::uint32_t>(b));
        }
      }
  return p;
}

void BM_Build(benchmark::State& st) {
  const Packing p = dimers(static_cast<std::size_t>(st.range(0)));
  NeighborList nl(0.1e-3);
  nl.build(p.x, p.r, p.body);  // warm-up: capacities
  for (auto _ : st) {
    nl.build(p.x, p.r, p.body);
    benchmark::DoNotOptimize(nl.keys().data());
  }
  st.counters["pairs"] = static_cast<double>(nl.size());
  st.counters["pairs_per_sphere"] =
      static_cast<double>(nl.size()) / static_cast<double>(p.x.size());
  // Time per sphere (printed with an SI prefix, e.g. 150n = 150 ns).
  st.counters["per_sphere"] = benchmark::Counter(static_cast<double>(p.x.size()),
                                                 benchmark::Counter::kIsIterationInvariantRate |
                                                     benchmark::Counter::kInvert);
}
BENCHMARK(BM_Build)->Arg(4400)->Arg(9000)->Arg(20000)->Unit(benchmark::kMicrosecond);

void BM_NeedsRebuild(benchmark::State& st) {
  const Packing p = dimers(static_cast<std::size_t>(st.range(0)));
  NeighborList nl(0.1e-3);
  nl.build(p.x, p.r, p.body);
  for (auto _ : st)
    benchmark::DoNotOptimize(nl.needs_rebuild(p.x));  // full pass (no move)
}
BENCHMARK(BM_NeedsRebuild)->Arg(9000)->Unit(benchmark::kMicrosecond);

void BM_HistoryMerge(benchmark::State& st) {
  Packing p = dimers(static_cast<std::size_t>(st.range(0)));
  NeighborList nl(0.1e-3);
  nl.build(p.x, p.r, p.body);
  std::mt19937_64 g(7);
  std::normal_distribution<double> N(0.0, 0.03e-3);
  for (auto& x : p.x)
    x += Eigen::Vector3d(N(g), N(g), N(g));
  nl.build(p.x, p.r, p.body);
  HistoryMap map;
  std::vector<double> dp(nl.previous_keys().size(), 1.0), dp_scratch;
  std::vector<Eigen::Vector3d> ts(nl.previous_keys().size(), Eigen::Vector3d::Ones()), ts_scratch;
  for (auto _ : st) {
    map.match(nl.previous_keys(), nl.keys());
    map.apply(dp, dp_scratch, 0.0);
    map.apply(ts, ts_scratch, Eigen::Vector3d::Zero().eval());
    st.PauseTiming();
    dp.resize(nl.previous_keys().size());  // realign with the old list for the next round
    ts.resize(nl.previous_keys().size());
    st.ResumeTiming();
  }
  st.counters["carried"] = static_cast<double>(map.carried());
}
BENCHMARK(BM_HistoryMerge)->Arg(9000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
