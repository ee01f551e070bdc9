// Strict input: every bad block or CSV names its field (or file:line) and the rule.
#include <gtest/gtest.h>

#include <fstream>

#include "input/csv.hpp"
#include "input/law_block.hpp"

using namespace demkit::input;
using nlohmann::json;

namespace {
json good() {
  return json{{"k1", 1000}, {"k2", 3500}, {"f0", -0.003},
              {"kadh", 0},  {"e", 0.4},   {"mass_star", 2.618e-6}};
}
std::string error_of(const json& j) {
  try {
    ObjectReader r(j, "P.json");
    read_two_body(r);
    r.finish();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
std::string write(const std::string& name, const std::string& text) {
  const std::string p = std::string(DEMKIT_TMP) + "/" + name;
  std::ofstream(p) << text;
  return p;
}
}  // namespace

TEST(LawBlock, DefaultsFromSpec) {
  ObjectReader r(good(), "P.json");
  const auto t = read_two_body(r);
  r.finish();
  EXPECT_EQ(t.law.n, 1.0);
  EXPECT_EQ(t.law.chi, 1.0);
  EXPECT_DOUBLE_EQ(t.law.kt, 2.0 / 7.0 * 1000);
  EXPECT_EQ(t.law.friction_limit, "eq13");
  EXPECT_FALSE(t.law.limit_force);
  EXPECT_EQ(t.mass_star, 2.618e-6);
}

TEST(LawBlock, ChiDefaultsToN) {
  auto j = good();
  j["n"] = 1.5;
  ObjectReader r(j, "P.json");
  EXPECT_EQ(read_law(r).chi, 1.5);
}

TEST(LawBlock, MassFromTwoBodies) {
  auto j = good();
  j.erase("mass_star");
  j["m1"] = 2.0;
  j["m2"] = 2.0;
  ObjectReader r(j, "P.json");
  EXPECT_DOUBLE_EQ(read_two_body(r).mass_star, 1.0);
}

TEST(LawBlock, RejectsEachRule) {
  struct Bad {
    const char* key;
    json value;
    const char* expect;
  };
  const Bad cases[] = {
      {"k2", 500, "P.json.k2: must be >= k1"},
      {"k1", -1, "P.json.k1: must be > 0"},
      {"e", 0.0, "P.json.e: must be in (0, 1]"},
      {"e", 1.5, "P.json.e: must be in (0, 1]"},
      {"n", 0, "P.json.n: must be in (0, 10]"},
      {"n", 11, "P.json.n: must be in (0, 10]"},
      {"chi", 0, "P.json.chi: must be in (0, 10]"},
      {"f0", 0.001, "P.json.f0: must be <= 0"},
      {"kadh", -5, "P.json.kadh: must be >= 0"},
      {"kt", -5, "P.json.kt: must be >= 0"},
      {"mass_star", 0, "P.json.mass_star: must be > 0"},
      {"k1", "1000", "P.json.k1: must be a number"},
      {"limit_force", 1, "P.json.limit_force: must be true or false"},
      {"friction_limit", "coulomb",
       "P.json.friction_limit: must be \"eq13\", \"total-normal\" or \"positive-normal\""},
      {"k_1", 5, "P.json.k_1: unknown key"},
  };
  for (const auto& b : cases) {
    auto j = good();
    j[b.key] = b.value;
    const auto msg = error_of(j);
    EXPECT_NE(msg.find(b.expect), std::string::npos) << b.key << " -> '" << msg << "'";
  }
  auto j = good();
  j.erase("k2");
  EXPECT_NE(error_of(j).find("P.json.k2: missing"), std::string::npos);
  j = good();
  j.erase("mass_star");
  EXPECT_NE(error_of(j).find("P.json.mass_star: missing"), std::string::npos);
}

TEST(JsonFile, MalformedNamesTheFile) {
  const auto p = write("bad.json", "{\"k1\": 1000,, }");
  try {
    load_json_file(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json:1:13: malformed JSON"), std::string::npos)
        << e.what();
  }
}

TEST(Csv, PathWithAndWithoutRate) {
  auto p = read_path_csv(write("p1.csv", "t,delta\n0,0\n1,1e-6\n"));
  EXPECT_FALSE(p.has_delta_dot);
  EXPECT_EQ(p.delta[1], 1e-6);
  p = read_path_csv(write("p2.csv", "t,delta,delta_dot\n0,0,0.1\n"));
  EXPECT_TRUE(p.has_delta_dot);
  EXPECT_EQ(p.delta_dot[0], 0.1);
}

TEST(Csv, ErrorsNameFileAndLine) {
  auto expect = [](const std::string& text, const std::string& what) {
    try {
      read_path_csv(write("e.csv", text));
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  expect("t,delta\n0,0\n1,abc\n", "e.csv:3: column 'delta': not a finite number: 'abc'");
  expect("t,delta\n0,0\n1\n", "e.csv:3: expected 2 fields, got 1");
  expect("t,overlap\n0,0\n", "e.csv:1: unknown column 'overlap'");
  expect("t\n0\n", "e.csv:1: missing required column 'delta'");
  expect("t,delta\n1,0\n0,0\n", "e.csv:3: column 't': must not decrease");
  expect("t,delta\n0,nan\n", "e.csv:2: column 'delta': not a finite number");
  expect("", "empty file");
  expect("t,delta\n", "no data rows");
}

// nlohmann's DOM parser keeps the last of repeated keys and reports a number beyond the double
// range as out_of_range (not parse_error): both are bad input with a position or a key path.
TEST(JsonFile, RepeatedKeysOverflowAndDepthAreBadInput) {
  const auto error = [](const std::string& text) {
    try {
      parse_json(text, "x.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(error(R"({"k1": 1, "k1": 2})"),
            "x.json: k1: duplicate key (a JSON object must not repeat a key)");
  EXPECT_EQ(error(R"({"a": [{"b": 1}, {"c": {"d": 1, "d": 1}}]})"),
            "x.json: a[1].c.d: duplicate key (a JSON object must not repeat a key)");
  EXPECT_EQ(error("{\n  \"k1\": 1e999}"),
            "x.json:2:13: malformed JSON: number outside the range of a double: '1e999'");
  EXPECT_EQ(error("[-1e400]"),
            "x.json:1:7: malformed JSON: number outside the range of a double: '-1e400'");
  EXPECT_NE(error(std::string(65, '[') + std::string(65, ']')).find("nested deeper than 64 levels"),
            std::string::npos);
  EXPECT_EQ(error(std::string(64, '[') + std::string(64, ']')), "accepted");
  EXPECT_EQ(error(R"({"a": {"k": 1}, "b": {"k": 1}})"), "accepted");  // same key, other objects
  EXPECT_NE(error("{\"k1\": 1} x").find("x.json:1:11: malformed JSON"), std::string::npos)
      << error("{\"k1\": 1} x");
  EXPECT_DOUBLE_EQ(parse_json("1e308", "x").get<double>(), 1e308);
}

TEST(Csv, PrintedPrecisionAndRange) {
  const auto t = read_csv(write("q.csv", "a,b,c\n1.5,0.100,1e-7\n2.25e-3,0.200,1.2345e-6\n"),
                          {"a", "b", "c"}, {});
  EXPECT_EQ(t.precision[0].digits, 3);
  EXPECT_FALSE(t.precision[0].fixed);
  EXPECT_TRUE(t.precision[1].fixed);
  EXPECT_DOUBLE_EQ(t.half_unit[1][0], 5e-4);           // fixed: the last decimal
  EXPECT_DOUBLE_EQ(t.half_unit[2][0], 0.5e-7 * 1e-4);  // %g with 5 digits: 1.0000e-7
  EXPECT_DOUBLE_EQ(t.half_unit[0][1], 0.5e-3 * 1e-2);  // 3 digits: 2.25e-3
  // a column of bare zeros is exact (a force out of contact), one of "0.000" good to 5e-4
  const auto z = read_csv(write("z.csv", "a,b\n0,0.000\n-0,0.000\n"), {"a", "b"}, {});
  EXPECT_EQ(z.half_unit[0], std::vector<double>({0.0, 0.0}));
  EXPECT_DOUBLE_EQ(z.half_unit[1][1], 5e-4);
  try {
    read_path_csv(write("o.csv", "t,delta\n0,1e999\n"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find(
            "o.csv:2: column 'delta': not a finite number: outside the double range: '1e999'"),
        std::string::npos)
        << e.what();
  }
}
