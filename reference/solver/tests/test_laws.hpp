// The EEPA law the solver tests build their scenes with: k1 = 1 kN/m, kt = 2/7 k1, the rest as
// given (SPEC §1–3 names).
#pragma once

#include "reference/contact/params.hpp"

namespace demkit::ref::test_laws {

inline EepaParams law(double k2 = 1000, double f0 = 0, double e = 0.4, double mu = 0,
                      double mu_r = 0) {
  EepaParams p;
  p.k1 = 1000;
  p.k2 = k2;
  p.f0 = f0;
  p.e = e;
  p.kt = 2000.0 / 7;
  p.mu = mu;
  p.mu_r = mu_r;
  return p;
}

}  // namespace demkit::ref::test_laws
