// Uniaxial flow-function cases (kind "uniaxial"): run and golden. The case file and its reader
// are uniaxial_spec.hpp; the units of work (tasks) uniaxial_tasks.hpp, run by uniaxial_jobs.hpp.
//
// Outputs with `demkit run CASE --out DIR` (every file atomic): DIR/result.json, and per seed
// DIR/seed<S>/fill.csv, per level DIR/seed<S>/sigma<kPa>/{confined,unloading,unconfined}.csv and
// vtk/<stage>.vtk. Quantities (and goldens): regression values, mean over the seeds.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "cases/lib/uniaxial_spec.hpp"

namespace demkit::cases {

struct Case;
struct CaseResult;
struct RunOptions;

// How uniaxial cases run their tasks (set by the CLI): jobs at a time (0: the core count), the
// demkit binary to start them with ("" runs them in this process), progress on stderr or not.
struct UniaxialSettings {
  int jobs = 0;
  std::string exe;
  bool quiet = false;
};
UniaxialSettings& uniaxial_settings();

// The work folder's stamp (case.json): the case id and its resolved parameters. `--resume`
// continues a work folder only if its stamp is this (uniaxial_run.cpp; `demkit uniaxial-stamp`).
nlohmann::json uniaxial_stamp(const Case& c, const UniaxialSpec& s);

// Runs the tasks (in this process or as child processes) and assembles result.json from their
// results (uniaxial_run.cpp).
CaseResult run_uniaxial_case(const Case& c, const UniaxialSpec& s, const RunOptions& opt);

// The golden of a case (uniaxial_golden.cpp): from a run, or from the result.json of an earlier
// `demkit run CASE --out DIR` (no re-run); InputError when the result is of another case or of
// other parameters.
nlohmann::json make_uniaxial_golden(const Case& c, const UniaxialSpec& s);
nlohmann::json uniaxial_golden_from_result(const Case& c, const UniaxialSpec& s,
                                           const nlohmann::json& result);

}  // namespace demkit::cases
