// What a verdict's input exercised: the phases of SPEC §1 a contact went through (virgin
// loading, unloading and reloading on a k2 line, the adhesive branch, separation, a fresh
// contact after a separation) and the transitions between them, from the oracle's branch on
// every step. A verdict compares them with the standard path's (drive_path.hpp) for the same
// law and names the ones the input missed.
#pragma once

#include <array>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "demkit/oracles/law.hpp"
#include "verify/drive_path.hpp"

namespace demkit::verify {

enum class Phase { virgin, unloading, reloading, adhesive, separation, fresh_contact };
constexpr std::size_t kPhases = 6;
// "virgin loading", "unloading", "reloading", "adhesive", "separation", "fresh contact"
const char* phase_name(Phase p) noexcept;

struct Coverage {
  std::array<std::size_t, kPhases> steps{};                    // steps spent in each phase
  std::map<std::pair<Phase, Phase>, std::size_t> transitions;  // phase a -> phase b, how often
  std::size_t ramps = 0;                                       // tangential ramps driven
  std::array<std::size_t, kPhases> ramps_in{};                 // ... by the phase they were held in
  bool has(Phase p) const { return steps[static_cast<std::size_t>(p)] > 0; }
  std::size_t phases() const;  // number of phases exercised
  void merge(const Coverage& o);
};

// Classifies one contact's steps. A step's phase is its oracle branch (load = virgin loading,
// unload = unloading or reloading by the sign of the overlap change, adhesive), "separation" for
// a step out of contact after a contact, and "fresh contact" for the virgin loading of a contact
// that begins after a separation (its history must have been cleared). A step at the previous
// step's overlap (a hold, a ramp) keeps the previous phase. Steps before the first touch count
// for nothing.
class CoverageTracker {
public:
  void step(double delta, oracles::Branch b);
  void ramp();              // a tangential ramp held at the current phase
  void new_contact_path();  // the next steps are another contact (a new random path)
  const Coverage& coverage() const { return c_; }

private:
  void enter(Phase p);
  Coverage c_;
  std::optional<Phase> phase_;
  std::optional<double> prev_delta_;
  bool separated_ = false, fresh_ = false;
};

// The oracle's phases along a path (normal steps, then the ramp as a hold).
Coverage path_coverage(const oracles::Law& law, const DrivePath& p);
// The standard path's, at the scale verify plugin uses for this law.
Coverage standard_coverage(const oracles::Law& law, std::optional<double> delta_scale = {});

struct CoverageGap {
  std::vector<Phase> phases;                         // the standard path has them, the input not
  std::vector<std::pair<Phase, Phase>> transitions;  // ditto
  bool complete() const { return phases.empty(); }   // every branch of the standard path
};
CoverageGap coverage_gap(const Coverage& have, const Coverage& standard);

// "virgin loading 105, unloading 20, ..." and "virgin loading -> unloading, ..."
std::string phases_text(const Coverage& c);
std::string transitions_text(const std::vector<std::pair<Phase, Phase>>& t);
std::vector<std::pair<Phase, Phase>> transition_list(const Coverage& c);

}  // namespace demkit::verify
