#include "verify/report_trace.hpp"

#include "verify/faults.hpp"
#include "verify/format.hpp"
#include "verify/precision.hpp"
#include "verify/report_coverage.hpp"

namespace demkit::verify {
namespace {

std::string row_text(const RowDetail& d) {
  std::string s = "line " + std::to_string(d.line) + " (row " + std::to_string(d.row) +
                  "): t = " + fmt(d.t) + " s, delta = " + fmt(d.delta) +
                  " m, delta_dot = " + fmt(d.delta_dot) + " m/s\n";
  s += "      f_n trace = " + fmt(d.f_trace, 9) + " N, oracle = " + fmt(d.f_oracle, 9) +
       " N (f_hys " + fmt(d.f_hys_oracle, 9) + " + f_nd " + fmt(d.f_nd_oracle, 9) + "), error " +
       fmt(d.f_trace - d.f_oracle, 3) + " N\n";
  s += "      oracle branch " + std::string(oracles::branch_name(d.branch)) + ", delta_p " +
       fmt(d.delta_p_before) + " -> " + fmt(d.delta_p_after) + " m";
  if (d.delta_p_trace) s += " (trace delta_p " + fmt(*d.delta_p_trace) + " m)";
  return s + "\n";
}

nlohmann::json row_json(const RowDetail& d) {
  nlohmann::json j{{"row", d.row},
                   {"line", d.line},
                   {"t", d.t},
                   {"delta", d.delta},
                   {"delta_dot", d.delta_dot},
                   {"f_n_trace", d.f_trace},
                   {"f_n_oracle", d.f_oracle},
                   {"f_hys_oracle", d.f_hys_oracle},
                   {"f_nd_oracle", d.f_nd_oracle},
                   {"branch", oracles::branch_name(d.branch)},
                   {"delta_p_before", d.delta_p_before},
                   {"delta_p_after", d.delta_p_after}};
  j["delta_p_trace"] = d.delta_p_trace ? nlohmann::json(*d.delta_p_trace) : nlohmann::json(nullptr);
  return j;
}

std::string digits(const PrecisionInfo& p) {
  return std::to_string(p.digits) + " significant digits (most in one cell: delta " +
         std::to_string(p.digits_delta) + ", delta_dot " + std::to_string(p.digits_delta_dot) +
         ", f_n " + std::to_string(p.digits_f_n) + ")";
}

std::string precision_text(const TraceVerdict& v) {
  const auto& p = v.precision;
  std::string s = "  precision  printed to " + digits(p) +
                  ": rounding moves f_n by <= " + fmt(p.max_rel, 2) + " F";
  if (p.widened)
    return s + ", added to each row's tolerance (<= " + fmt(kAutoWidenRel, 1) +
           " F, 4x below the smallest effect of a catalogued fault)\n";
  if (p.rows_below > 0)
    s += "; the tolerance asked for is below that on " + std::to_string(p.rows_below) + " of " +
         std::to_string(v.rows) + " rows (the trace cannot resolve it)";
  return s + "\n";
}

std::string atol_flag(const PrecisionInfo& p) {
  return "--atol " + fmt(p.atol_to_pass, 1);
}

}  // namespace

std::string explains(const Candidate& c, std::size_t rows) {
  if (c.explains_all()) return "explains every row (max error " + fmt(c.max_abs, 3) + " N)";
  return "explains all but " + std::to_string(c.bad_rows) + " of " + std::to_string(rows) +
         " rows (partly)";
}

std::string trace_verdict_text(const std::string& title, const std::string& source,
                               const oracles::Law& law, const TraceVerdict& v) {
  std::string s =
      title + ": " + (v.verdict() ? "PASS" : "FAIL") + partial_note(v.standard, v.gap) + "\n";
  s += "  trace      " + source + ": " + std::to_string(v.rows) + " rows, " +
       std::to_string(v.rows_in_contact) + " in contact\n";
  s += "  law        " + law_summary(law) + "\n";
  s += "  tolerance  |f_n - f_oracle| <= " + fmt(v.tol.rtol, 3) + " |f_oracle| + " +
       fmt(v.tol.atol_rel, 3) +
       " F, F = max(|f_n|, |f_hys|, |f_nd|, |f0|) of the oracle = " + fmt(v.force_scale, 4) +
       " N\n";
  if (v.precision.printed) s += precision_text(v);
  s += "  max error  " + fmt(v.max_abs, 3) + " N = " + fmt(v.max_rel, 3) + " F at line " +
       std::to_string(v.max_at.line) + " (t = " + fmt(v.max_at.t) + " s)\n";
  s += "  rows out of tolerance: " + std::to_string(v.bad_rows) + " of " + std::to_string(v.rows) +
       "\n";
  s += coverage_text(v.coverage, v.standard, v.gap, "rows");
  if (v.fails_coverage())
    s += "  FAIL by --require-branches: the rows miss " + std::to_string(v.gap.phases.size()) +
         " of the standard path's branches\n";
  else if (!v.gap.complete() && v.pass)
    s += "  note       PASS on fewer branches than the standard path's: the missing ones are not "
         "checked (--require-branches makes this a failure)\n";
  if (v.first_bad) s += "  first failure at " + row_text(*v.first_bad);
  if (!v.pass) {
    if (v.precision.explains) {
      s += "  likely cause [trace-precision]: the trace is printed to " + digits(v.precision) +
           ": the correct law is within the tolerance plus the rounding of the printed columns on "
           "every row, and that rounding (up to " +
           fmt(v.precision.max_rel, 2) +
           " F) is more than the "
           "tolerance asked for and too coarse to add unasked (> " +
           fmt(kAutoWidenRel, 1) +
           " F)\n"
           "      to judge at the trace's precision pass " +
           atol_flag(v.precision) +
           " (faults smaller than that go unseen), or print >= 9 significant digits (%.9g)\n";
    } else if (v.causes.empty()) {
      s += "  likely cause: not recognised (no variant of the fault catalogue explains more rows "
           "than the correct law)\n";
    } else {
      const auto& c = v.causes.front();
      s += "  likely cause [" + fault_set_name(c.faults) + "]: " + fault_set_cause(c.faults) +
           "\n      " + explains(c, v.rows) + "\n";
      for (std::size_t i = 1; i < v.causes.size(); ++i)
        s += "  " + std::string(v.causes[i].explains_all() ? "equally" : "next") + " [" +
             fault_set_name(v.causes[i].faults) + "]: " + explains(v.causes[i], v.rows) + "\n";
    }
  }
  if (v.f_hys_max_abs || v.delta_p_max_abs) {
    s += "  not judged:";
    if (v.f_hys_max_abs) s += " max |f_hys - oracle| = " + fmt(*v.f_hys_max_abs, 3) + " N";
    if (v.delta_p_max_abs)
      s += std::string(v.f_hys_max_abs ? "," : "") +
           " max |delta_p - oracle| = " + fmt(*v.delta_p_max_abs, 3) + " m";
    s += "\n";
  }
  return s;
}

nlohmann::json trace_verdict_json(const std::string& source, const oracles::Law& law,
                                  const TraceVerdict& v) {
  nlohmann::json j;
  j["verdict"] = v.verdict() ? "pass" : "fail";
  j["forces_verdict"] = v.pass ? "pass" : "fail";
  j["require_branches"] = v.require_branches;
  j["coverage"] = coverage_json(v.coverage, v.standard, v.gap);
  j["source"] = source;
  j["law"] = law_json(law);
  j["rows"] = v.rows;
  j["rows_in_contact"] = v.rows_in_contact;
  j["tolerance"] = {
      {"rtol", v.tol.rtol}, {"atol_rel", v.tol.atol_rel}, {"force_scale", v.force_scale}};
  j["max_abs_error"] = v.max_abs;
  j["max_rel_error"] = number(v.max_rel);
  j["max_error_at"] = row_json(v.max_at);
  j["rows_out_of_tolerance"] = v.bad_rows;
  j["first_failure"] = v.first_bad ? row_json(*v.first_bad) : nlohmann::json(nullptr);
  nlohmann::json causes = nlohmann::json::array();
  for (const auto& c : v.causes)
    causes.push_back({{"id", fault_set_name(c.faults)},
                      {"cause", fault_set_cause(c.faults)},
                      {"rows_out_of_tolerance", c.bad_rows},
                      {"max_abs_error", c.max_abs},
                      {"explains_all", c.explains_all()}});
  const auto& p = v.precision;
  if (p.explains)
    causes.push_back({{"id", "trace-precision"},
                      {"cause", "the trace's printed digits"},
                      {"rows_out_of_tolerance", 0},
                      {"explains_all", true},
                      {"flag", atol_flag(p)}});
  j["causes"] = causes;
  j["cause"] = p.explains         ? nlohmann::json("trace-precision")
               : v.causes.empty() ? nlohmann::json(nullptr)
                                  : nlohmann::json(fault_set_name(v.causes.front().faults));
  j["precision"] = {
      {"printed", p.printed},
      {"digits", p.digits},
      {"digits_per_column",
       {{"delta", p.digits_delta}, {"delta_dot", p.digits_delta_dot}, {"f_n", p.digits_f_n}}},
      {"resolution_max_abs", number(p.max_abs)},
      {"resolution_max_rel", number(p.max_rel)},
      {"rows_tolerance_below_resolution", p.rows_below},
      {"widened", p.widened},
      {"auto_widen_limit_rel", kAutoWidenRel},
      {"atol_to_pass", p.explains ? nlohmann::json(p.atol_to_pass) : nlohmann::json(nullptr)}};
  j["not_judged"] = {{"f_hys_max_abs",
                      v.f_hys_max_abs ? nlohmann::json(*v.f_hys_max_abs) : nlohmann::json(nullptr)},
                     {"delta_p_max_abs", v.delta_p_max_abs ? nlohmann::json(*v.delta_p_max_abs)
                                                           : nlohmann::json(nullptr)}};
  return j;
}

}  // namespace demkit::verify
