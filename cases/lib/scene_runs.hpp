// Runs of a scene case (internal to cases/lib): its measures, one run with its probes (and, for
// the nominal run, its truths), and the tolerance policies the golden applies.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cases/lib/scene_case.hpp"
#include "cases/lib/truths.hpp"
#include "reference/scene/scene.hpp"

namespace demkit::cases {

struct Measure {
  std::string name;
  nlohmann::json probe, truth, tolerance;
  std::string note;
};
std::vector<Measure> measures_of(const nlohmann::json& measure);

// One run of the case: the probes' values and (for the nominal run) the truths.
struct RunOutput {
  std::vector<double> values;
  std::vector<TruthValue> truths;
  double dt = 0;
  std::uint64_t steps = 0;
  double seconds = 0;
  std::vector<std::string> warnings, files;
  std::string features;
};
RunOutput run_once(const SceneSpec& sp, const ref::scene::LoadOptions& lo, bool with_truth,
                   const std::string& out_dir);

// A finite number, or null.
nlohmann::json number_or_null(double x);

struct Tolerance {
  enum class Kind { stated, dt_study, ensemble } kind = Kind::stated;
  double abs_tol = 0, rel_tol = 0;
  std::string why;
  double scale = 2, safety = 10, floor_rel = 1e-8, floor_abs = 0, expected_order = 1, k = 3;
};
Tolerance read_tolerance(const nlohmann::json& j, const std::string& where);

}  // namespace demkit::cases
