// Another code's test using demkit's oracles from an installed package: the linear
// spring-dashpot of the README (e = 0.4, tc = 1.6744e-4 s, dmax = 3.5153e-6 m at 0.1 m/s) from
// the exact collision oracle, checked against the closed form; prints the numbers.
#include <cmath>
#include <cstdio>

#include "demkit/oracles/oracles.hpp"

extern "C" int consumer_plugin_abi_version(void);

int main() {
  demkit::oracles::Law law;
  law.k1 = law.k2 = 1000;
  law.e = 0.4;
  law.mass_star = 2.618e-6;
  const auto r = demkit::oracles::collide(law, 0.1);
  const auto c = demkit::oracles::linear_impact(1000, 2.618e-6, 0.4, 0.1);
  std::printf("restitution %.10g contact_time %.10g max_overlap %.10g plugin_abi %d\n",
              r.restitution, r.contact_time, r.max_overlap, consumer_plugin_abi_version());
  const bool ok = std::abs(r.restitution - c.restitution) < 1e-9 &&
                  std::abs(r.contact_time - c.contact_time) < 1e-9 * c.contact_time &&
                  std::abs(r.max_overlap - c.max_overlap) < 1e-9 * c.max_overlap;
  std::puts(ok ? "consumer: ok" : "consumer: oracle and closed form disagree");
  return ok ? 0 : 1;
}
