#include "verify/faults.hpp"

#include <stdexcept>

namespace demkit::verify {

const std::array<FaultInfo, fault_count>& fault_catalogue() {
  // One row a fault, in the order of enum Fault (fault_info indexes it): id, name, cause.
  // clang-format off
  static const std::array<FaultInfo, fault_count> c{{
      {Fault::adhesive_no_update, "adhesive-no-update", "reload from the adhesive branch follows the old k2 line: the plastic overlap is not updated on the adhesive branch (delta_p^n <- delta^n + (kadh/k2) delta^chi is missing; LAMMPS' epa models in 2026)"},
      {Fault::adhesive_update_linear, "adhesive-update-linear", "the delta_p update on the adhesive branch uses delta instead of delta^n: delta_max = (k2 + kadh)/(k2 - k1) delta instead of delta_max^n = (k2 delta^n + kadh delta^chi)/(k2 - k1), so for n != 1 or chi != n a reload never leaves the adhesive branch (LIGGGHTS edinburgh/stiffness with fixKc on, cases/peers/liggghts/FINDINGS.md D1/D2)"},
      {Fault::virgin_update_linear, "virgin-update-linear", "the delta_p update on virgin loading uses delta instead of delta^n: delta_p = (1 - k1/k2) delta instead of delta_p^n = (1 - k1/k2) delta^n"},
      {Fault::no_history_reset, "no-history-reset", "missing history reset at separation: delta_p survives delta <= 0, so a new contact starts on the old k2 line instead of virgin loading"},
      {Fault::damping_sign, "damping-sign", "damping sign: f_nd = -beta_n delta_dot (the dashpot pushes along the motion)"},
      {Fault::damping_missing, "damping-missing", "no normal dashpot: beta_n = 0 although e < 1"},
      {Fault::damping_k2, "damping-k2", "beta_n computed from k2 instead of k1 (eq. 7 uses k1)"},
      {Fault::damping_body_mass, "damping-body-mass", "beta_n computed from one body's mass (2 m* for equal bodies) instead of the reduced mass m*"},
      {Fault::f0_sign, "f0-sign", "wrong f0 sign: the pull-off force is added as +|f0| (repulsive); SPEC's f0 <= 0 is attractive"},
      {Fault::f0_missing, "f0-missing", "f0 ignored: the constant pull-off force is missing"},
      {Fault::kadh_missing, "kadh-missing", "the adhesive branch is missing (kadh ignored: the unloading line ends on a plateau at f0)"},
      {Fault::chi_ignored, "chi-ignored", "the adhesive branch uses the exponent n instead of chi"},
      {Fault::exponent_ignored, "exponent-ignored", "the overlap exponent is ignored: a linear law (n = chi = 1) is used"},
      {Fault::k2_as_ratio, "k2-as-ratio", "k2 given as a stiffness where the code expects the ratio k2/k1: the code used k1*k2 (LIGGGHTS' UnloadingStiffness is a ratio)"},
      {Fault::kadh_as_ratio, "kadh-as-ratio", "kadh given as a stiffness where the code expects the ratio kadh/k1: the code used k1*kadh (LIGGGHTS' coefficientAdhesionStiffness is a ratio)"},
      {Fault::unload_on_k1, "unload-on-k1", "k2 ignored: unloading and reloading follow k1 (an elastic law, no plastic overlap)"},
      {Fault::limit_force_missing, "limit-force-missing", "limit_force requested but not applied: viscous tension (f_n < 0) is not clamped to 0"},
      {Fault::limit_force_ignores_kadh, "limit-force-ignores-kadh", "limit_force clamping ignores kadh: f_n = max(f_n, 0) whenever f0 = 0, which deletes the adhesive branch (LIGGGHTS' shadowed k_adh with limitForce on, FINDINGS.md D3)"},
      {Fault::limit_force_default_on, "limit-force-default-on", "limit_force clamping applied although limit_force is false: f_n = max(f_n, 0) for f0 = kadh = 0 (LIGGGHTS' default limitForce on, FINDINGS.md D4)"},
      {Fault::force_clamped_nonnegative, "force-clamped-nonnegative", "f_n clamped to >= 0 always: every attractive force (f0, adhesion, viscous tension) is removed"},
  }};
  // clang-format on
  return c;
}

const FaultInfo& fault_info(Fault f) {
  const auto i = static_cast<std::size_t>(f);
  if (i >= fault_count) throw std::out_of_range("fault_info: not a fault");
  return fault_catalogue()[i];
}

std::optional<Fault> fault_by_name(std::string_view name) {
  for (const auto& f : fault_catalogue())
    if (name == f.name) return f.id;
  return std::nullopt;
}

namespace {

// One field (name or cause) of every fault in the set, in catalogue order, joined by `sep`.
std::string joined(FaultSet s, const char* FaultInfo::*field, const char* sep) {
  std::string out;
  for (const auto& f : fault_catalogue())
    if (has(s, f.id)) {
      if (!out.empty()) out += sep;
      out += f.*field;
    }
  return out;
}

}  // namespace

std::string fault_set_name(FaultSet s) {
  const std::string out = joined(s, &FaultInfo::name, "+");
  return out.empty() ? "none" : out;
}

std::string fault_set_cause(FaultSet s) {
  return joined(s, &FaultInfo::cause, "; and ");
}

}  // namespace demkit::verify
