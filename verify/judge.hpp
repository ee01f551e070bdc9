// The trace verdict: the oracle's law re-run along the trace's own (delta, delta_dot) rows,
// every f_n compared within the tolerance, the first failing row described (branch and state),
// and, on failure, the recogniser's likely cause; what the rows exercised (coverage.hpp) beside
// what the standard path exercises for the same law.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "demkit/oracles/law.hpp"
#include "verify/cause.hpp"
#include "verify/coverage.hpp"
#include "verify/tolerance.hpp"
#include "verify/trace.hpp"

namespace demkit::verify {

struct RowDetail {
  std::size_t row = 0;  // 0-based data row
  int line = 0;         // line in the trace file
  double t = 0, delta = 0, delta_dot = 0;
  double f_trace = 0, f_oracle = 0, f_hys_oracle = 0, f_nd_oracle = 0;
  oracles::Branch branch = oracles::Branch::free;
  double delta_p_before = 0, delta_p_after = 0;  // oracle state around the row
  std::optional<double> delta_p_trace;           // the trace's own column, when present
};

// How the trace's printed digits bear on the verdict (verify/precision.hpp).
struct PrecisionInfo {
  bool printed = false;  // read from text (an in-memory trace is exact)
  int digits = 0;        // the trace's significant digits (Trace::digits)
  int digits_delta = 0, digits_delta_dot = 0, digits_f_n = 0;
  double max_abs = 0;          // N: largest force resolution r_i
  double max_rel = 0;          // max_abs / F
  std::size_t rows_below = 0;  // rows where the tolerance asked for is below r_i
  bool widened = false;        // r_i added to each row's tolerance (max_rel <= kAutoWidenRel)
  bool explains = false;       // failing, yet the correct law is within tolerance + r_i everywhere
  double atol_to_pass = 0;     // when explains: an --atol under which the trace passes
};

struct TraceVerdict {
  bool pass = false;
  Tolerance tol;
  double force_scale = 0;  // F = max |f_n|, |f_hys|, |f_nd|, |f0| of the oracle (tolerance.hpp)
  std::size_t rows = 0, rows_in_contact = 0, bad_rows = 0;
  double max_abs = 0;  // N
  double max_rel = 0;  // max_abs / F
  RowDetail max_at;    // row of max_abs
  std::optional<RowDetail> first_bad;
  std::vector<Candidate> causes;  // recogniser ranking, best first (failing traces only)
  PrecisionInfo precision;
  // Reported, not judged: implementations store history differently (e.g. LIGGGHTS keeps
  // delta_max, and keeps the old delta_p on the plastic plateau), and f_hys is derived.
  std::optional<double> f_hys_max_abs, delta_p_max_abs;
  Coverage coverage;              // the branches and transitions the rows exercised
  Coverage standard;              // those of the standard path for this law
  CoverageGap gap;                // the standard path's that the rows missed
  bool require_branches = false;  // --require-branches: a gap in the branches fails the verdict
  bool fails_coverage() const { return require_branches && !gap.complete(); }
  bool verdict() const { return pass && !fails_coverage(); }  // pass: the forces alone
};

// delta_scale: the standard path's scale for the coverage comparison (default path_scale()).
TraceVerdict judge_trace(const oracles::Law& law, const Trace& tr, const Tolerance& tol,
                         bool recognise_cause = true, std::optional<double> delta_scale = {});

}  // namespace demkit::verify
