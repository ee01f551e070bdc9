// The report data of `demkit report` (./kit run): every single case with its dt convergence
// study and force–overlap loop, every scene case once against its golden, and the restitution
// sweep; reports/make_report.py turns DIR/summary.json and DIR/data/ into report.md. Also the
// case-file helpers the CLI's case commands share with it.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cases/lib/runner.hpp"

namespace demkit::cases {

// What a case file is, one rule for every reader (demkit report, goldens --all, ctest's
// registration in tests/CMakeLists.txt): root/<group>/<name>.json, exactly one folder below root,
// not *.golden.json. A JSON file deeper below (cases/peers/<code>/report/...) is never a case.
bool is_case_file(const std::filesystem::path& root, const std::filesystem::path& file);

// Case files below root, sorted. group: only the folder of that name ("single" for the
// report); empty: every group (single, assembly, hard, uniaxial, ...).
std::vector<std::string> find_cases(const std::filesystem::path& root,
                                    const std::string& group = "single");

// {"<quantity>": {"reference": .., "oracle": ..}, ...}
nlohmann::json quantities_json(const CaseResult& r);

// The force–overlap loops as CSV: source,x,y (source reference|oracle).
std::string loop_csv(const CaseResult& r);

// Writes out_dir/summary.json and out_dir/data/*.csv (atomically); returns 0 when every case
// passes its golden, 1 otherwise. Progress lines go to stderr.
int write_report(const std::string& cases_root, const std::string& out_dir);

}  // namespace demkit::cases
