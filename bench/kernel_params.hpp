// The EEPA parameter set of the contact-kernel benchmarks (bench_contact, perf_counts): the
// ESKAL values k1 = 1 kN/m, k2 = 3.5 kN/m, f0 = -3 mN, kadh = 0, e = 0.4, with kt = 2/7 k1 and
// mu = 0.5 (eq13 limit).
#pragma once

#include "reference/contact/eepa.hpp"

namespace demkit::bench {

inline ref::EepaParams kernel_eskal() {
  ref::EepaParams p;
  p.k1 = 1000;
  p.k2 = 3500;
  p.f0 = -0.003;
  p.e = 0.4;
  p.kt = 2000.0 / 7;
  p.mu = 0.5;
  return p;
}

}  // namespace demkit::bench
