// check_path's tolerance and the force it names: f_n is compared on every step, ramp steps
// included, so a wrong delta_p update shows as a normal-force failure; the tolerance scales
// (ForceLevel, verify/tolerance.hpp) are the path's force levels, never 0 where the terms are not.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "verify/fuzz.hpp"
#include "verify/law_input.hpp"
#include "verify/plugin_check.hpp"
#include "verify/tests/plugin_support.hpp"

using namespace demkit;
using namespace demkit::verify;

namespace {

using test::catalogue_lib;
using test::rich_block;

// virgin loading to delta_c, unloading to 0.25 delta_c (ending on the adhesive branch), then a
// 5-step tangential ramp held there.
DrivePath adhesive_then_ramp(const PathScale& sc) {
  DrivePath p;
  p.dt = sc.dt;
  for (int i = 1; i <= 5; ++i)
    p.steps.push_back({0.2 * i * sc.delta_c, 0.2 * sc.delta_c / sc.dt});
  for (int i = 1; i <= 5; ++i)
    p.steps.push_back({(1 - 0.15 * i) * sc.delta_c, -0.15 * sc.delta_c / sc.dt});
  p.ramp_steps = 5;
  p.ramp_v = 0.5 * sc.delta_c / (5 * sc.dt);
  return p;
}

}  // namespace

TEST(VerifyPluginCheck, SignSlipInTheAdhesiveUpdateIsNamedAsANormalForceFailure) {
  const auto b = rich_block();
  const LawInput in{b, to_oracle_law(b)};
  const auto p = adhesive_then_ramp(path_scale(in.law, std::nullopt));
  {
    LawModel m(in.law);  // the path does end on the adhesive branch
    oracles::Branch last{};
    for (const auto& s : p.steps)
      last = m.step(s.delta, s.delta_dot).branch;
    ASSERT_EQ(last, oracles::Branch::adhesive);
  }
  const Plugin good(catalogue_lib("plugin", "eepa_correct"), b);
  EXPECT_FALSE(check_path(good, in, p, Tolerance{}).has_value());
  const Plugin bad(catalogue_lib("mutant", "adhesive-update-sign"), b);
  const auto m = check_path(bad, in, p, Tolerance{});
  ASSERT_TRUE(m.has_value());
  // the adhesive force itself is right; the stored delta_p^n = delta^n - (kadh/k2) delta^chi is
  // not, which the first held step shows in f_n (before the fix: reported as f_t)
  EXPECT_FALSE(m->tangential);
  EXPECT_TRUE(m->on_ramp);
  EXPECT_EQ(m->step, p.steps.size());
  EXPECT_EQ(m->oracle.branch, oracles::Branch::adhesive);
  EXPECT_GT(std::abs(m->delta_p_plugin - m->oracle.delta_p), 1e-3 * m->oracle.delta_p);
  // f_n there: the oracle f0 - kadh delta^chi, the plug-in f0 + kadh delta^chi (on its k2 line)
  const double C = in.law.kadh * std::pow(m->delta, 1.25);
  EXPECT_NEAR(m->f_oracle, in.law.f0 - C, 1e-12 * std::abs(in.law.f0));
  EXPECT_NEAR(m->f_plugin, in.law.f0 + C, 1e-9 * std::abs(in.law.f0));
}

TEST(VerifyPluginCheck, ShrunkCounterexampleOfTheSignSlipIsANormalPath) {
  const auto b = rich_block();
  const LawInput in{b, to_oracle_law(b)};
  const Plugin bad(catalogue_lib("mutant", "adhesive-update-sign"), b);
  FuzzOptions opt;
  opt.paths = 500;
  const auto r = fuzz_plugin(bad, in, opt);
  ASSERT_TRUE(r.failing_path.has_value());
  EXPECT_FALSE(r.minimal->mismatch.tangential);
  EXPECT_LE(r.minimal->path.size(), 10u) << path_csv(r.minimal->path);
}

TEST(VerifyTolerance, ForceLevelsAreThePathsTermsNeverAZeroResult) {
  ForceLevel l(-0.003);  // |f0| counts before any contact
  EXPECT_DOUBLE_EQ(l.normal, 0.003);
  l.add_normal(0.001, -0.004, 0.005);  // f_n = f_hys + f_nd nearly cancels: the terms count
  EXPECT_DOUBLE_EQ(l.normal, 0.005);
  l.set_tangential(0.5, 0.002, 0.0);  // adhesive branch: every f_t of the oracle is 0
  EXPECT_DOUBLE_EQ(l.tangential, 0.5 * 0.005);
  l.set_tangential(0.5, 0.02, 0.0);  // kadh delta^chi above F: the limit's term counts
  EXPECT_DOUBLE_EQ(l.tangential, 0.5 * 0.02);
  l.set_tangential(0.5, 0.0, 0.1);  // a sticking dashpot force above mu F
  EXPECT_DOUBLE_EQ(l.tangential, 0.1);
  l.set_tangential(0.0, 0.0, 0.0);  // mu = 0: f_t is exactly 0, the scale falls back to F
  EXPECT_DOUBLE_EQ(l.tangential, 0.005);
  // round-off of the adhesive limit (issue 21: 7.98e-20 N against 0) passes, a fault of 1e-3 F
  // in f_t does not
  const Tolerance tol;
  l.set_tangential(0.5, 0.002, 0.0);
  EXPECT_TRUE(tol.within(7.98e-20, 0.0, l.tangential));
  EXPECT_FALSE(tol.within(1e-3 * l.normal, 0.0, l.tangential));
}
