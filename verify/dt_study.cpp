#include "verify/dt_study.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "demkit/oracles/capture.hpp"
#include "demkit/oracles/collision.hpp"
#include "verify/collision_check.hpp"
#include "verify/format.hpp"
#include "verify/plain_dem.hpp"

namespace demkit::verify {
namespace {

oracles::Law random_law(std::mt19937_64& g, bool n_one_only) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  oracles::Law l{};
  const double dref = 1e-5;  // m: stiffnesses of n != 1 scaled so that k dref^n = k[N/m] dref
  l.n = (n_one_only || u(g) < 0.5) ? 1.0 : 1.5;
  l.chi = (!n_one_only && l.n == 1.0 && u(g) < 0.15) ? 1.5 : l.n;
  l.k1 = 1000.0 * std::pow(dref, 1.0 - l.n);
  l.k2 = u(g) < 0.2 ? l.k1 : l.k1 * (1.2 + 8.8 * u(g));
  l.f0 = u(g) < 0.4 ? 0.0 : -(5e-4 + 4.5e-3 * u(g));
  l.kadh = u(g) < 0.5 ? 0.0 : (0.05 + 0.95 * u(g)) * 1000.0 * std::pow(dref, 1.0 - l.chi);
  l.e = u(g) < 0.3 ? 1.0 : 0.3 + 0.65 * u(g);
  l.limit_force = l.f0 == 0 && l.kadh == 0 && u(g) < 0.3;
  l.mass_star = 2.618e-6;
  return l;
}

}  // namespace

DtStudyResult run_dt_study(std::size_t laws, std::size_t steps_per_law, std::uint64_t seed,
                           double max_stiffness_theta, bool n_one_only) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  DtStudyResult r;
  for (std::size_t i = 0; i < laws; ++i) {
    const auto law = random_law(g, n_one_only);
    const double v0 = 0.05 * std::pow(20.0, u(g));  // 0.05 .. 1 m/s, log-uniform
    const auto o = oracles::collide(law, v0);
    bool near_capture = o.stuck;
    if (!near_capture && (law.f0 != 0 || law.kadh != 0)) {
      try {
        near_capture = v0 < 1.5 * oracles::capture_velocity(law, 1e-6);
      } catch (const std::domain_error&) {
        near_capture = true;
      }
    }
    if (near_capture) {
      ++r.skipped_capture;
      continue;
    }
    const double rate = step_rate(law, o, v0);
    const double d = o.max_overlap;
    const double ks = law.n == 1.0
                          ? std::max(law.k2, law.kadh)
                          : std::max(law.n * law.k2 * std::pow(d, law.n - 1),
                                     law.kadh > 0 ? oracles::chi_of(law) * law.kadh *
                                                        std::pow(d, oracles::chi_of(law) - 1)
                                                  : 0.0);
    const double omega_k = std::sqrt(ks / law.mass_star);
    for (std::size_t k = 0; k < steps_per_law; ++k) {
      const double theta_k = 0.005 * std::pow(max_stiffness_theta / 0.005, u(g));
      const double dt = theta_k / omega_k;
      const double theta = rate * dt;
      if (theta > 0.3) continue;  // outside the documented range of the tolerance
      const auto p = plain_dem_collision(law, v0, dt, 1.0 - u(g));
      const std::string what =
          law_summary(law) + " v0=" + fmt(v0) + " dt=" + fmt(dt) + " Omega dt=" + fmt(theta, 3);
      if (p.stuck) {  // a capture is a restitution of 0: scored as such
        ++r.stuck_mismatch;
        r.stuck_example = what + ": oracle e " + fmt(o.restitution);
        if (o.restitution / theta > r.max_ratio_e) {
          r.max_ratio_e = o.restitution / theta;
          r.worst_e = what + ": captured vs e " + fmt(o.restitution);
        }
        continue;
      }
      ++r.collisions;
      r.max_theta = std::max(r.max_theta, theta);
      const double de = std::abs(p.restitution - o.restitution);
      if (de / theta > r.max_ratio_e) {
        r.max_ratio_e = de / theta;
        r.worst_e = what + ": e " + fmt(p.restitution) + " vs " + fmt(o.restitution);
      }
      r.max_ratio_e_stiffness_only = std::max(r.max_ratio_e_stiffness_only, de / (omega_k * dt));
      // the plateau drift of a plastic contact lasts ~1/e: its relative error is ~de/e
      const double rtc = std::abs(p.contact_time - o.contact_time) / o.contact_time / theta *
                         std::min(1.0, o.restitution);
      if (rtc > r.max_ratio_tc) {
        r.max_ratio_tc = rtc;
        r.worst_tc = what + ": tc " + fmt(p.contact_time) + " vs " + fmt(o.contact_time) + ", e " +
                     fmt(p.restitution) + " vs " + fmt(o.restitution);
      }
      const double rd = std::abs(p.max_overlap - o.max_overlap) / o.max_overlap / theta;
      if (rd > r.max_ratio_d) {
        r.max_ratio_d = rd;
        r.worst_d = what + ": dmax " + fmt(p.max_overlap) + " vs " + fmt(o.max_overlap);
      }
    }
  }
  return r;
}

}  // namespace demkit::verify
