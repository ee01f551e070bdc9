// verify plugin: thousands of random paths through the plug-in and the oracle; the first
// failing path is shrunk to a minimal counterexample, and the plug-in's trace along the
// standard path goes through the trace judge (for the likely cause). What the random paths
// exercised (branches, transitions, ramps by branch) is recorded for the verdict.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "verify/coverage.hpp"
#include "verify/judge.hpp"
#include "verify/shrink.hpp"

namespace demkit::verify {

struct FuzzOptions {
  std::size_t paths = 2000;
  std::uint64_t seed = 1;
  Tolerance tol;
  std::optional<double> delta_scale;  // m; default: path_scale()
  double ramp_probability = 0.3;
};

struct FuzzReport {
  PathScale scale;
  std::size_t paths_run = 0, steps_run = 0;
  bool ramps_driven = false;                // drives_ramps(): tangential_force declared and kt > 0
  std::size_t ramps_run = 0;                // ramps driven (0 when !ramps_driven)
  std::size_t ramps_skipped = 0;            // paths whose ramp was not driven (!ramps_driven)
  Coverage coverage;                        // of the random paths run (ramps only when driven)
  std::optional<std::size_t> failing_path;  // 0-based index of the first failing path
  DrivePath original;
  Mismatch original_mismatch;
  std::optional<ShrinkResult> minimal;
  TraceVerdict standard;          // the plug-in along standard_path(scale), judged as a trace
  bool require_branches = false;  // --require-branches: the random paths must cover the standard
                                  // path's branches
  bool pass() const { return !failing_path && standard.pass; }  // the forces
  CoverageGap gap() const { return coverage_gap(coverage, standard.standard); }
  bool fails_coverage() const { return require_branches && !gap().complete(); }
  bool verdict() const { return pass() && !fails_coverage(); }
};

FuzzReport fuzz_plugin(const Plugin& plugin, const LawInput& in, const FuzzOptions& opt);

}  // namespace demkit::verify
