// Golden files: <case>.golden.json beside each case. Each quantity carries its value (from the
// oracle), its tolerance and where that tolerance comes from:
//   { "case": "single/x",
//     "quantities": { "restitution": { "value": 0.4, "abs_tol": 1e-3, "why": "..." }, ... },
//     "oracle_rel_tol": 1e-9,
//     "produced_by": "./kit goldens --regenerate single/x" }
// A check compares the reference against each value within its tolerance, and the live oracle
// against the value within oracle_rel_tol (so a drifting oracle fails too). Tests never write
// goldens; only `demkit goldens --regenerate` does, printing the diff.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cases/lib/case_file.hpp"
#include "cases/lib/runner.hpp"

namespace demkit::cases {

// The live oracle must reproduce a golden value to this relative tolerance (the golden's
// "oracle_rel_tol"): the truths are deterministic, so anything larger is a changed oracle.
inline constexpr double kOracleRelTol = 1e-9;

struct CheckLine {
  bool pass;
  std::string text;
};

struct CheckReport {
  bool pass = true;
  std::vector<CheckLine> lines;
};

CheckReport compare_with_golden(const Case& c, const CaseResult& r, const nlohmann::json& golden);

// The dt convergence study of a time-stepped case: error of every numeric quantity against the
// oracle at each dt factor.
struct ConvergencePoint {
  double dt_factor;
  CaseResult result;
};
std::vector<ConvergencePoint> convergence_study(const Case& c, const std::vector<double>& factors);
// Observed order between two points for quantity q (NaN if not measurable).
double observed_order(const ConvergencePoint& coarse, const ConvergencePoint& fine,
                      const std::string& q);

// Builds the golden of a case (oracle values, tolerances with their reasons).
nlohmann::json make_golden(const Case& c);
// Uniaxial cases only: the golden from a run's result.json (`goldens --from-result`).
nlohmann::json make_golden_from_result(const Case& c, const nlohmann::json& result);

}  // namespace demkit::cases
