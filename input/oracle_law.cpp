#include "input/oracle_law.hpp"

namespace demkit::input {

oracles::Law to_oracle_law(const LawBlock& b, double mass_star) {
  oracles::Law l{};
  l.k1 = b.k1;
  l.k2 = b.k2;
  l.f0 = b.f0;
  l.kadh = b.kadh;
  l.n = b.n;
  l.chi = b.chi;
  l.e = b.e;
  l.limit_force = b.limit_force;
  l.mass_star = mass_star;
  return l;
}

oracles::FrictionLimit to_oracle_friction_limit(const LawBlock& b) {
  if (b.friction_limit == "total-normal") return oracles::FrictionLimit::total_normal;
  if (b.friction_limit == "positive-normal") return oracles::FrictionLimit::positive_normal;
  return oracles::FrictionLimit::eq13;
}

}  // namespace demkit::input
