// One loop compiled for each x86 vector width and picked at run time (the batched kernels:
// pair_batch.cpp, wall_batch.cpp, sphere_pass.cpp). A kernel is a type with an always-inline
// `static R run(const In&)` holding an `omp simd` loop; run_at() calls the copy compiled for the
// width (SSE2 is the portable baseline, and the fallback for SimdWidth::scalar). The copies are
// the same source, so they perform the same operations; the files that use this header are
// compiled without contraction (CMakeLists.txt), so every width gives the same bits.
#pragma once

#include "reference/solver/options.hpp"

namespace demkit::ref::simd {

template <class Kernel, class In> auto sse2(const In& in) {
  return Kernel::run(in);
}
template <class Kernel, class In> [[gnu::target("avx2")]] auto avx2(const In& in) {
  return Kernel::run(in);
}
template <class Kernel, class In> [[gnu::target("avx512f")]] auto avx512(const In& in) {
  return Kernel::run(in);
}

template <class Kernel, class In> auto run_at(SimdWidth w, const In& in) {
  switch (w) {
  case SimdWidth::avx512:
    return avx512<Kernel>(in);
  case SimdWidth::avx2:
    return avx2<Kernel>(in);
  default:
    return sse2<Kernel>(in);
  }
}

}  // namespace demkit::ref::simd
