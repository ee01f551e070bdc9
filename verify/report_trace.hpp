// Printing a trace verdict: the human-readable text (default) and the JSON form (--format json).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "verify/judge.hpp"

namespace demkit::verify {

// `title` names the command ("demkit verify trace"); `source` the trace (file name or plug-in).
std::string trace_verdict_text(const std::string& title, const std::string& source,
                               const oracles::Law& law, const TraceVerdict& v);
// How far a recognised cause explains the rows: "explains every row (max error ...)" or
// "explains all but k of n rows (partly)" (the trace and plug-in verdicts' likely cause).
std::string explains(const Candidate& c, std::size_t rows);
nlohmann::json trace_verdict_json(const std::string& source, const oracles::Law& law,
                                  const TraceVerdict& v);

}  // namespace demkit::verify
