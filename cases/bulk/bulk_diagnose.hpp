// `demkit verify uniaxial --diagnose` (issue 24 item 3): where another code's run deviates from a
// kit reference case, the kit runs that case in the variants the run declares (its law's
// differences from the case's, bulk_variants.hpp) or that --variant names, with the same runner as
// `demkit run`, and judges the run against each again; the variant that turns the deviating
// comparisons into agreeing ones is named.
//
// The kit cases are written and loaded (so checked: bad input before any run) by plan_kit_runs;
// run_kit_case runs one. The diagnosis is information: the command's exit code stays the verdict
// of the reference comparison.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cases/bulk/bulk_judge.hpp"
#include "cases/bulk/bulk_variants.hpp"

namespace demkit::cases::bulk {

// The reference's kit case: what the variants are made from.
struct ReferenceCase {
  nlohmann::json base;      // a case file's JSON, or a result.json's parameters (+ kind)
  nlohmann::json material;  // its resolved material (every key, kt included)
  input::LawBlock law;
  std::string source;  // the file it came from
  std::string id;      // its case id ("uniaxial/reduced"), for the text
};

// A case file (kind "uniaxial"): InputError when it is of another kind or does not read.
ReferenceCase reference_case_from_file(const std::string& file);
// A kit result.json: the case.json beside it when there is one (reports/golden-sources' layout,
// and what --diagnose --out writes), else its parameters; InputError when they are no case the
// kit can run now (e.g. a retired stage key of an older kit).
ReferenceCase reference_case_from_result(const nlohmann::json& result, const std::string& file);

// One kit run of the diagnosis (or the reference run of a --reference CASE).
struct KitRun {
  Variant variant;        // no switched keys: the reference case itself
  std::string case_file;  // written by plan_kit_runs, loaded (checked) there
  std::string out;        // the run's folder ("" : nothing kept)
  bool ran = false;
  std::string error;  // the kit could not run it (its message); "" otherwise
  nlohmann::json result;
  Judgement j;
  // quantity@level names of the reference comparison's deviating comparisons (and protocol:rate)
  std::vector<std::string> removed, still, introduced;
};

// Writes the case files of `variants` (and of the reference first when `with_reference`) below
// `dir`: dir/<name>/case.json (case id "<name>/case"), and loads each (bad input now). `keep`:
// the runs' outputs go to dir/<name>/ (result.json, the curves); otherwise nothing is kept.
std::vector<KitRun> plan_kit_runs(const ReferenceCase& ref, const std::vector<Variant>& variants,
                                  bool with_reference, const std::string& dir, bool keep,
                                  const std::vector<std::uint64_t>& seeds,
                                  const std::vector<double>& sigma1);

// What a variant costs beyond the reference's run, where it is known beforehand: a variant of k2
// moves the time step dt_factor sqrt(m/k2) (not a case with a fixed "dt"), so the steps by
// sqrt(k2 / k2_reference).
std::vector<std::string> cost_notes(const ReferenceCase& ref, const std::vector<Variant>& variants);

// Runs one (the runner of `demkit run`: uniaxial_settings()'s jobs and binary). A failure of the
// run (a stop rule, a task that failed) is recorded in `error` when `catch_failure`, else thrown.
void run_kit_case(KitRun& k, bool catch_failure);

struct Diagnosis {
  std::vector<Difference> differences;  // declared by run.json, then --variant, --contact-verdict
  std::vector<std::string> deviating;   // of the reference comparison
  std::vector<std::uint64_t> seeds;
  std::vector<double> sigma1;
  std::string reference_case;
  std::vector<KitRun> runs;  // the variants run (none when nothing deviates)
  int best = -1;             // index in runs of the variant that removes the most
  std::string conclusion;
  std::string out;                 // --out, "" when nothing is kept
  std::vector<std::string> notes;  // what a contact-level verdict gave no variant for
};

// The deviating comparisons of a judgement, "quantity@<K>kPa" (and "protocol:<rate>").
std::vector<std::string> deviating(const Judgement& j);
// Fills removed / still / introduced of every run that ran, best and the conclusion.
void conclude(Diagnosis& d);

nlohmann::json diagnosis_json(const Diagnosis& d);
std::string diagnosis_text(const Diagnosis& d, const Judgement& reference);

}  // namespace demkit::cases::bulk
