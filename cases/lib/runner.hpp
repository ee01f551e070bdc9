// Runs a single-contact case on the reference solver and on its oracle, side by side.
#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cases/lib/case_file.hpp"

namespace demkit::cases {

struct Quantity {
  std::string name;
  nlohmann::json reference;  // produced by the solver under test
  nlohmann::json oracle;     // the independent truth, computed now
};

struct CaseResult {
  std::string id, kind;
  std::vector<Quantity> quantities{};
  double dt = 0;          // reference time step (s); 0 for step-free kinds
  double time_scale = 0;  // sqrt(m*/k2_eff) (s) for time-stepped kinds
  // For the report: force–overlap loops (delta, f_n) of the reference and the oracle.
  std::vector<std::array<double, 2>> reference_loop{}, oracle_loop{};
  // Scene cases: loader warnings (dt rules), steps, wall-clock seconds of the run, files written
  // (relative to RunOptions::out_dir), the solver's kernel features.
  std::vector<std::string> warnings;
  std::uint64_t steps = 0;
  double seconds = 0;
  std::vector<std::string> files;
  std::string features;
  nlohmann::json extra{};  // uniaxial cases: the whole result.json
};

struct RunOptions {
  std::optional<double> dt_factor;  // overrides the case's
  bool want_loops = false;
  // Scene cases:
  double dt_scale = 1;                // multiplies the scene's dt
  std::optional<std::uint64_t> seed;  // replaces the scene's seed
  std::string out_dir;                // where the scene's outputs go ("" = none)
  // Uniaxial cases: continue the run in out_dir/work (left by a killed run) from its checkpoints
  // instead of starting afresh; refused when that run was of another case or other parameters.
  bool resume = false;
};

CaseResult run_case(const Case& c, const RunOptions& opt = {});

const Quantity* find_quantity(const CaseResult& r, const std::string& name);

}  // namespace demkit::cases
