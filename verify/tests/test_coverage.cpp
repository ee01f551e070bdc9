// What a verdict exercised (verify/coverage.hpp): the standard path's phases and transitions
// for an adhesive and an elastic law, holds keep their phase, a short trace is a partial PASS
// that --require-branches fails.
#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "verify/coverage.hpp"
#include "verify/judge.hpp"
#include "verify/model.hpp"
#include "verify/tests/test_support.hpp"

using namespace demkit;
using namespace demkit::verify;
using namespace demkit::verify::test;

namespace {

// The oracle's own trace along a path: what a correct code prints.
Trace oracle_trace(const oracles::Law& law, const DrivePath& p, std::size_t rows) {
  Trace tr;
  LawModel m(law);
  for (std::size_t i = 0; i < rows && i < p.steps.size(); ++i) {
    tr.t.push_back(static_cast<double>(i + 1) * p.dt);
    tr.delta.push_back(p.steps[i].delta);
    tr.delta_dot.push_back(p.steps[i].delta_dot);
    tr.f_n.push_back(m.step(p.steps[i].delta, p.steps[i].delta_dot).f_n);
    tr.line.push_back(static_cast<int>(i) + 2);
  }
  return tr;
}

using T = std::pair<Phase, Phase>;

}  // namespace

TEST(VerifyCoverage, StandardPathOfAnAdhesiveLawHasEveryPhase) {
  const auto c = standard_coverage(eskal_adhesive(0.4));
  EXPECT_EQ(c.phases(), kPhases);
  const auto t = transition_list(c);
  const std::set<T> have(t.begin(), t.end());
  // -0.05 -> 1 -> 0.8 -> 1.2 -> 0.25 -> 1.5 -> -0.1 -> 0.5 -> -0.05 (drive_path.hpp)
  for (const T& e :
       {T{Phase::virgin, Phase::unloading}, T{Phase::unloading, Phase::reloading},
        T{Phase::reloading, Phase::virgin}, T{Phase::unloading, Phase::adhesive},
        T{Phase::adhesive, Phase::reloading}, T{Phase::adhesive, Phase::separation},
        T{Phase::separation, Phase::fresh_contact}, T{Phase::fresh_contact, Phase::unloading}})
    EXPECT_TRUE(have.count(e)) << phase_name(e.first) << " -> " << phase_name(e.second);
  // counted from the path itself: every step out of contact after the first touch is a
  // separation; the rise from -0.1 to 0.5 in contact is the fresh contact
  const auto p = standard_path(path_scale(eskal_adhesive(0.4), std::nullopt));
  std::size_t separated = 0, fresh = 0, first = p.steps.size();
  for (std::size_t i = 0; i < p.steps.size(); ++i) {
    const double d = p.steps[i].delta, dc = path_scale(eskal_adhesive(0.4), {}).delta_c;
    if (d > 0 && first == p.steps.size()) first = i;
    separated += i > first && !(d > 0);
    fresh += i > first && d > 0 && i > 500 && d <= 0.5 * dc * (1 + 1e-12) &&
             p.steps[i].delta > p.steps[i - 1].delta;
  }
  EXPECT_EQ(c.steps[static_cast<std::size_t>(Phase::fresh_contact)], fresh);
  EXPECT_EQ(c.steps[static_cast<std::size_t>(Phase::separation)], separated);
}

TEST(VerifyCoverage, ElasticLawHasNoPlasticPhases) {
  // k1 = k2: delta_p stays 0, the unloading runs down the virgin curve (SPEC §1 table)
  const auto c = standard_coverage(scaled_law(1, 1, 0, 0, 1, 1.0));
  EXPECT_TRUE(c.has(Phase::virgin));
  EXPECT_TRUE(c.has(Phase::separation));
  EXPECT_TRUE(c.has(Phase::fresh_contact));
  EXPECT_FALSE(c.has(Phase::unloading));
  EXPECT_FALSE(c.has(Phase::reloading));
  EXPECT_FALSE(c.has(Phase::adhesive));
}

TEST(VerifyCoverage, HoldKeepsItsPhaseAndPathsAreSeparateContacts) {
  CoverageTracker t;
  using B = oracles::Branch;
  t.step(-1e-6, B::free);  // before the first touch: nothing
  t.step(1e-6, B::load);
  t.step(2e-6, B::load);
  t.step(2e-6, B::unload);  // a hold at the top: still virgin loading
  t.step(1e-6, B::unload);
  t.step(1e-6, B::load);  // a hold on the k2 line: still unloading
  t.step(0.0, B::free);
  t.new_contact_path();
  t.step(1e-6, B::load);  // another path's first touch, not a fresh contact
  const auto& c = t.coverage();
  EXPECT_EQ(c.steps[static_cast<std::size_t>(Phase::virgin)], 4u);
  EXPECT_EQ(c.steps[static_cast<std::size_t>(Phase::unloading)], 2u);
  EXPECT_EQ(c.steps[static_cast<std::size_t>(Phase::separation)], 1u);
  EXPECT_FALSE(c.has(Phase::fresh_contact));
  EXPECT_EQ(c.transitions.size(), 2u);  // virgin -> unloading -> separation
}

TEST(VerifyCoverage, ShortTracePassesPartlyAndRequireBranchesFailsIt) {
  const auto law = eskal_adhesive(0.4);
  const auto p = standard_path(path_scale(law, std::nullopt));
  // like the trace: a few rows, one of them in contact (-0.05 ... 0, 0.01 delta_c)
  auto v = judge_trace(law, oracle_trace(law, p, 7), Tolerance{});
  EXPECT_TRUE(v.pass);
  EXPECT_EQ(v.rows_in_contact, 1u);
  EXPECT_EQ(v.coverage.phases(), 1u);  // virgin loading only
  EXPECT_EQ(v.gap.phases.size(), kPhases - 1);
  EXPECT_TRUE(v.verdict());
  v.require_branches = true;
  EXPECT_FALSE(v.verdict());
  // the whole standard path: nothing missing
  auto full = judge_trace(law, oracle_trace(law, p, p.steps.size()), Tolerance{});
  full.require_branches = true;
  EXPECT_TRUE(full.gap.complete());
  EXPECT_TRUE(full.gap.transitions.empty());
  EXPECT_TRUE(full.verdict());
}
