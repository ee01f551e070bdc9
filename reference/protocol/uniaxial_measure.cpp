#include "reference/protocol/uniaxial_measure.hpp"

#include <cmath>

namespace demkit::ref::protocol {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

double porosity(double solid_volume, double area, double H) {
  return 1.0 - solid_volume / (area * H);
}

void observe_loading(LoadingState& L, const MeasureRules& m, double s, double H) {
  if (!L.contact && s > 0) {
    L.contact = 1;
    L.H_contact = H;
  }
  if (!L.have_eta_f_alt && s >= m.eta_f_stress_alt) {
    L.have_eta_f_alt = 1;
    L.H_eta_f_alt = H;
    L.eta_f_alt = porosity(m.solid_volume, m.area, H);
  }
  if (!L.have_eta_f && s >= m.eta_f_stress) {
    L.have_eta_f = 1;
    L.H_eta_f = H;
    L.eta_f = porosity(m.solid_volume, m.area, H);
  }
}

double loading_strain(const LoadingState& L, double H) {
  return L.contact ? (L.H_contact - H) / L.H_contact : kNaN;
}

bool crossed(LoadingState& L, double s, double H, double t) {
  if (!(s >= L.sigma1)) return false;
  L.sigma_cross = s;
  L.H_sigma1 = H;
  L.eps_sigma1 = loading_strain(L, H);
  L.t_sigma1 = t;
  return true;
}

bool PeakTracker::observe(double t, double H, double s) {
  if (!contact && s > 0) {
    contact = true;
    H0 = H;
  }
  if (!contact) return false;
  return observe_strain(t, (H0 - H) / H0, s);
}

bool PeakTracker::observe_strain(double t, double eps_a, double s) {
  eps = eps_a;
  if (!(s > peak)) return false;
  peak = s;
  eps_peak = eps;
  t_peak = t;
  return true;
}

void PeakTracker::row(double t, double Z, double f_at) {
  row_t.push_back(t);
  row_Z.push_back(Z);
  row_f_at.push_back(f_at);
}

void start_branch(BranchResult& b, const LoadingState& L) {
  b.sigma1 = L.sigma1;
  b.sigma_cross = L.sigma_cross;
  b.H_sigma1 = L.H_sigma1;
  b.H_eta_f = L.H_eta_f;
  b.eta_f = L.have_eta_f ? L.eta_f : kNaN;
  b.eta_f_alt = L.have_eta_f_alt ? L.eta_f_alt : kNaN;
}

void end_unloading(BranchResult& b, const MeasureRules& m, double H_c) {
  b.H_c = H_c;
  b.porosity_c = porosity(m.solid_volume, m.area, H_c);
}

void finish_branch(BranchResult& b, const LoadingState& L, const PeakTracker& u,
                   const MeasureRules& m) {
  const bool collapsed = b.stop_reason == "collapsed";
  b.peak_reached = b.stop_reason != "max_strain" && !collapsed;
  if (u.contact) b.H_unconfined_contact = u.H0;
  b.sigma_u = u.peak;
  b.t_peak = u.t_peak;
  b.strain_at_peak = collapsed ? kNaN : u.eps_peak;
  // Z and f_at at the peak: the unconfined row nearest it.
  std::size_t ip = 0;
  for (std::size_t j = 0; j < u.row_t.size(); ++j)
    if (std::abs(u.row_t[j] - b.t_peak) < std::abs(u.row_t[ip] - b.t_peak)) ip = j;
  const bool none = collapsed || ip >= u.row_t.size();
  b.Z_peak = none ? kNaN : u.row_Z[ip];
  b.f_atp = none ? kNaN : u.row_f_at[ip];
  const double eps_total = (L.H_eta_f - L.H_sigma1) / L.H_eta_f;
  const double eps_plastic = (L.H_eta_f - b.H_c) / L.H_eta_f;
  b.bulk_plasticity = L.have_eta_f ? eps_plastic / eps_total : kNaN;
  b.rumpf = b.f_atp > 0 ? b.sigma_u * m.rumpf_diameter * m.rumpf_diameter / b.f_atp : kNaN;
  b.rumpf_x = (1 - b.porosity_c) * b.Z_peak;
}

}  // namespace demkit::ref::protocol
