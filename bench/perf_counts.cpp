// Fixed workloads whose instruction counts are tracked (ctest label `perf`, bench/perf_check.py).
// Each workload runs its measured region between CALLGRIND_TOGGLE_COLLECT marks, so that under
// `valgrind --tool=callgrind --collect-atstart=no` only that region is counted (set-up such as
// reading the bed CSV and the first neighbour build is not).
//
//   perf_counts WORKLOAD          run one workload, print "WORKLOAD checksum"
//   perf_counts --list            the workload names
//   perf_counts bed:LAW:STEPS     the bed with any law (hooke|eskal) and step count
//
// DEMKIT_PERF_SLOWDOWN=1 in the environment adds deliberate extra work inside the measured
// region, +4 % ... +20 % of a workload's instructions (a padded call every `stride` kernel calls;
// a padded pass over the spheres after every bed step): the `perf` test
// perf:slowed-kernel-caught runs the check with it and requires the regression to be reported.
// It never touches the solver; it only proves that the check sees a kernel a few % slower.
#include <valgrind/callgrind.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "bench/bed.hpp"
#include "bench/kernel_params.hpp"
#include "reference/contact/eepa.hpp"
#include "reference/contact/tangential.hpp"
#include "reference/solver/solver.hpp"

using namespace demkit;
using ref::EepaParams;

namespace {

bool slowed() {
  const char* s = std::getenv("DEMKIT_PERF_SLOWDOWN");
  return s && std::strcmp(s, "0") != 0;
}

struct Pad {
  int rounds = 0, stride = 1;  // extra rounds of pad() every `stride` kernel calls
};

// Extra dependent work the optimiser cannot remove (about 3 instructions per round).
[[gnu::noinline]] double pad(double x, int rounds) {
  for (int i = 0; i < rounds; ++i) {
    x = x * 1.0000001 + 1e-300;
    asm volatile("" : "+x"(x));
  }
  return x;
}

EepaParams eskal() {
  return bench::kernel_eskal();
}

// A loading / unloading / re-loading overlap path through every EEPA branch (4096 points).
std::vector<double> overlap_path() {
  std::vector<double> path(4096);
  for (std::size_t i = 0; i < path.size(); ++i)
    path[i] = 1e-5 * (0.45 + 0.55 * std::sin(0.01 * static_cast<double>(i)));
  return path;
}

// The inputs of the tangential workload along the path: a turning normal, a tangential velocity.
void tangential_inputs(std::size_t n, std::vector<Eigen::Vector3d>& normal,
                       std::vector<Eigen::Vector3d>& vt) {
  normal.resize(n);
  vt.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 1e-3 * static_cast<double>(i);
    normal[i] = Eigen::Vector3d(std::cos(a), std::sin(a), 0.1).normalized();
    vt[i] = Eigen::Vector3d(-std::sin(a) * 1e-2, std::cos(a) * 1e-2, 3e-3);
  }
}

enum class Kernel { normal, tangential };

// A kernel workload: 250 passes along the overlap path, one kernel call a point (the measured
// region); with DEMKIT_PERF_SLOWDOWN, a padded call every pd.stride points.
template <Kernel K> [[gnu::always_inline]] inline double kernel_passes(EepaParams p, Pad pd) {
  const auto c = ref::make_eepa_coeffs(p);
  const auto path = overlap_path();
  std::vector<Eigen::Vector3d> normal, vt;
  if constexpr (K == Kernel::tangential) tangential_inputs(path.size(), normal, vt);
  const bool slow = slowed();
  ref::NormalState sn;
  ref::TangentialState st;
  double acc = 0;
  CALLGRIND_TOGGLE_COLLECT;
  for (int rep = 0; rep < 250; ++rep)
    for (std::size_t i = 0; i < path.size(); ++i) {
      if constexpr (K == Kernel::normal)
        acc += ref::eepa_normal(c, 1e-4, sn, path[i], 0.01 * (i & 1 ? 1 : -1)).f_n;
      else
        acc +=
            ref::tangential_force(285.7, 1e-4, 1e3 * path[i], st, normal[i], vt[i], 1e-6).f_t.x();
      if (slow && i % pd.stride == 0) acc = pad(acc, pd.rounds);
    }
  CALLGRIND_TOGGLE_COLLECT;
  return acc;
}

double kernel_normal(EepaParams p, Pad pd) {
  return kernel_passes<Kernel::normal>(p, pd);
}

double kernel_tangential() {
  return kernel_passes<Kernel::tangential>(eskal(), {8, 32});
}

double bed(const std::string& law, int steps) {
  ref::SolverOptions o;
  o.threads = 1;
  ref::Solver solver(bench::bed_system(DEMKIT_BED_CSV, law), o);
  const bool slow = slowed();
  double acc = 0;
  CALLGRIND_TOGGLE_COLLECT;
  for (int k = 0; k < steps; ++k) {
    solver.step();
    if (slow)
      for (const auto& x : solver.system().spheres.position)
        acc = pad(acc + x.z(), 15);
  }
  CALLGRIND_TOGGLE_COLLECT;
  return acc + solver.kinetic_energy();
}

const std::map<std::string, std::function<double()>>& workloads() {
  static const std::map<std::string, std::function<double()>> w = {
      {"kernel-eepa-n1",
       [] {
         return kernel_normal(eskal(), {2, 64});
       }},
      {"kernel-eepa-n1-kadh",
       [] {
         auto p = eskal();
         p.kadh = 500;
         return kernel_normal(p, {2, 64});
       }},
      {"kernel-eepa-n1.5",
       [] {
         auto p = eskal();
         p.n = p.chi = 1.5;
         p.k1 *= std::pow(1e-5, -0.5);
         p.k2 *= std::pow(1e-5, -0.5);
         return kernel_normal(p, {8, 8});
       }},
      {"kernel-tangential", [] { return kernel_tangential(); }},
      {"bed-hooke-200", [] { return bed("hooke", 200); }},
      {"bed-eskal-200", [] { return bed("eskal", 200); }},
  };
  return w;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::string(argv[1]) == "--list") {
    for (const auto& [name, f] : workloads())
      std::printf("%s\n", name.c_str());
    return 0;
  }
  // bed:LAW:STEPS (hooke|eskal, any step count): for bench/limit.py's cachegrind / lackey runs,
  // which count the whole process and take the difference of two step counts.
  if (argc == 2 && std::strncmp(argv[1], "bed:", 4) == 0) {
    const std::string a = argv[1] + 4;
    const auto colon = a.find(':');
    if (colon == std::string::npos) return 2;
    std::printf("%s %.17g\n", argv[1], bed(a.substr(0, colon), std::atoi(a.c_str() + colon + 1)));
    return 0;
  }
  if (argc != 2 || !workloads().count(argv[1])) {
    std::fprintf(stderr, "usage: perf_counts WORKLOAD | --list\n");
    return 2;
  }
  const double r = workloads().at(argv[1])();
  std::printf("%s %.17g\n", argv[1], r);
  return 0;
}
