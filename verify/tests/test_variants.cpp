// The false-alarm self-test: every correct-but-different form of the EEPA law
// (plugins/variants/eepa_variants.h, built from plugins/variants/eepa_variant.c) PASSES
// `verify plugin` on 400 random paths (30 % with a tangential ramp) and the standard path, for
// law sets with adhesion and friction. Its opposite is test_mutants.cpp (every fault FAILS).
// Before the force-level tolerance (verify/tolerance.hpp) the bracketed sum, the limit set to 0
// on the adhesive branch and the stored delta_p failed here within 9-50 paths on round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>

#include "verify/fuzz.hpp"
#include "verify/law_input.hpp"
#include "verify/report_plugin.hpp"
#include "verify/tests/plugin_support.hpp"

using namespace demkit;
using namespace demkit::verify;

namespace {

enum class Set { rich, rich_total_normal, eskal_adhesive, repeatability, clamp, rich_elastic_mu03 };

const char* set_name(Set s) {
  switch (s) {
  case Set::rich:
    return "rich";
  case Set::rich_total_normal:
    return "rich_total_normal";
  case Set::eskal_adhesive:
    return "eskal_adhesive";
  case Set::repeatability:
    return "repeatability";
  case Set::clamp:
    return "clamp";
  default:
    return "rich_e1_mu03";
  }
}

input::TwoBodyBlock block(Set s) {
  input::TwoBodyBlock b;
  auto& l = b.law;
  l.mu = 0.5;
  l.e = 0.4;
  b.mass_star = 2.618e-6;
  if (s == Set::rich || s == Set::rich_total_normal || s == Set::rich_elastic_mu03) {
    // the set: n = 1.5, chi = 1.25, f0 = -3 mN, kadh > 0, mu = 0.5
    b = test::rich_block();
    b.law.friction_limit = s == Set::rich_total_normal ? "total-normal" : "eq13";
    if (s == Set::rich_elastic_mu03) {
      b.law.e = 1;
      b.law.mu = 0.3;
      b.mass_star = 0;
    }
    return b;
  } else if (s == Set::eskal_adhesive) {  // SPEC §6 ESKAL set with kadh
    l.k1 = 1000;
    l.k2 = 3500;
    l.f0 = -0.003;
    l.kadh = 500;
  } else if (s == Set::repeatability) {  // SPEC §6: f0 = -2 mN, k2 = 100 kN/m, kadh = 0
    l.k1 = 1000;
    l.k2 = 100000;
    l.f0 = -0.002;
  } else {  // no adhesion, limit_force
    l.k1 = 1000;
    l.k2 = 3500;
    l.limit_force = true;
  }
  l.kt = 2.0 / 7.0 * l.k1;
  return b;
}

struct VariantCase {
  const char* id;
  Set set;
};

void PrintTo(const VariantCase& c, std::ostream* os) {
  *os << c.id << "/" << set_name(c.set);
}

std::string lib(const std::string& id) {
  return test::catalogue_lib("variant", id);
}

const char* const kVariants[] = {"plain",
                                 "adhesive-sum-bracketed",
                                 "limit-zero-on-adhesive",
                                 "store-delta-p",
                                 "branch-by-force",
                                 "update-via-force",
                                 "pow-via-exp",
                                 "spring-as-displacement",
                                 "damping-form",
                                 "limit-per-branch",
                                 "sum-order",
                                 "normal-only"};
const Set kSets[] = {Set::rich,  Set::rich_total_normal, Set::eskal_adhesive, Set::repeatability,
                     Set::clamp, Set::rich_elastic_mu03};

std::vector<VariantCase> cases() {
  std::vector<VariantCase> v;
  for (const char* id : kVariants)
    for (Set s : kSets)
      v.push_back({id, s});
  return v;
}

class Variant : public ::testing::TestWithParam<VariantCase> {};

}  // namespace

constexpr std::size_t kPaths = 400;  // the issue met the false alarm within 9-50 paths

TEST_P(Variant, PassesVerifyPlugin) {
  const auto& c = GetParam();
  const auto b = block(c.set);
  const LawInput in{b, to_oracle_law(b)};
  const Plugin plugin(lib(c.id), b);
  FuzzOptions opt;
  opt.paths = kPaths;
  const auto r = fuzz_plugin(plugin, in, opt);
  EXPECT_TRUE(r.pass()) << plugin_verdict_text(plugin, in, opt, r);
  EXPECT_EQ(r.paths_run, kPaths);
  if (std::string(c.id) == "normal-only") {  // no tangential function: its ramps are skipped
    EXPECT_EQ(r.ramps_run, 0u);
    EXPECT_GT(r.ramps_skipped, kPaths / 5);
  } else {
    EXPECT_GT(r.ramps_run, kPaths / 5);  // ~30 % carry a tangential ramp
  }
}

INSTANTIATE_TEST_SUITE_P(FalseAlarms, Variant, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<VariantCase>& i) {
                           std::string n = std::string(i.param.id) + "_" + set_name(i.param.set);
                           for (auto& ch : n)
                             ch = ch == '-' ? '_' : ch;
                           return n;
                         });
