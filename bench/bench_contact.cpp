// Cost of one EEPA normal-force evaluation per variant: what n = 1 (no pow) and no adhesion
// save, the kind of saving the solver's specialised kernels are built on.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "bench/kernel_params.hpp"
#include "reference/contact/eepa.hpp"

using namespace demkit::ref;

static void run(benchmark::State& st, EepaParams p) {
  const auto c = make_eepa_coeffs(p);
  std::vector<double> path(4096);
  for (std::size_t i = 0; i < path.size(); ++i)
    path[i] = 1e-5 * (0.5 + 0.5 * std::sin(0.01 * static_cast<double>(i)));
  NormalState s;
  for (auto _ : st) {
    double acc = 0;
    for (double d : path)
      acc += eepa_normal(c, 1e-4, s, d, 0.01).f_n;
    benchmark::DoNotOptimize(acc);
  }
  st.SetItemsProcessed(st.iterations() * static_cast<long>(path.size()));
}

static EepaParams base() {
  return demkit::bench::kernel_eskal();
}

static void BM_eepa_n1(benchmark::State& st) {
  run(st, base());
}
static void BM_eepa_n1_kadh(benchmark::State& st) {
  auto p = base();
  p.kadh = 500;
  run(st, p);
}
static void BM_eepa_n15(benchmark::State& st) {
  auto p = base();
  p.n = p.chi = 1.5;
  run(st, p);
}
static void BM_eepa_n15_chi12(benchmark::State& st) {
  auto p = base();
  p.n = 1.5;
  p.chi = 1.2;
  p.kadh = 500;
  run(st, p);
}
BENCHMARK(BM_eepa_n1);
BENCHMARK(BM_eepa_n1_kadh);
BENCHMARK(BM_eepa_n15);
BENCHMARK(BM_eepa_n15_chi12);
BENCHMARK_MAIN();
