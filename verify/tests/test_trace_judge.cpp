// The trace judge and the default tolerance: a trace of the law (computed from the oracle's
// path and the closed-form dashpot) passes; a perturbed row is found at its line; the default
// tolerance sits 100x above print rounding and 100x below the smallest catalogued fault.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <set>
#include <string>

#include "demkit/oracles/path.hpp"
#include "input/input_error.hpp"
#include "verify/drive_path.hpp"
#include "verify/judge.hpp"
#include "verify/model.hpp"
#include "verify/tests/test_support.hpp"

using namespace demkit;
using namespace demkit::verify;
using namespace demkit::verify::test;

namespace {

oracles::Law law(double n, double chi, double f0, double kadh, double e, bool limit = false) {
  return scaled_law(n, chi, f0, kadh, e, 3.5, limit);
}

// The trace of the correct law along a path, from the oracle's path and eq. 7 in closed form.
Trace oracle_trace(const oracles::Law& l, const DrivePath& p) {
  std::vector<double> d;
  for (const auto& s : p.steps)
    d.push_back(s.delta);
  const auto o = oracles::path_oracle(l, d);
  const double le = std::log(l.e);
  const double beta = l.e < 1
                          ? 2 * (-le / std::sqrt(le * le + std::numbers::pi * std::numbers::pi)) *
                                std::sqrt(l.mass_star * l.k1)
                          : 0.0;
  Trace tr;
  for (std::size_t i = 0; i < d.size(); ++i) {
    tr.t.push_back(static_cast<double>(i) * p.dt);
    tr.delta.push_back(d[i]);
    tr.delta_dot.push_back(p.steps[i].delta_dot);
    double f = d[i] > 0 ? o[i].f_hys + beta * p.steps[i].delta_dot : 0.0;
    if (oracles::clamp_active(l)) f = std::max(f, 0.0);  // limit_force (SPEC §1)
    tr.f_n.push_back(f);
    tr.line.push_back(static_cast<int>(i) + 2);
  }
  return tr;
}

Trace fault_trace(const oracles::Law& l, const DrivePath& p, FaultSet f) {
  Trace tr = oracle_trace(l, p);
  LawModel m(l, f);
  for (std::size_t i = 0; i < tr.rows(); ++i)
    tr.f_n[i] = m.step(tr.delta[i], tr.delta_dot[i]).f_n;
  return tr;
}

double round_sig(double x, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, x);
  return std::strtod(b, nullptr);
}

const std::vector<oracles::Law>& laws() {
  static const std::vector<oracles::Law> l = {
      law(1, 1, -0.003, 500, 0.4), law(1.5, 1.5, -0.003, 500, 0.4), law(1, 1.5, -0.003, 500, 0.7),
      law(1, 1, 0, 0, 0.4, true),  law(1.5, 1.5, 0, 0, 1.0),        law(1, 1, 0, 500, 0.4, true),
      law(1, 1, 0, 0, 0.4)};
  return l;
}

PathScale scale_of(const oracles::Law& l) {
  return path_scale(l, 1e-5 * 2);
}

}  // namespace

TEST(VerifyTrace, LoadErrorsNameFileLineAndRule) {
  expect_refusal([] { load_trace(write_tmp("nofn.csv", "t,delta,delta_dot\n0,0,0\n")); },
                 "nofn.csv:1: missing required column 'f_n'");
  expect_refusal(
      [] {
        load_trace(
            write_tmp("tdec.csv", "t,delta,delta_dot,f_n\n0,0,0,0\n2,1e-6,0,0\n1,1e-6,0,0\n"));
      },
      "tdec.csv:4: column 't': must not decrease");
  expect_refusal(
      [] { load_trace(write_tmp("nan.csv", "t,delta,delta_dot,f_n\n0,0,0,0\n1,x,0,0\n")); },
      "nan.csv:3: column 'delta'");
  const auto tr = load_trace(write_tmp(
      "extra.csv", "t,delta,delta_dot,f_n,f_hys,delta_p,step\n0,1e-6,0,0.5,0.5,1e-7,3\n"));
  EXPECT_EQ(tr.rows(), 1u);
  EXPECT_EQ(tr.f_hys.size(), 1u);
  EXPECT_EQ(tr.delta_p[0], 1e-7);
}

TEST(VerifyTrace, OracleTracePassesAndAPerturbedRowIsFoundAtItsLine) {
  for (const auto& l : laws()) {
    const auto p = standard_path(scale_of(l));
    auto tr = oracle_trace(l, p);
    const auto ok = judge_trace(l, tr, {});
    EXPECT_TRUE(ok.pass);
    EXPECT_LE(ok.max_rel, 1e-15);
    EXPECT_EQ(ok.rows, p.steps.size());
    const std::size_t k = 437;  // on the last unload, from 1.5 delta_c to separation
    tr.f_n[k] += 1e-4 * ok.force_scale;
    const auto bad = judge_trace(l, tr, {});
    EXPECT_FALSE(bad.pass);
    ASSERT_TRUE(bad.first_bad.has_value());
    EXPECT_EQ(bad.first_bad->row, k);
    EXPECT_EQ(bad.first_bad->line, static_cast<int>(k) + 2);
    EXPECT_EQ(bad.bad_rows, 1u);
    EXPECT_NEAR(bad.max_rel, 1e-4, 1e-12);
    EXPECT_TRUE(bad.causes.empty()) << "a single spike is no catalogued fault";
  }
}

// The default tolerance, justified: printing with 9 significant digits moves the judged error
// to <= 1e-7 F (10x below the default 1e-6) ...
TEST(VerifyTrace, DefaultToleranceAcceptsNineDigitTraces) {
  double worst = 0;
  for (const auto& l : laws()) {
    const auto p = standard_path(scale_of(l));
    auto tr = oracle_trace(l, p);
    for (std::size_t i = 0; i < tr.rows(); ++i) {
      tr.delta[i] = round_sig(tr.delta[i], 9);
      tr.delta_dot[i] = round_sig(tr.delta_dot[i], 9);
      tr.f_n[i] = round_sig(tr.f_n[i], 9);
    }
    const auto v = judge_trace(l, tr, {});
    EXPECT_TRUE(v.pass) << v.max_rel;
    worst = std::max(worst, v.max_rel);
  }
  std::printf("9-digit traces: max |err| = %.3g F\n", worst);
  EXPECT_LT(worst, 1e-7);
}

// ... and every catalogued fault that changes the law at all moves the force by >= 1e-4 F on
// the standard path (100x above the default), and is rejected there. The smallest is
// no-history-reset with adhesion: at the first touch of the new contact the adhesive update
// itself moves the stale k2 line to the current point, so only that one step is wrong.
TEST(VerifyTrace, EveryApplicableFaultIsFarAboveTheDefaultTolerance) {
  double smallest = INFINITY;
  std::string which;
  std::size_t applicable = 0;
  std::set<std::string> shown;
  for (const auto& l : laws()) {
    const auto p = standard_path(scale_of(l));
    const auto ref = judge_trace(l, oracle_trace(l, p), {});
    for (const auto& f : fault_catalogue()) {
      const auto tr = fault_trace(l, p, bit(f.id));
      const auto v = judge_trace(l, tr, {}, /*recognise_cause=*/false);
      if (v.max_abs <= 1e-12 * ref.force_scale) continue;  // the fault does not apply to this law
      ++applicable;
      shown.insert(f.name);
      EXPECT_FALSE(v.pass) << f.name;
      if (v.max_rel < smallest) {
        smallest = v.max_rel;
        which = f.name;
      }
    }
  }
  std::printf("%zu fault/law pairs apply; smallest effect %.3g F (%s)\n", applicable, smallest,
              which.c_str());
  EXPECT_GE(applicable, 70u);
  EXPECT_GE(smallest, 1e-4);
  EXPECT_EQ(shown.size(), fault_count) << "a fault that no test law exercises";
}

TEST(VerifyTrace, RecogniserNamesTheFaultThatMadeTheTrace) {
  // Traces from verify's own variants: checks the ranking and tie handling (the independent
  // check of the recogniser is the mutant plug-ins, test_mutants.cpp).
  const auto l = laws()[1];  // n = 1.5 with f0 and kadh: most faults apply
  const auto p = standard_path(scale_of(l));
  for (Fault f : {Fault::adhesive_no_update, Fault::adhesive_update_linear, Fault::damping_k2,
                  Fault::f0_sign, Fault::no_history_reset, Fault::kadh_as_ratio}) {
    const auto v = judge_trace(l, fault_trace(l, p, bit(f)), {});
    ASSERT_FALSE(v.causes.empty()) << fault_info(f).name;
    EXPECT_EQ(v.causes.front().faults, bit(f)) << fault_info(f).name;
    EXPECT_TRUE(v.causes.front().explains_all());
  }
  // two faults at once: the pair is found when no single fault explains the trace
  const FaultSet two = bit(Fault::damping_sign) | bit(Fault::adhesive_no_update);
  const auto v = judge_trace(l, fault_trace(l, p, two), {});
  ASSERT_FALSE(v.causes.empty());
  EXPECT_EQ(v.causes.front().faults, two);
  EXPECT_TRUE(v.causes.front().explains_all());
}
