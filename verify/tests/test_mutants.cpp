// The mutation self-test: every seeded fault of plugins/example/eepa_correct.c (independent C
// code; the faults are listed in plugins/mutants/eepa_faults.h) is caught by verify plugin with a
// counterexample of at most 10 steps, and every normal-force fault is named by the trace recogniser
// on the standard path (adhesive-update-sign, not in the recogniser's catalogue, only as a
// normal-force failure); the unmutated control and the example plug-in pass.
#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "verify/fuzz.hpp"
#include "verify/law_input.hpp"
#include "verify/tests/plugin_support.hpp"

using namespace demkit;
using namespace demkit::verify;

namespace {

enum class Params { rich, clamp_adhesive, clamp };

input::TwoBodyBlock block(Params p) {
  if (p == Params::rich) return test::rich_block();  // almost every fault shows on it
  input::TwoBodyBlock b;
  auto& l = b.law;
  l.mu = 0.5;
  l.e = 0.4;
  {
    l.n = l.chi = 1;
    l.k1 = 1000;
    l.k2 = 3500;
    l.kadh = p == Params::clamp_adhesive ? 500 : 0;
    l.limit_force = true;
  }
  l.kt = 2.0 / 7.0 * l.k1;
  b.mass_star = 2.618e-6;
  return b;
}

struct MutantCase {
  const char* id;  // plug-in id = fault name, "" for the control
  Params params;
  bool tangential;         // caught only on a tangential ramp
  bool recognised = true;  // a fault of the trace recogniser's catalogue (verify/faults.cpp)
};

// gtest prints the parameter in test names and failures: the mutant id.
void PrintTo(const MutantCase& c, std::ostream* os) {
  *os << c.id;
}

std::string lib(const std::string& id) {
  return test::catalogue_lib("mutant", id);
}

class Mutant : public ::testing::TestWithParam<MutantCase> {};

}  // namespace

TEST_P(Mutant, IsCaughtWithASmallCounterexampleAndNamed) {
  const auto& c = GetParam();
  const auto b = block(c.params);
  const LawInput in{b, to_oracle_law(b)};
  const Plugin plugin(lib(c.id), b);
  FuzzOptions opt;
  opt.paths = 500;
  const auto r = fuzz_plugin(plugin, in, opt);
  ASSERT_FALSE(r.pass()) << c.id << " not caught";
  ASSERT_TRUE(r.failing_path.has_value()) << c.id << ": only the standard path failed";
  EXPECT_LE(r.minimal->path.size(), 10u) << path_csv(r.minimal->path);
  EXPECT_EQ(r.minimal->mismatch.tangential, c.tangential);
  if (c.tangential) {
    EXPECT_TRUE(r.standard.pass);  // the standard path has no tangential ramp
  } else if (c.recognised) {
    ASSERT_FALSE(r.standard.causes.empty()) << c.id << ": cause not recognised";
    EXPECT_EQ(fault_set_name(r.standard.causes.front().faults), c.id);
    EXPECT_TRUE(r.standard.causes.front().explains_all());
  }
}

INSTANTIATE_TEST_SUITE_P(
    Catalogue, Mutant,
    ::testing::Values(MutantCase{"adhesive-no-update", Params::rich, false},
                      MutantCase{"adhesive-update-linear", Params::rich, false},
                      MutantCase{"virgin-update-linear", Params::rich, false},
                      MutantCase{"damping-sign", Params::rich, false},
                      MutantCase{"damping-k2", Params::rich, false},
                      MutantCase{"damping-body-mass", Params::rich, false},
                      MutantCase{"no-history-reset", Params::rich, false},
                      MutantCase{"f0-sign", Params::rich, false},
                      MutantCase{"kadh-as-ratio", Params::rich, false},
                      MutantCase{"chi-ignored", Params::rich, false},
                      MutantCase{"limit-force-ignores-kadh", Params::clamp_adhesive, false},
                      MutantCase{"limit-force-missing", Params::clamp, false},
                      MutantCase{"unload-on-k1", Params::rich, false},
                      MutantCase{"k2-as-ratio", Params::rich, false},
                      MutantCase{"damping-missing", Params::rich, false},
                      MutantCase{"friction-total-normal", Params::rich, true},
                      MutantCase{"dashpot-while-sliding", Params::rich, true},
                      // a normal-force fault that a ramp shows first: must be named as f_n
                      MutantCase{"adhesive-update-sign", Params::rich, false, false}),
    [](const ::testing::TestParamInfo<MutantCase>& i) {
      std::string n = i.param.id;
      for (auto& ch : n)
        ch = ch == '-' ? '_' : ch;
      return n;
    });

TEST(MutantControl, UnmutatedSourceAndExamplePass) {
  for (Params p : {Params::rich, Params::clamp_adhesive, Params::clamp}) {
    const auto b = block(p);
    const LawInput in{b, to_oracle_law(b)};
    FuzzOptions opt;
    opt.paths = 2000;
    for (const std::string& path :
         {lib("control"), std::string(DEMKIT_PLUGIN_DIR) + "/libdemkit_plugin_eepa_correct.so"}) {
      const Plugin plugin(path, b);
      const auto r = fuzz_plugin(plugin, in, opt);
      EXPECT_TRUE(r.pass()) << path;
      EXPECT_EQ(r.paths_run, 2000u);
      EXPECT_GT(r.ramps_run, 400u);
    }
  }
}
