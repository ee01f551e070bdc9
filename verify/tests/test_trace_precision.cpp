// Verdicts that survive how other codes print numbers (issue 10 item 10): the judge reads the
// printed precision of each column, widens the tolerance by what that rounding explains when it
// stays 4x below the smallest catalogued fault, and otherwise names "trace precision" and the
// --atol that judges at the trace's precision. Truths: the correct law printed with %.<P>g (its
// only error is the printing), and the catalogued faults printed the same way.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>

#include "demkit/oracles/path.hpp"
#include "verify/drive_path.hpp"
#include "verify/judge.hpp"
#include "verify/model.hpp"
#include "verify/precision.hpp"
#include "verify/report_trace.hpp"
#include "verify/tests/test_support.hpp"

using namespace demkit;
using namespace demkit::verify;
using namespace demkit::verify::test;

namespace {

oracles::Law law(double n, double chi, double f0, double kadh, double e, double k2_over_k1 = 3.5) {
  return scaled_law(n, chi, f0, kadh, e, k2_over_k1);
}

const std::vector<oracles::Law>& laws() {
  static const std::vector<oracles::Law> l = {
      law(1, 1, -0.003, 500, 0.4),   law(1.5, 1.5, -0.003, 500, 0.4),
      law(1, 1.5, -0.003, 500, 0.7), law(1.5, 1.5, 0, 0, 1.0),
      law(1, 1, 0, 0, 0.4),          law(1, 1, -0.003, 500, 0.4, 10)};
  return l;
}

// (delta, delta_dot, f_n) rows of `l` with `faults` along the standard path, as the model gives
// them (delta_dot from the path: the exact values a code would print).
struct Rows {
  std::vector<double> d, dd, f;
};
Rows rows_of(const oracles::Law& l, FaultSet faults = 0) {
  const auto p = standard_path(path_scale(l, 2e-5));
  LawModel m(l, faults);
  Rows r;
  for (const auto& s : p.steps) {
    r.d.push_back(s.delta);
    r.dd.push_back(s.delta_dot);
    r.f.push_back(m.step(s.delta, s.delta_dot).f_n);
  }
  return r;
}

// The rows printed with printf format `fmt` into a trace file, read back as a user's would be.
Trace printed(const Rows& r, const char* fmt, const std::string& name) {
  const std::string path = std::string(DEMKIT_TEST_TMP) + "/" + name;
  {
    std::ofstream out(path);
    out << "t,delta,delta_dot,f_n\n";
    char line[320], a[64], b[64], c[64], t[64];
    for (std::size_t i = 0; i < r.d.size(); ++i) {
      std::snprintf(t, sizeof t, "%.9g", 1e-6 * static_cast<double>(i));
      std::snprintf(a, sizeof a, fmt, r.d[i]);
      std::snprintf(b, sizeof b, fmt, r.dd[i]);
      std::snprintf(c, sizeof c, fmt, r.f[i]);
      std::snprintf(line, sizeof line, "%s,%s,%s,%s\n", t, a, b, c);
      out << line;
    }
  }
  return load_trace(path);
}

}  // namespace

TEST(VerifyTracePrecision, ReadsThePrintedDigitsOfEachColumn) {
  const auto r = rows_of(laws()[0]);
  const auto t6 = printed(r, "%.6g", "p6.csv");
  EXPECT_EQ(t6.digits_delta, 6);
  EXPECT_EQ(t6.digits_delta_dot, 6);
  EXPECT_EQ(t6.digits_f_n, 6);
  EXPECT_EQ(t6.digits, 6);
  for (std::size_t i = 0; i < t6.rows(); ++i) {
    // half a unit in the 6th digit: the printed value is within it of the exact one
    EXPECT_LE(std::abs(t6.delta[i] - r.d[i]), t6.half_unit_delta[i] * (1 + 1e-9)) << i;
    EXPECT_LE(std::abs(t6.f_n[i] - r.f[i]), t6.half_unit_f_n[i] * (1 + 1e-9)) << i;
    if (r.d[i] != 0) {
      EXPECT_LE(t6.half_unit_delta[i], 5e-6 * std::abs(r.d[i]) * (1 + 1e-9));
    }
  }
  const auto t17 = printed(r, "%.17g", "p17.csv");
  EXPECT_EQ(t17.digits_f_n, 17);
  // fixed-point columns: the half unit is the cell's last decimal, whatever the magnitude
  const std::string path = std::string(DEMKIT_TEST_TMP) + "/fixed.csv";
  std::ofstream(path)
      << "t,delta,delta_dot,f_n\n0,0.000001,0.100,0.5000\n1,0.000002,0.100,0.0001\n";
  const auto tf = load_trace(path);
  EXPECT_DOUBLE_EQ(tf.half_unit_delta[0], 5e-7);
  EXPECT_DOUBLE_EQ(tf.half_unit_f_n[1], 5e-5);
}

TEST(VerifyTracePrecision, SixDigitCorrectTracesPassWithTheRoundingAddedToTheTolerance) {
  for (std::size_t k = 0; k < laws().size(); ++k) {
    const auto& l = laws()[k];
    const auto v = judge_trace(l, printed(rows_of(l), "%.6g", "c6.csv"), {});
    EXPECT_TRUE(v.pass) << k << ": max error " << v.max_rel << " F, resolution "
                        << v.precision.max_rel;
    EXPECT_TRUE(v.precision.widened) << k;
    EXPECT_LE(v.precision.max_rel, kAutoWidenRel) << k;
    // the rounding really needs the widening: the default tolerance alone is below it
    EXPECT_GT(v.precision.rows_below, 0u) << k;
  }
}

TEST(VerifyTracePrecision, FourDigitCorrectTracesFailWithTracePrecisionAndPassWithTheFlag) {
  for (std::size_t k = 0; k < laws().size(); ++k) {
    const auto& l = laws()[k];
    const auto tr = printed(rows_of(l), "%.4g", "c4.csv");
    const auto v = judge_trace(l, tr, {});
    ASSERT_FALSE(v.pass) << k;
    EXPECT_FALSE(v.precision.widened) << k;
    EXPECT_TRUE(v.precision.explains) << k;
    EXPECT_TRUE(v.causes.empty()) << k;
    const std::string text = trace_verdict_text("t", "c4.csv", l, v);
    EXPECT_NE(text.find("likely cause [trace-precision]"), std::string::npos) << text;
    EXPECT_EQ(text.find("not recognised"), std::string::npos) << text;
    EXPECT_NE(text.find("pass --atol "), std::string::npos) << text;
    EXPECT_NE(text.find("the tolerance asked for is below that"), std::string::npos) << text;
    EXPECT_EQ(trace_verdict_json("c4.csv", l, v)["cause"], "trace-precision");
    // the flag it names passes
    const auto again = judge_trace(l, tr, Tolerance{1e-6, v.precision.atol_to_pass});
    EXPECT_TRUE(again.pass) << k << ": --atol " << v.precision.atol_to_pass;
  }
}

// The widening never hides a catalogued fault: every fault that applies to a law, printed with
// 6 digits, still fails, and not for "trace precision".
TEST(VerifyTracePrecision, SixDigitFaultTracesStillFail) {
  std::size_t applicable = 0;
  for (const auto& l : laws()) {
    const auto exact = rows_of(l);
    for (const auto& f : fault_catalogue()) {
      const auto r = rows_of(l, bit(f.id));
      double diff = 0, scale = 0;
      for (std::size_t i = 0; i < r.f.size(); ++i) {
        diff = std::max(diff, std::abs(r.f[i] - exact.f[i]));
        scale = std::max(scale, std::abs(exact.f[i]));
      }
      if (diff <= 1e-12 * scale) continue;  // the fault does not apply to this law
      ++applicable;
      const auto v = judge_trace(l, printed(r, "%.6g", "f6.csv"), {}, /*recognise_cause=*/false);
      EXPECT_FALSE(v.pass) << f.name;
      EXPECT_FALSE(v.precision.explains) << f.name;
    }
  }
  EXPECT_GE(applicable, 60u);
}

// A faulty trace printed with 4 digits is still recognised as its fault where the fault is far
// above the rounding (the recogniser scores at the trace's precision).
TEST(VerifyTracePrecision, FourDigitFaultTraceIsStillRecognised) {
  const auto& l = laws()[1];
  for (Fault f : {Fault::adhesive_no_update, Fault::damping_k2, Fault::f0_sign}) {
    const auto v = judge_trace(l, printed(rows_of(l, bit(f)), "%.4g", "f4.csv"), {});
    ASSERT_FALSE(v.pass);
    EXPECT_FALSE(v.precision.explains) << fault_info(f).name;
    ASSERT_FALSE(v.causes.empty()) << fault_info(f).name;
    EXPECT_EQ(v.causes.front().faults, bit(f)) << fault_info(f).name;
  }
}

TEST(VerifyTracePrecision, FullPrecisionTracesAreJudgedAsBefore) {
  const auto& l = laws()[0];
  const auto v = judge_trace(l, printed(rows_of(l), "%.17g", "c17.csv"), {});
  EXPECT_TRUE(v.pass);
  EXPECT_LT(v.precision.max_rel, 1e-12);
  EXPECT_EQ(v.precision.rows_below, 0u);
  EXPECT_DOUBLE_EQ(round_up_1(2.3e-4), 3e-4);
  EXPECT_DOUBLE_EQ(round_up_1(3e-4), 3e-4);
  EXPECT_DOUBLE_EQ(round_up_1(9.1e-6), 1e-5);
}
