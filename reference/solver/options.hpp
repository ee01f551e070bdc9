// What a Solver is asked for (SolverOptions) and what its scene holds (Features), and the vector
// widths of its batched passes: the step (solver.hpp) and the passes below it (engine/) read them.
#pragma once

#include <cstdint>
#include <string>

namespace demkit::ref {

// Vector width of the batched passes (engine/pair_batch.cpp). best: the widest the CPU has
// (AVX-512, AVX2, else SSE2); scalar: the one-pair-at-a-time kernel (engine/pair_kernel.cpp).
// Every width gives the same bits. A width the CPU lacks falls back to scalar.
enum class SimdWidth { best, scalar, sse2, avx2, avx512 };
// What the CPU gives for `want` (scalar if it cannot run it).
SimdWidth simd_width_available(SimdWidth want);
const char* simd_width_name(SimdWidth w);  // "best", "scalar", "sse2", "avx2", "avx512"
// The width of a name of simd_width_name(); std::invalid_argument naming the choices otherwise.
SimdWidth simd_width_from_name(const std::string& name);

struct SolverOptions {
  int threads = 1;   // OpenMP threads for the force loops
  double skin = -1;  // neighbour skin (m); < 0: 0.1 x the smallest sphere diameter
  // A step with fewer listed pairs and fewer bodies than this runs on one thread: a parallel
  // region costs microseconds, more on a loaded machine. Results are bitwise the same either way.
  long min_parallel = 2048;
  // Use the most general pair kernel (clumps + tangential + rolling) whatever the scene holds:
  // only for measuring what the specialisation saves (bench/bench_solver).
  bool generic_kernel = false;
  // Width of the batched pair kernel (one particle type, EEPA with n = chi = 1; other scenes run
  // the scalar kernel whatever this says).
  SimdWidth simd = SimdWidth::best;
  // Every this many steps the bodies' state is checked for NaN/inf (one pass over the bodies);
  // a non-finite state throws NumericalError (numerical_error.hpp). 0: never.
  std::uint64_t finite_check_every = 64;
  // Several threads summing their own bodies (owner mode): every this many steps of run() the
  // cut of the bodies between the threads moves toward equal measured busy times
  // (engine/balance.hpp). 0: the even split. Results are bitwise the same either way.
  std::uint64_t rebalance_every = 256;
};

struct Features {
  bool clumps = false;         // any body with more than one sphere or an offset sphere
  bool tangential = false;     // any pair law with mu > 0 and kt > 0
  bool rolling = false;        // any pair law with mu_r > 0
  bool adhesion = false;       // any pair law with f0 < 0 or kadh > 0 (reported only)
  bool hertz_mindlin = false;  // any type pair with the Hertz–Mindlin law
  bool walls = false;
  std::string name() const;  // e.g. "spheres+tangential"
};

}  // namespace demkit::ref
