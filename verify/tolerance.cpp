#include "verify/tolerance.hpp"

#include <algorithm>
#include <cmath>

namespace demkit::verify {

double Tolerance::bound(double f_oracle, double scale) const {
  return rtol * std::abs(f_oracle) + atol_rel * scale;
}

bool Tolerance::within(double err, double f_oracle, double scale) const {
  return std::abs(err) <= bound(f_oracle, scale);
}

ForceLevel::ForceLevel(double f0) : normal(std::abs(f0)), tangential(std::abs(f0)) {}

void ForceLevel::add_normal(double f_n, double f_hys, double f_nd) {
  normal = std::max({normal, std::abs(f_n), std::abs(f_hys), std::abs(f_nd)});
  tangential = std::max(tangential, normal);  // until set_tangential: F
}

void ForceLevel::set_tangential(double mu, double kadh_term, double max_f_t) {
  tangential = std::max(std::abs(mu) * std::max(normal, std::abs(kadh_term)), std::abs(max_f_t));
  if (!(tangential > 0)) tangential = normal;
}

}  // namespace demkit::verify
