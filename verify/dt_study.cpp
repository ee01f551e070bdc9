#include "verify/dt_study.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "demkit/oracles/capture.hpp"
#include "demkit/oracles/collision.hpp"
#include "verify/collision_check.hpp"
#include "verify/format.hpp"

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

// v0 below 1.5 v_capture (or stuck): the outcome itself is decided by the step there.
bool near_capture(const oracles::Law& law, const oracles::CollisionResult& o, double v0) {
  if (o.stuck) return true;
  if (law.f0 == 0 && law.kadh == 0) return false;
  try {
    return v0 < 1.5 * oracles::capture_velocity(law, 1e-6);
  } catch (const std::domain_error&) {
    return true;
  }
}

// Least-squares slope of log(err) against log(dt) over the samples with err > 0.
template <class Get> double fitted_order(const std::vector<DtSample>& s, Get get) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& x : s) {
    if (!(get(x) > 0)) continue;
    const double lx = std::log(x.dt), ly = std::log(get(x));
    n += 1, sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
  }
  return n < 2 ? NAN : (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace

DtStudyResult run_dt_study(std::size_t laws, std::size_t steps_per_law, std::uint64_t seed,
                           double max_stiffness_theta, bool n_one_only, std::FILE* rows) {
  std::mt19937_64 g(seed);
  if (rows)
    std::fprintf(rows,
                 "n,chi,k1,k2,f0,kadh,e,limit_force,v0,dt,e_o,tc_o,dmax_o,s_e,omega_k,"
                 "rate_damping,rate_pull_off,exit_drift,scheme,dem_stuck,dem_e,dem_tc,dem_dmax\n");
  std::uniform_real_distribution<double> u(0.0, 1.0);
  DtStudyResult r;
  for (std::size_t i = 0; i < laws; ++i) {
    const auto law = random_law(g, n_one_only);
    const double v0 = 0.05 * std::pow(20.0, u(g));  // 0.05 .. 1 m/s, log-uniform
    const auto o = judged_collision(law, v0);
    if (near_capture(law, o, v0)) {
      ++r.skipped_capture;
      continue;
    }
    const auto sc = step_scales(law, o, v0);
    for (std::size_t k = 0; k < steps_per_law; ++k) {
      const double theta_k = 0.005 * std::pow(max_stiffness_theta / 0.005, u(g));
      const double dt = theta_k / sc.omega_k;
      const double theta = sc.omega * dt;
      if (theta > 0.3) continue;  // outside the documented range of the tolerance
      const auto th = step_thetas(sc, o, dt);
      const double phase = 1.0 - u(g);
      for (Scheme scheme : {Scheme::verlet_half_step, Scheme::verlet_predicted}) {
        const auto p = plain_dem_collision(law, v0, dt, phase, scheme);
        if (rows)
          std::fprintf(rows,
                       "%g,%g,%.9g,%.9g,%.9g,%.9g,%g,%d,%.9g,%.9g,%.12g,%.12g,%.12g,%.9g,%.9g,%.9g,"
                       "%.9g,%.9g,%s,%d,%.12g,%.12g,%.12g\n",
                       law.n, oracles::chi_of(law), law.k1, law.k2, law.f0, law.kadh, law.e,
                       int(law.limit_force), v0, dt, o.restitution, o.contact_time, o.max_overlap,
                       sc.e_scale, sc.omega_k, sc.rate_damping, sc.rate_pull_off, sc.exit_drift,
                       scheme == Scheme::verlet_half_step ? "half_step" : "predicted", int(p.stuck),
                       p.restitution, p.contact_time, p.max_overlap);
        const std::string what = std::string(scheme_name(scheme)) + ", " + law_summary(law) +
                                 " v0=" + fmt(v0) + " dt=" + fmt(dt) +
                                 " Omega dt=" + fmt(theta, 3) + " s_e=" + fmt(sc.e_scale, 3);
        if (p.stuck) {  // a capture is a restitution of 0: scored as such
          ++r.stuck_mismatch;
          r.stuck_example = what + ": oracle e " + fmt(o.restitution);
          if (o.restitution / th.e > r.max_ratio_e) {
            r.max_ratio_e = o.restitution / th.e;
            r.worst_e = what + ": captured vs e " + fmt(o.restitution);
          }
          continue;
        }
        ++r.collisions;
        r.max_theta = std::max(r.max_theta, theta);
        const double de = std::abs(p.restitution - o.restitution);
        if (de / th.e > r.max_ratio_e) {
          r.max_ratio_e = de / th.e;
          r.worst_e = what + ": e " + fmt(p.restitution) + " vs " + fmt(o.restitution);
        }
        r.max_ratio_e_old = std::max(r.max_ratio_e_old, de / theta);
        const double rtc = std::abs(p.contact_time - o.contact_time) / o.contact_time / th.tc;
        if (rtc > r.max_ratio_tc) {
          r.max_ratio_tc = rtc;
          r.worst_tc = what + ": tc " + fmt(p.contact_time) + " vs " + fmt(o.contact_time) +
                       ", e " + fmt(p.restitution) + " vs " + fmt(o.restitution);
        }
        const double rd = std::abs(p.max_overlap - o.max_overlap) / o.max_overlap / th.d;
        if (rd > r.max_ratio_d) {
          r.max_ratio_d = rd;
          r.worst_d = what + ": dmax " + fmt(p.max_overlap) + " vs " + fmt(o.max_overlap);
        }
      }
    }
  }
  return r;
}

DtSample plain_dem_sample(const oracles::Law& law, double v0, double dt, int phases,
                          Scheme scheme) {
  const auto o = judged_collision(law, v0);
  const auto sc = step_scales(law, o, v0);
  const auto th = step_thetas(sc, o, dt);
  DtSample s{dt, sc.omega * dt, th.e, th.tc, th.d};
  int n = 0;
  for (int k = 1; k <= phases; ++k) {
    const auto p = plain_dem_collision(law, v0, dt, (k - 0.5) / phases, scheme);
    if (p.stuck) {
      ++s.stuck;
      continue;
    }
    const double de = std::abs(p.restitution - o.restitution);
    const double dtc = std::abs(p.contact_time - o.contact_time) / o.contact_time;
    const double dd = std::abs(p.max_overlap - o.max_overlap) / o.max_overlap;
    s.mean_de += de, s.mean_dtc += dtc, s.mean_dd += dd, ++n;
    s.max_de = std::max(s.max_de, de);
    s.max_dtc = std::max(s.max_dtc, dtc);
    s.max_dd = std::max(s.max_dd, dd);
  }
  if (n) s.mean_de /= n, s.mean_dtc /= n, s.mean_dd /= n;
  return s;
}

std::vector<DtGridRow> run_dt_grid(int levels, int phases, Scheme scheme) {
  struct Adhesion {
    const char* name;
    double f0, kadh;
    bool limit;
  };
  const Adhesion adhesions[] = {{"none", 0, 0, false},
                                {"limit_force", 0, 0, true},
                                {"f0", -0.001, 0, false},
                                {"f0+kadh", -0.001, 300, false}};
  std::vector<oracles::Law> laws;
  std::vector<std::string> labels;
  for (double n : {1.0, 1.5})
    for (double k2k1 : {1.0, 3.5, 10.0})
      for (double e : {0.4, 0.9, 1.0})
        for (const auto& a : adhesions) {
          if (n != 1.0 && (a.kadh != 0 || e == 0.4)) continue;  // n = 1.5, e = 0.4: always stuck
          if (k2k1 == 1.0 && a.kadh != 0) continue;             // kadh acts only for k2 > k1
          const double dref = 1e-5;  // as in the random study: k dref^n = k[N/m] dref
          oracles::Law l{};
          l.n = n;
          l.k1 = 1000.0 * std::pow(dref, 1.0 - n);
          l.k2 = k2k1 * l.k1;
          l.f0 = a.f0;
          l.kadh = a.kadh * std::pow(dref, 1.0 - n);
          l.e = e;
          l.limit_force = a.limit;
          if (a.limit && e == 1.0) continue;  // the clamp does nothing without a dashpot
          l.mass_star = 2.618e-6;
          laws.push_back(l);
          labels.push_back("n=" + fmt(n) + " k2/k1=" + fmt(k2k1) + " e=" + fmt(e) + " " + a.name);
        }
  std::vector<DtGridRow> rows;
  for (std::size_t i = 0; i < laws.size(); ++i)
    for (double v0 : {0.2, 1.0}) {
      const auto o = judged_collision(laws[i], v0);
      if (near_capture(laws[i], o, v0)) continue;
      const auto sc = step_scales(laws[i], o, v0);
      DtGridRow row{labels[i], laws[i], v0, o.restitution, sc.e_scale, {}, 0, 0, 0};
      for (int j = 0; j < levels; ++j)
        row.samples.push_back(
            plain_dem_sample(laws[i], v0, 0.1 / std::pow(4.0, j) / sc.omega_k, phases, scheme));
      row.order_e = fitted_order(row.samples, [](const DtSample& s) { return s.mean_de; });
      row.order_tc = fitted_order(row.samples, [](const DtSample& s) { return s.mean_dtc; });
      row.order_d = fitted_order(row.samples, [](const DtSample& s) { return s.mean_dd; });
      rows.push_back(std::move(row));
    }
  return rows;
}

}  // namespace demkit::verify
