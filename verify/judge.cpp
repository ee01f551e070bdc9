#include "verify/judge.hpp"

#include <algorithm>
#include <cmath>

#include "verify/model.hpp"
#include "verify/precision.hpp"

namespace demkit::verify {
namespace {

RowDetail detail(const Trace& tr, std::size_t i, const StepResult& r) {
  RowDetail d;
  d.row = i;
  d.line = i < tr.line.size() ? tr.line[i] : static_cast<int>(i) + 2;
  d.t = tr.t[i];
  d.delta = tr.delta[i];
  d.delta_dot = tr.delta_dot[i];
  d.f_trace = tr.f_n[i];
  d.f_oracle = r.f_n;
  d.f_hys_oracle = r.f_hys;
  d.f_nd_oracle = r.f_nd;
  d.branch = r.branch;
  d.delta_p_before = r.delta_p_before;
  d.delta_p_after = r.delta_p;
  if (!tr.delta_p.empty()) d.delta_p_trace = tr.delta_p[i];
  return d;
}

}  // namespace

TraceVerdict judge_trace(const oracles::Law& law, const Trace& tr, const Tolerance& tol,
                         bool recognise_cause, std::optional<double> delta_scale) {
  TraceVerdict v;
  v.tol = tol;
  v.rows = tr.rows();
  std::vector<StepResult> oracle(tr.rows());
  {
    LawModel m(law);
    ForceLevel level(law.f0);  // F of verify/tolerance.hpp
    CoverageTracker cov;
    for (std::size_t i = 0; i < tr.rows(); ++i) {
      oracle[i] = m.step(tr.delta[i], tr.delta_dot[i]);
      level.add_normal(oracle[i].f_n, oracle[i].f_hys, oracle[i].f_nd);
      cov.step(tr.delta[i], oracle[i].branch);
      v.rows_in_contact += tr.delta[i] > 0;
    }
    v.force_scale = level.normal;
    v.coverage = cov.coverage();
  }
  v.standard = standard_coverage(law, delta_scale);
  v.gap = coverage_gap(v.coverage, v.standard);
  if (v.force_scale == 0)  // never in contact, f0 = 0: judge on the trace's own scale
    for (double f : tr.f_n)
      v.force_scale = std::max(v.force_scale, std::abs(f));
  // the printed precision: resolution per row, added to the tolerance when small enough
  auto& pr = v.precision;
  const auto res = force_resolution(law, tr);
  pr.printed = tr.printed();
  pr.digits = tr.digits;
  pr.digits_delta = tr.digits_delta;
  pr.digits_delta_dot = tr.digits_delta_dot;
  pr.digits_f_n = tr.digits_f_n;
  for (std::size_t i = 0; i < tr.rows(); ++i) {
    pr.max_abs = std::max(pr.max_abs, res[i]);
    pr.rows_below += res[i] > tol.bound(oracle[i].f_n, v.force_scale);
  }
  pr.max_rel = v.force_scale > 0 ? pr.max_abs / v.force_scale : 0.0;
  pr.widened = pr.printed && pr.max_abs > 0 && pr.max_rel <= kAutoWidenRel;
  std::size_t bad_at_precision = 0;
  double fh = 0, dp = 0;
  for (std::size_t i = 0; i < tr.rows(); ++i) {
    const double err = tr.f_n[i] - oracle[i].f_n;
    if (std::abs(err) > v.max_abs || i == 0) {
      v.max_abs = std::abs(err);
      v.max_at = detail(tr, i, oracle[i]);
    }
    const double bound = tol.bound(oracle[i].f_n, v.force_scale);
    bad_at_precision += !(std::abs(err) <= bound + res[i]);
    if (!(std::abs(err) <= bound + (pr.widened ? res[i] : 0.0))) {
      if (!v.first_bad) v.first_bad = detail(tr, i, oracle[i]);
      ++v.bad_rows;
    }
    if (!tr.f_hys.empty()) fh = std::max(fh, std::abs(tr.f_hys[i] - oracle[i].f_hys));
    if (!tr.delta_p.empty()) dp = std::max(dp, std::abs(tr.delta_p[i] - oracle[i].delta_p));
  }
  if (!tr.f_hys.empty()) v.f_hys_max_abs = fh;
  if (!tr.delta_p.empty()) v.delta_p_max_abs = dp;
  v.max_rel = v.force_scale > 0 ? v.max_abs / v.force_scale : (v.max_abs > 0 ? INFINITY : 0.0);
  v.pass = v.bad_rows == 0;
  if (!v.pass && pr.printed && bad_at_precision == 0) {
    pr.explains = true;
    pr.atol_to_pass = round_up_1(tol.atol_rel + pr.max_rel);
  }
  // faults are scored at the trace's precision too (a rounded faulty trace is still recognised)
  if (!v.pass && recognise_cause && !pr.explains)
    v.causes =
        recognise(law, tr, tol, v.force_scale, bad_at_precision, 3, pr.printed ? &res : nullptr);
  return v;
}

}  // namespace demkit::verify
