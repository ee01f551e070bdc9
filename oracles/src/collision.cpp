// demkit oracles — collision dispatch and shared helpers.
//
// Time bound for "never separates" (stuck): 200 (pi T1 + m*/beta_n) with T1 = sqrt(m*/(k1 L^(n-1)))
// (L the undamped load scale, see length_scale). pi T1 is the undamped half period on k1 and
// m*/beta_n the relaxation time of the dashpot on a force-free plateau; a contact that has not
// ended after 200 of these either is caught in a potential well or creeps towards delta = 0 with
// a velocity below exp(-200) of its initial value, i.e. with restitution indistinguishable from
// capture. Both oracles use the same bound so their stuck verdicts agree.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "detail/collision_common.hpp"

namespace demkit::oracles {
namespace detail {

double length_scale(const Law& law, double v0) {
  const double n = law.n;
  const double dc = std::pow((n + 1) * law.mass_star * v0 * v0 / (2 * law.k1), 1.0 / (n + 1));
  const double df = std::pow(std::abs(law.f0) / law.k1, 1.0 / n);
  return std::max(dc, df);
}

bool edge_finish(double y, double a, double& dtau, double& y_end) {
  if (!(y < 0)) return false;
  const double disc = y * y - 2 * a * kEdge;
  if (disc < 0) return false;
  const double sq = std::sqrt(disc);
  dtau = 2 * kEdge / (-y + sq);  // root of kEdge + y t + a t^2/2 = 0 (stable form)
  y_end = -sq;
  return true;
}

bool finish_at_edge(const Rhs2& rhs, State2& x, double& tau) {
  State2 ds{};
  rhs(x, ds);
  double dtau = 0, y_end = 0;
  if (!edge_finish(x[1], ds[1], dtau, y_end)) return false;
  tau += dtau;
  x = {0.0, y_end};
  return true;
}

double graded_dt_limit(const State2& s) {
  if (!(s[0] < 0.5)) return std::numeric_limits<double>::infinity();
  return kGrade * std::max(s[0], kEdge) / std::max(std::abs(s[1]), 1e-300);
}

void set_outcome(CollisionResult& res, bool separated, double end_time, double restitution) {
  res.end_time = end_time;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (separated && !res.stuck) {
    res.restitution = restitution;
    res.contact_time = end_time;
  } else {
    res.stuck = true;
    res.restitution = nan;
    res.contact_time = nan;
  }
}

EventEffect apply_event(Ev e, Mode& mode) {
  EventEffect fx;
  switch (e) {
  case Ev::separation:
    fx.separated = true;
    break;
  case Ev::to_unload:
    fx.at_rest = fx.virgin_update = true;
    mode.br = Branch::unload;
    break;
  case Ev::to_adhesive:
    mode.br = Branch::adhesive;
    break;
  case Ev::to_load:
    mode.br = Branch::load;
    break;
  case Ev::turn:
    fx.at_rest = fx.stuck = true;
    break;
  case Ev::reload:
    fx.at_rest = fx.stuck = fx.adhesive_update = true;
    mode.br = Branch::unload;
    break;
  case Ev::clamp_on:
    mode.clamped = true;
    break;
  case Ev::clamp_off:
    mode.clamped = false;
    break;
  }
  return fx;
}

double k1_time_scale(const Law& law, double v0) {
  const double L = length_scale(law, v0);
  return std::sqrt(law.mass_star / (law.k1 * std::pow(L, law.n - 1)));
}

std::vector<double> sample_times(double t_end, std::size_t samples) {
  std::vector<double> t;
  if (samples == 0) return t;
  t.resize(samples);
  if (samples == 1) {
    t[0] = 0;
    return t;
  }
  for (std::size_t i = 0; i < samples; ++i)
    t[i] = t_end * static_cast<double>(i) / static_cast<double>(samples - 1);
  t.back() = t_end;
  return t;
}

}  // namespace detail

double collision_time_bound(const Law& law, double v0) {
  const double T1 = detail::k1_time_scale(law, v0);
  const double beta = damping_coefficient(law);
  const double relax = beta > 0 ? law.mass_star / beta : 0.0;
  return 200.0 * (3.14159265358979323846 * T1 + relax);
}

CollisionResult collide(const Law& law, double v0, const CollisionOptions& opt) {
  if (law.n == 1.0 && chi_of(law) == 1.0) return collide_analytic(law, v0, opt);
  return collide_odeint(law, v0, opt);
}

}  // namespace demkit::oracles
