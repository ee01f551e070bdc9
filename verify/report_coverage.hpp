// Printing what a verdict's input exercised (verify/coverage.hpp) next to the standard path's:
// the lines every verdict text carries and their JSON.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "verify/coverage.hpp"

namespace demkit::verify {

// "  branches   ...", "  transitions ...", "  not exercised ..." (unit: "rows" or "steps").
std::string coverage_text(const Coverage& have, const Coverage& standard, const CoverageGap& gap,
                          const std::string& unit);
// "" when every branch of the standard path was exercised, else
// " (partial: 4 of the standard path's 6 branches)".
std::string partial_note(const Coverage& standard, const CoverageGap& gap);
nlohmann::json coverage_json(const Coverage& have, const Coverage& standard,
                             const CoverageGap& gap);

}  // namespace demkit::verify
