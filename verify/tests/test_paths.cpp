// The random paths reach every branch and every transition of SPEC §1 often; path files round
// trip; the shrinker finds the known minimum of a synthetic failure.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <random>
#include <string>
#include <utility>

#include "input/input_error.hpp"
#include "verify/drive_path.hpp"
#include "verify/model.hpp"
#include "verify/shrink.hpp"
#include "verify/tests/test_support.hpp"

using namespace demkit;
using namespace demkit::verify;
using namespace demkit::verify::test;
using oracles::Branch;

namespace {

oracles::Law law1() {
  return eskal_adhesive(0.4);
}

}  // namespace

TEST(VerifyPaths, RandomPathsCoverEveryBranchAndTransition) {
  const auto l = law1();
  const auto sc = path_scale(l, std::nullopt);
  EXPECT_NEAR(sc.delta_c, 10 * 0.003 / 1000, 1e-18);  // (10 |f0| / k1)^(1/n)
  EXPECT_NEAR(sc.dt, 0.05 / std::sqrt(1000 / 2.618e-6), 1e-18);
  std::mt19937_64 g(1);
  std::map<std::pair<Branch, Branch>, int> seen;
  int fresh_contacts = 0, ramps = 0, exact_zero = 0;
  for (int i = 0; i < 2000; ++i) {
    const auto p = random_path(g, sc, 0.3);
    ramps += p.ramp_steps > 0;
    LawModel m(l);
    Branch prev = Branch::free;
    bool touched = false;
    for (const auto& s : p.steps) {
      const auto r = m.step(s.delta, s.delta_dot);
      ++seen[{prev, r.branch}];
      if (prev == Branch::free && r.branch == Branch::load && touched) ++fresh_contacts;
      touched = touched || r.branch != Branch::free;
      exact_zero += s.delta == 0.0;
      prev = r.branch;
    }
  }
  for (Branch a : {Branch::free, Branch::load, Branch::unload, Branch::adhesive})
    for (Branch b : {Branch::load, Branch::unload, Branch::adhesive, Branch::free}) {
      if (a == Branch::free && b != Branch::load && b != Branch::free)
        continue;  // first touch is virgin
      // leaving the contact straight from above delta_p needs one big step: rarer
      EXPECT_GE((seen[{a, b}]), b == Branch::free && a != Branch::free ? 10 : 50)
          << oracles::branch_name(a) << " -> " << oracles::branch_name(b);
    }
  EXPECT_GE(fresh_contacts, 100);
  EXPECT_GE(ramps, 400);
  EXPECT_GE(exact_zero, 100);
}

TEST(VerifyPaths, StandardPathHasTheDocumentedStages) {
  const PathScale sc{1e-5, 1e-7};
  const auto p = standard_path(sc);
  EXPECT_EQ(p.steps.size(), 661u);  // 1 + (105 + 20 + 40 + 95 + 125 + 160 + 60 + 55)
  EXPECT_DOUBLE_EQ(p.steps[105].delta, 1e-5);
  EXPECT_DOUBLE_EQ(p.steps[260].delta, 0.25e-5);
  EXPECT_DOUBLE_EQ(p.steps[385].delta, 1.5e-5);
  EXPECT_NEAR(p.steps[1].delta_dot, 0.01e-5 / 1e-7, 1e-9);
}

TEST(VerifyPaths, PathCsvRoundTrips) {
  std::mt19937_64 g(3);
  DrivePath p;
  do
    p = random_path(g, {3e-5, 2.5e-6}, 1.0);
  while (p.ramp_steps == 0 || p.steps.empty() || !(p.steps.back().delta > 0));
  const auto q = read_path_file(write_tmp("rt.csv", path_csv(p)));
  ASSERT_EQ(q.steps.size(), p.steps.size());
  for (std::size_t i = 0; i < p.steps.size(); ++i) {
    EXPECT_EQ(q.steps[i].delta, p.steps[i].delta);
    EXPECT_EQ(q.steps[i].delta_dot, p.steps[i].delta_dot);
  }
  EXPECT_EQ(q.ramp_steps, p.ramp_steps);
  EXPECT_EQ(q.ramp_v, p.ramp_v);
  EXPECT_NEAR(q.dt, p.dt, 1e-15 * p.dt);
}

TEST(VerifyPaths, RampRowsMustBeTrailing) {
  expect_refusal(
      [] {
        read_path_file(write_tmp("ramp.csv", "t,delta,delta_dot,v_t\n1,1e-6,0,0.1\n2,2e-6,0,0\n"));
      },
      "ramp.csv:2: column 'v_t': a tangential ramp");
  expect_refusal(
      [] {
        read_path_file(write_tmp("ramp2.csv", "t,delta,delta_dot,v_t\n1,1e-6,0,0\n2,2e-6,0,0.1\n"));
      },
      "ramp2.csv:3: column 'delta'");
}

// Synthetic failure: a step above 0.5 delta_c followed later by one in (0, 0.1 delta_c).
// The minimum is two steps; values are simplified to one decimal of delta_c.
TEST(VerifyPaths, ShrinkFindsTheMinimum) {
  const double dc = 1e-5;
  const FailCheck fails = [&](const DrivePath& p) -> std::optional<Mismatch> {
    bool high = false;
    for (std::size_t i = 0; i < p.steps.size(); ++i) {
      if (high && p.steps[i].delta > 0 && p.steps[i].delta < 0.1 * dc) {
        Mismatch m;
        m.step = i;
        return m;
      }
      high = high || p.steps[i].delta > 0.5 * dc;
    }
    return std::nullopt;
  };
  std::mt19937_64 g(11);
  int shrunk = 0;
  for (int k = 0; k < 300 && shrunk < 20; ++k) {
    const auto p = random_path(g, {dc, 1e-7}, 0.0);
    const auto m = fails(p);
    if (!m) continue;
    ++shrunk;
    const auto r = shrink(p, *m, fails, dc);
    ASSERT_EQ(r.path.steps.size(), 2u);
    EXPECT_TRUE(fails(r.path).has_value());
    EXPECT_EQ(r.path.steps[0].delta_dot, 0.0);
    EXPECT_EQ(r.path.steps[1].delta_dot, 0.0);
    const double x = r.path.steps[0].delta / dc * 10;  // one decimal of delta_c
    EXPECT_NEAR(x, std::round(x), 1e-9);
  }
  EXPECT_GE(shrunk, 10);
}
