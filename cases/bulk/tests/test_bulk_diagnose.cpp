// cases/bulk's diagnosis (verify uniaxial --diagnose): the declared differences, the variants and
// their kit cases, and the conclusion drawn from judgements, on hand-made inputs whose answers are
// written out here. The kit runs themselves are tested by verify:bulk-diagnose.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cases/bulk/bulk_diagnose.hpp"
#include "cases/bulk/bulk_variants.hpp"
#include "input/input_error.hpp"

namespace demkit::cases::bulk {
namespace {
using nlohmann::json;

input::LawBlock law(const json& j) {
  return law_of_material(j, "test");
}

const json kSpec = {{"k1", 1000}, {"k2", 3500}, {"f0", -0.003}, {"kadh", 0},
                    {"e", 0.4},   {"mu", 0.5},  {"mu_r", 0.001}};

TEST(BulkDiagnose, DeclaredDifferencesInSpecOrderWithResolvedDefaults) {
  json run = kSpec;
  run["friction_limit"] = "total-normal";
  run["k1"] = 2000;  // kt not given: 2/7 k1 on the run's side, so kt differs as well
  const auto d = declared_differences(law(run), law(kSpec));
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].key, "k1");
  EXPECT_EQ(d[0].run, 2000.0);
  EXPECT_EQ(d[0].reference, 1000.0);
  EXPECT_EQ(d[1].key, "kt");
  EXPECT_DOUBLE_EQ(d[1].run.get<double>(), 4000.0 / 7);
  EXPECT_DOUBLE_EQ(d[1].reference.get<double>(), 2000.0 / 7);
  EXPECT_EQ(d[2].key, "friction_limit");
  EXPECT_EQ(d[2].run, "total-normal");
  EXPECT_EQ(d[2].reference, "eq13");
  // the same law written differently (defaults spelled out, kt to 12 digits) is no difference
  json same = kSpec;
  same["kt"] = 285.714285714;
  same["friction_limit"] = "eq13";
  same["limit_force"] = false;
  EXPECT_TRUE(declared_differences(law(same), law(kSpec)).empty());
}

TEST(BulkDiagnose, EachDifferenceAloneThenAllTogether) {
  json run = kSpec;
  run["friction_limit"] = "total-normal";
  run["limit_force"] = true;
  auto d = declared_differences(law(run), law(kSpec));
  d.push_back(parse_variant("kt=400", law(kSpec)));
  const auto v = variants_of(d);
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v[0].name, "friction_limit=total-normal");
  EXPECT_EQ(v[1].name, "limit_force=true");
  EXPECT_EQ(v[2].name, "kt=400");
  // all together: the declared ones (a --variant is tried alone)
  EXPECT_EQ(v[3].name, "friction_limit=total-normal + limit_force=true");
  EXPECT_EQ(v[3].switched.size(), 2u);
}

TEST(BulkDiagnose, ParseVariantTypesAndRefusals) {
  const auto ref = law(kSpec);
  EXPECT_EQ(parse_variant("kt=400", ref).run, 400.0);
  EXPECT_EQ(parse_variant("limit_force=true", ref).run, true);
  EXPECT_EQ(parse_variant("friction_limit=total-normal", ref).run, "total-normal");
  EXPECT_EQ(parse_variant("mu=0.3", ref).source, "--variant");
  for (const char* bad : {"kt", "=1", "kt=", "n=1.5", "kt=abc", "kt=inf", "kt=-1", "k2=10",
                          "limit_force=yes", "friction_limit=coulomb", "mu=0.5"})
    EXPECT_THROW(parse_variant(bad, ref), input::InputError) << bad;
}

TEST(BulkDiagnose, VariantCaseSwitchesOnlyItsKeys) {
  const json base = {{"case", "uniaxial/reduced"},
                     {"kind", "uniaxial"},
                     {"material", kSpec},
                     {"particles", 300},
                     {"seeds", {1, 2, 3}},
                     {"sigma1", {16000, 36000}},
                     {"dt_factor", 0.2}};
  json material = kSpec;
  material["kt"] = 2000.0 / 7;  // the reference's resolved material
  Difference k1{"k1", 2000.0, 1000.0, "run.json"};
  const json c = variant_case(base, material, {"k1=2000", {k1}}, "k1=2000/case", {13, 14}, {16000});
  EXPECT_EQ(c["case"], "k1=2000/case");
  EXPECT_EQ(c["material"]["k1"], 2000.0);
  EXPECT_DOUBLE_EQ(c["material"]["kt"].get<double>(), 2000.0 / 7);  // not 2/7 of the new k1
  EXPECT_EQ(c["material"]["f0"], -0.003);
  EXPECT_EQ(c["seeds"], json({13, 14}));
  EXPECT_EQ(c["sigma1"], json({16000.0}));
  EXPECT_EQ(c["vtk"], false);
  EXPECT_EQ(c["particles"], 300);
  EXPECT_EQ(c["dt_factor"], 0.2);
}

TEST(BulkDiagnose, ContactVerdictCausesAsLawVariants) {
  json run = kSpec;
  run["kadh"] = 0.1;
  const auto r = law(run), ref = law(kSpec);
  // a cause of two faults that parameters stand for, and one that none does
  const json v = {{"verdict", "fail"}, {"cause", "k2-as-ratio+kadh-as-ratio+no-history-reset"}};
  const auto cv = contact_variants(v, "V.json", r, ref);
  ASSERT_EQ(cv.differences.size(), 2u);
  EXPECT_EQ(cv.differences[0].key, "k2");
  EXPECT_EQ(cv.differences[0].run, 1000.0 * 3500);  // the code multiplied k2 by k1
  EXPECT_EQ(cv.differences[1].key, "kadh");
  EXPECT_EQ(cv.differences[1].run, 1000.0 * 0.1);
  ASSERT_EQ(cv.notes.size(), 1u);
  EXPECT_NE(cv.notes[0].find("no-history-reset: no law variant reproduces it"), std::string::npos);
  // a tangential failure of the random paths: the other friction limit
  const json t = {{"verdict", "fail"},
                  {"cause", nullptr},
                  {"counterexample", {{"mismatch", {{"force", "f_t"}}}}}};
  const auto ct = contact_variants(t, "T.json", ref, ref);
  ASSERT_EQ(ct.differences.size(), 1u);
  EXPECT_EQ(ct.differences[0].key, "friction_limit");
  EXPECT_EQ(ct.differences[0].run, "total-normal");
  // limit-force-default-on where the reference already clamps: a note, no variant
  json clamp = kSpec;
  clamp["limit_force"] = true;
  const auto cl = contact_variants({{"verdict", "fail"}, {"cause", "limit-force-default-on"}},
                                   "L.json", law(clamp), law(clamp));
  EXPECT_TRUE(cl.differences.empty());
  ASSERT_EQ(cl.notes.size(), 1u);
  EXPECT_NE(cl.notes[0].find("the reference's already"), std::string::npos);
  // a pass gives nothing; a file that is no verdict is refused
  EXPECT_TRUE(contact_variants({{"verdict", "pass"}, {"cause", nullptr}}, "P.json", r, ref)
                  .differences.empty());
  EXPECT_THROW(contact_variants({{"verdict", "agree"}}, "X.json", r, ref), input::InputError);
  EXPECT_THROW(contact_variants(json::array(), "X.json", r, ref), input::InputError);
}

Judgement judgement(const std::vector<std::pair<std::string, std::string>>& verdicts) {
  Judgement j;
  for (const auto& [q, v] : verdicts) {
    Judgement::Row r;
    r.quantity = q;
    r.sigma1 = 16000;
    r.c.verdict = v;
    j.rows.push_back(r);
  }
  j.protocol.push_back({"consolidation_speed", 5e-3, 5e-3, 0, true});
  bool dev = false, und = false;
  for (const auto& [q, v] : verdicts) {
    dev = dev || v == "deviate";
    und = und || v == "undecided";
  }
  j.verdict = dev ? "deviate" : und ? "undecided" : "agree";
  return j;
}

TEST(BulkDiagnose, ConclusionNamesTheVariantThatRemovesMost) {
  const Judgement ref =
      judgement({{"sigma_u", "deviate"}, {"porosity_c", "deviate"}, {"Z_peak", "agree"}});
  Diagnosis d;
  d.differences = {{"kt", 400.0, 285.7, "run.json"}, {"mu", 0.3, 0.5, "run.json"}};
  d.deviating = deviating(ref);
  ASSERT_EQ(d.deviating, (std::vector<std::string>{"sigma_u@16kPa", "porosity_c@16kPa"}));
  auto run = [](const std::string& name, std::size_t keys, const Judgement& j) {
    KitRun k;
    k.variant.name = name;
    k.variant.switched.resize(keys);
    k.ran = true;
    k.j = j;
    return k;
  };
  d.runs.push_back(
      run("kt=400", 1,
          judgement({{"sigma_u", "deviate"}, {"porosity_c", "agree"}, {"Z_peak", "agree"}})));
  d.runs.push_back(
      run("mu=0.3", 1,
          judgement({{"sigma_u", "agree"}, {"porosity_c", "undecided"}, {"Z_peak", "deviate"}})));
  KitRun failed;
  failed.variant.name = "kt=400 + mu=0.3";
  failed.error = "seed 1 path: fill not settled";
  d.runs.push_back(failed);
  conclude(d);
  // each removes one; kt=400 introduces no new deviation, mu=0.3 makes Z deviate
  EXPECT_EQ(d.best, 0);
  EXPECT_EQ(d.runs[0].removed, (std::vector<std::string>{"porosity_c@16kPa"}));
  EXPECT_EQ(d.runs[1].removed, (std::vector<std::string>{"sigma_u@16kPa"}));
  EXPECT_EQ(d.runs[1].introduced, (std::vector<std::string>{"Z_peak@16kPa"}));
  EXPECT_EQ(d.conclusion,
            "the deviation of porosity_c@16kPa is removed by kt=400; sigma_u@16kPa still deviates");
  // when no run agrees where the reference deviated
  d.runs.resize(1);
  d.runs[0].j = ref;
  conclude(d);
  EXPECT_EQ(d.best, -1);
  EXPECT_EQ(d.conclusion.rfind("no declared variant removes it", 0), 0u) << d.conclusion;
  // no declared difference at all
  d.differences.clear();
  d.runs.clear();
  conclude(d);
  EXPECT_EQ(d.conclusion.rfind("no declared variant: ", 0), 0u) << d.conclusion;
  // text: the reference row and each variant, one column per quantity
  d.differences = {{"kt", 400.0, 285.7, "run.json"}};
  d.runs = {run("kt=400", 1,
                judgement({{"sigma_u", "agree"}, {"porosity_c", "agree"}, {"Z_peak", "agree"}}))};
  d.seeds = {1, 2};
  d.sigma1 = {16000};
  conclude(d);
  const std::string t = diagnosis_text(d, ref);
  EXPECT_NE(t.find("declared difference: kt: the run 400, the reference 285.7"), std::string::npos)
      << t;
  EXPECT_NE(t.find("conclusion: the deviation of sigma_u@16kPa, porosity_c@16kPa is removed by "
                   "kt=400 (the run agrees with the kit in that variant)"),
            std::string::npos)
      << t;
  EXPECT_EQ(diagnosis_json(d)["removed_by"], "kt=400");
}

}  // namespace
}  // namespace demkit::cases::bulk
