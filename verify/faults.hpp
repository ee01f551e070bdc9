// The catalogue of known faults of EEPA implementations (SPEC §1): each one a mistake that real
// DEM codes make or made. The recogniser (cause.hpp) re-runs a failing path with every fault,
// and with every pair of faults, and names the one that explains the trace best.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace demkit::verify {

enum class Fault : unsigned {
  // history (state update) faults
  adhesive_no_update,      // reload from the adhesive branch on the old k2 line
  adhesive_update_linear,  // LIGGGHTS D1/D2: delta_max = (k2+kadh)/(k2-k1) delta
  virgin_update_linear,    // delta_p = lambda_p delta instead of delta_p^n = lambda_p delta^n
  no_history_reset,        // delta_p survives a separation
  // dashpot faults
  damping_sign,
  damping_missing,
  damping_k2,
  damping_body_mass,
  // parameter faults
  f0_sign,
  f0_missing,
  kadh_missing,
  chi_ignored,
  exponent_ignored,
  k2_as_ratio,
  kadh_as_ratio,
  unload_on_k1,
  // limit_force faults
  limit_force_missing,
  limit_force_ignores_kadh,  // LIGGGHTS D3
  limit_force_default_on,    // LIGGGHTS D4
  force_clamped_nonnegative,
  count
};

inline constexpr std::size_t fault_count = static_cast<std::size_t>(Fault::count);

// A set of faults (bit i = Fault i); 0 is the correct law.
using FaultSet = std::uint32_t;
constexpr FaultSet bit(Fault f) {
  return FaultSet{1} << static_cast<unsigned>(f);
}
constexpr bool has(FaultSet s, Fault f) {
  return (s & bit(f)) != 0;
}

struct FaultInfo {
  Fault id;
  const char* name;   // stable id, e.g. "adhesive-no-update" (also the mutant plug-in names)
  const char* cause;  // one sentence for the verdict
};

const std::array<FaultInfo, fault_count>& fault_catalogue();
const FaultInfo& fault_info(Fault f);
std::optional<Fault> fault_by_name(std::string_view name);

// "a" or "a+b"; "none" for the empty set.
std::string fault_set_name(FaultSet s);
// The causes of the set, joined with "; and ".
std::string fault_set_cause(FaultSet s);

}  // namespace demkit::verify
