#include "cases/bulk/bulk_measure.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace demkit::cases::bulk {
using namespace ref::protocol;

BranchResult measure_level(const LevelCurves& L, const BulkRun& run, const MeasureSettings& s) {
  MeasureRules m;
  m.solid_volume = run.solid_volume;
  m.area = run.area;
  m.eta_f_stress = s.eta_f_stress;
  m.eta_f_stress_alt = s.eta_f_stress_alt;
  m.rumpf_diameter = s.rumpf_diameter;
  LoadingState load;
  load.sigma1 = L.sigma1;
  load.platen_placed = 1;
  const StageCurve& c = L.confined;
  for (std::size_t i = 0; i < c.t.size(); ++i) {
    observe_loading(load, m, c.sigma_a[i], c.H[i]);
    if (crossed(load, c.sigma_a[i], c.H[i], c.t[i])) break;  // the last row (bulk_run's rule)
  }
  BranchResult b;
  start_branch(b, load);
  end_unloading(b, m, L.unloading.H.back());
  PeakTracker u;
  u.H0 = b.H_c;
  const StageCurve& w = L.unconfined;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < w.t.size(); ++i) {
    u.observe(w.t[i], w.H[i], w.sigma_a[i]);
    u.row(w.t[i], w.Z.empty() ? nan : w.Z[i], w.f_at.empty() ? nan : w.f_at[i]);
  }
  bool past = false;
  if (u.contact)
    for (std::size_t i = 0; i < w.t.size(); ++i)
      if (w.t[i] > u.t_peak) {
        const double eps = (u.H0 - w.H[i]) / u.H0;
        past = past || w.sigma_a[i] < s.drop_fraction * u.peak ||
               eps >= u.eps_peak + s.post_peak_strain;
      }
  b.stop_reason = !u.contact ? "collapsed" : past ? "peak" : "no_peak";
  finish_branch(b, load, u, m);
  b.peak_reached = past;
  return b;
}

Rates measure_rates(const LevelCurves& L) {
  auto speed = [](const StageCurve& c) {
    const double dt = c.t.back() - c.t.front();
    return dt > 0 ? std::abs(c.H.back() - c.H.front()) / dt
                  : std::numeric_limits<double>::quiet_NaN();
  };
  return {speed(L.confined), speed(L.unloading), speed(L.unconfined)};
}

const std::vector<std::string>& judged_quantities() {
  static const std::vector<std::string> q = {"sigma_u",        "strain_at_peak", "fill_porosity",
                                             "porosity_c",     "Z_peak",         "f_atp",
                                             "bulk_plasticity"};
  return q;
}

double quantity(const BranchResult& b, const std::string& n) {
  if (n == "sigma_u") return b.sigma_u;
  if (n == "strain_at_peak") return b.strain_at_peak;
  if (n == "fill_porosity") return b.eta_f;
  if (n == "porosity_c") return b.porosity_c;
  if (n == "Z_peak") return b.Z_peak;
  if (n == "f_atp") return b.f_atp;
  if (n == "bulk_plasticity") return b.bulk_plasticity;
  throw std::logic_error("bulk: unknown quantity " + n);
}

}  // namespace demkit::cases::bulk
