#include "verify/format.hpp"

#include <cmath>
#include <cstdio>

namespace demkit::verify {

std::string fmt(double x, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, x);
  return b;
}

std::string law_summary(const oracles::Law& l) {
  std::string s = "k1=" + fmt(l.k1) + " k2=" + fmt(l.k2) + " f0=" + fmt(l.f0) +
                  " kadh=" + fmt(l.kadh) + " n=" + fmt(l.n) + " chi=" + fmt(oracles::chi_of(l)) +
                  " e=" + fmt(l.e) + " limit_force=" + (l.limit_force ? "true" : "false");
  if (l.mass_star > 0)
    s += " m*=" + fmt(l.mass_star) + " beta_n=" + fmt(oracles::damping_coefficient(l));
  return s;
}

nlohmann::json law_json(const oracles::Law& l) {
  return {{"k1", l.k1},
          {"k2", l.k2},
          {"f0", l.f0},
          {"kadh", l.kadh},
          {"n", l.n},
          {"chi", oracles::chi_of(l)},
          {"e", l.e},
          {"limit_force", l.limit_force},
          {"mass_star", l.mass_star},
          {"beta_n", oracles::damping_coefficient(l)}};
}

nlohmann::json number(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

}  // namespace demkit::verify
