// The measurement of SPEC §6's bulk quantities from the samples of a uniaxial run: one
// implementation for the kit's own runs (UniaxialTest feeds it every step, and its curve rows)
// and for another code's curves (`demkit verify uniaxial` feeds it every row of the interchange
// CSVs, docs/validating-your-code.md). Plain arithmetic on (t, H, sigma_a) and (t, Z, f_at): no
// solver, no I/O.
//
//   loading      observe_loading(): the first contact (sigma_a > 0) fixes H_contact (eps_a's
//                reference), the first sigma_a >= eta_f_stress (_alt) the fill porosity eta_f;
//                crossed(): the first sigma_a >= sigma1 fixes H_sigma1
//   unloading    H_c = H when no particle touches the platen any more; eta_c = porosity(H_c)
//   unconfined   PeakTracker: the first contact fixes H0, eps = (H0 - H) / H0, the running peak
//                of sigma_a (the first of equal maxima) with its eps and t; Z and f_at at the
//                peak are those of the row nearest t_peak (the first of equally near rows)
//   derived      finish_branch(): sigma_u, eps_a at the peak, lambda_b = (H_eta_f - H_c) /
//                (H_eta_f - H_sigma1), Rumpf numbers
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace demkit::ref::protocol {

// 1 - V_solid / (A H): the porosity of a sample of solid volume V_solid in a cross-section A
// under a platen at height H (m above the bottom platen).
double porosity(double solid_volume, double area, double H);

struct MeasureRules {
  double solid_volume = 0;                            // m^3, of all particles
  double area = 0;                                    // m^2, the mould's cross-section
  double eta_f_stress = 500, eta_f_stress_alt = 300;  // Pa (UniaxialStages)
  double rumpf_diameter = 1e-3;                       // m
};

// What the unloading branch needs from the loading path (saved with the kit's checkpoint: plain
// bytes, so the layout is part of the checkpoint format UIAX2).
struct LoadingState {
  double H_contact = 0;  // H at the first contact of stage 2 (eps_a reference)
  double H_eta_f = 0, eta_f = 0, H_eta_f_alt = 0, eta_f_alt = 0;  // at eta_f_stress / _alt
  double sigma1 = 0, sigma_cross = 0, H_sigma1 = 0, eps_sigma1 = 0, t_sigma1 = 0;
  double inertial_max = 0;
  std::uint8_t contact = 0, have_eta_f = 0, have_eta_f_alt = 0, platen_placed = 0;
};

// One sample of the loading (stage 2 down): contact and fill porosities.
void observe_loading(LoadingState& L, const MeasureRules& m, double sigma_a, double H);
// eps_a of the loading at H: (H_contact - H) / H_contact, NaN before the first contact.
double loading_strain(const LoadingState& L, double H);
// sigma_a >= L.sigma1: the crossing, recorded (sigma_cross, H_sigma1, eps_sigma1, t_sigma1).
bool crossed(LoadingState& L, double sigma_a, double H, double t);

// The unconfined compression (stage 3 after the relaxation).
struct PeakTracker {
  bool contact = false;
  double H0 = 0;  // H at the first contact (the kit starts it at H_c)
  double eps = std::numeric_limits<double>::quiet_NaN();
  double peak = 0, eps_peak = 0, t_peak = 0;
  std::vector<double> row_t, row_Z, row_f_at;  // the stage's rows
  // One sample; true when it is a new peak (sigma_a > the peak so far, after the first contact).
  bool observe(double t, double H, double sigma_a);
  // The same in contact at a known strain eps_a (observe's second half).
  bool observe_strain(double t, double eps_a, double sigma_a);
  void row(double t, double Z, double f_at);
};

struct BranchResult {
  double sigma1 = 0, sigma_cross = 0;  // target, and sigma_a at the crossing step
  double sigma_u = 0, strain_at_peak = 0, t_peak = 0;
  bool peak_reached = false;
  // "drop" | "post_peak_strain" | "max_strain" | "collapsed" (the unconfined sample slumped: its
  // top below half the consolidated height when the relaxation ends, or the platen travelled
  // half that height without a touch; sigma_u = 0, no peak)
  std::string stop_reason;
  double porosity_c = 0, H_c = 0, H_sigma1 = 0, H_eta_f = 0;
  double eta_f = 0, eta_f_alt = 0;
  double Z_peak = 0, f_atp = 0, bulk_plasticity = 0, rumpf = 0, rumpf_x = 0;
  double inertial_number_max = 0;  // over stages 2 and 3 where sigma_a >= inertial_min_stress
  double H_unconfined_contact = 0;
  std::uint64_t steps = 0;  // steps of the branch
};

// The loading's values in b (sigma1, crossing, eta_f) at the start of a branch.
void start_branch(BranchResult& b, const LoadingState& L);
// The end of the unloading at H_c: b.H_c, b.porosity_c.
void end_unloading(BranchResult& b, const MeasureRules& m, double H_c);
// The derived quantities from the unconfined stage; b.stop_reason and b.H_c set before.
void finish_branch(BranchResult& b, const LoadingState& L, const PeakTracker& u,
                   const MeasureRules& m);

}  // namespace demkit::ref::protocol
