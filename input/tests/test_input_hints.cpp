// Input errors that show the real problem (issue 21 item 5): a CSV header that is not one names
// what was read and why (separators, comments, quotes, a UTF-16 file); a misspelt column or key
// is named with the one it is near; a wrapped law block says so. The UTF-8 byte-order mark is
// skipped by both readers alike.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "input/csv.hpp"
#include "input/law_block.hpp"
#include "input/near_name.hpp"

using namespace demkit::input;
using nlohmann::json;

namespace {

const char* const kBom = "\xEF\xBB\xBF";

std::string csv_error(const std::string& text, bool allow_extra = true) {
  std::istringstream in(text);
  try {
    read_csv(in, "T.csv", {"t", "delta", "delta_dot", "f_n"}, {"f_hys", "delta_p"}, allow_extra);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

std::string law_error(const std::string& text) {
  try {
    const auto j = parse_json(text, "P.json");
    ObjectReader r(j, "P.json");
    read_two_body(r);
    r.finish();
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

const std::string kLaw =
    R"("k2": 3500, "f0": -0.003, "kadh": 500, "e": 0.4, "mass_star": 2.618e-6)";

}  // namespace

TEST(NearName, FormsAndSpellings) {
  EXPECT_TRUE(same_form("K1", "k1"));
  EXPECT_TRUE(same_form("deltap", "delta_p"));
  EXPECT_TRUE(same_form("Delta-P [m]", "delta_p"));
  EXPECT_TRUE(same_form("particle", "particles"));
  EXPECT_TRUE(same_form("bodys", "bodies"));
  EXPECT_FALSE(same_form("k1", "k1"));  // the name itself is no other form
  EXPECT_FALSE(same_form("delta_t", "delta_p"));
  EXPECT_TRUE(near_name("kahd", "kadh"));  // one swap, 4 characters
  EXPECT_TRUE(near_name("raduis", "radius"));
  EXPECT_FALSE(near_name("k2", "k1"));    // short names: forms only
  EXPECT_FALSE(near_name("mu", "mu_r"));  // "mur" vs "mu": another key
  EXPECT_EQ(nearest_name("deltap", {"f_hys", "delta_p"}), "delta_p");
  EXPECT_EQ(nearest_name("delta_t", {"f_hys", "delta_p"}, /*form_only=*/true), "");
  EXPECT_EQ(nearest_name("delta_t", {"f_hys", "delta_p"}), "delta_p");
}

TEST(CsvHeader, SaysWhatWasReadAndWhy) {
  const std::string rows = "0,0,0,0\n1,1e-6,0,1e-3\n";
  EXPECT_EQ(csv_error("t;delta;delta_dot;f_n\n0;0;0;0\n"),
            "T.csv:1:2: header read as 't;delta;delta_dot;f_n' (one column): separators must be "
            "',', not ';'");
  EXPECT_EQ(csv_error("t\tdelta\tdelta_dot\tf_n\n0\t0\t0\t0\n"),
            "T.csv:1:2: header read as 't\tdelta\tdelta_dot\tf_n' (one column): separators must "
            "be ',', not tabs");
  EXPECT_EQ(csv_error("# my_dem 1.2\nt,delta,delta_dot,f_n\n" + rows),
            "T.csv:1:1: header read as '# my_dem 1.2' (one column): comment lines are not allowed "
            "('#' starts the line; the first line is the header)");
  EXPECT_EQ(csv_error("t,delta,delta_dot,f_n\n0,0,0,0\n  # later\n"),
            "T.csv:3:3: comment lines are not allowed ('#' starts the line)");
  EXPECT_EQ(csv_error("\"t\",\"delta\",\"delta_dot\",\"f_n\"\n" + rows),
            "T.csv:1:1: header read as '\"t\",\"delta\",\"delta_dot\",\"f_n\"' (4 columns): quoted "
            "column names are not allowed (write t,delta, not \"t\",\"delta\")");
  EXPECT_EQ(csv_error("time,delta,delta_dot,f_n\n" + rows),
            "T.csv:1: missing required column 't': header read as 'time,delta,delta_dot,f_n' (4 "
            "columns)");
  EXPECT_EQ(csv_error("t,delta,delta_dot,f_n\n0,0,0,0\n1;1e-6;0;0\n"),
            "T.csv:3: expected 4 fields, got 1 (separators must be ',', not ';' or tabs)");
  // a UTF-16 file: refused by its byte-order mark, not by its NUL bytes
  EXPECT_EQ(csv_error(std::string("\xFF\xFEt\0,\0", 6) + "\n"),
            "T.csv:1:1: starts with a UTF-16 byte-order mark: the readers take UTF-8 only (save "
            "it as UTF-8)");
}

TEST(CsvHeader, MisspeltColumnsAreNamed) {
  const std::string rows = "0,0,0,0,0\n1,1e-6,0,1e-3,0\n";
  // extra columns are allowed, but not one named like an absent known column
  EXPECT_EQ(csv_error("t,delta,delta_dot,f_n,deltap\n" + rows),
            "T.csv:1: unknown column 'deltap' (did you mean 'delta_p'?): extra columns are "
            "ignored, but not one named like a known column");
  EXPECT_EQ(csv_error("t,delta,delta_dot,F_N\n0,0,0,0\n"),
            "T.csv:1: unknown column 'F_N' (did you mean 'f_n'?): extra columns are ignored, but "
            "not one named like a known column");
  EXPECT_EQ(csv_error("t,delta,delta_dot,f_n,f_t,delta_t\n0,0,0,0,0,0\n"), "accepted");
  EXPECT_EQ(csv_error("t,delta,delta_dot,f_n,delta_p,Delta_P\n0,0,0,0,0,0\n"), "accepted");
  // a strict reader names the columns it takes and the nearest one
  EXPECT_EQ(csv_error("t,delta,delta_dot,f_n,stress\n" + rows, false),
            "T.csv:1: unknown column 'stress' (the columns are t, delta, delta_dot, f_n and "
            "optionally f_hys, delta_p)");
  EXPECT_EQ(csv_error("t,delta,delta_dot,f_n,delta_pp\n" + rows, false),
            "T.csv:1: unknown column 'delta_pp' (did you mean 'delta_p'?)");
}

// One rule for both readers: a UTF-8 byte-order mark is skipped, and a position after it counts
// as an editor shows it (the mark is not a column).
TEST(ByteOrderMark, SkippedByCsvAndJsonAlike) {
  std::istringstream in(std::string(kBom) + "t,delta\n0,0\n1,1e-6\n");
  const auto p = read_path_csv(in, "p.csv");
  ASSERT_EQ(p.t.size(), 2u);
  EXPECT_EQ(p.delta[1], 1e-6);
  const auto j = parse_json(std::string(kBom) + R"({"k1": 1000})", "P.json");
  EXPECT_EQ(j.at("k1").get<double>(), 1000.0);
  EXPECT_EQ(
      law_error(std::string(kBom) + "{\"k1\": 1000,, }").rfind("P.json:1:13: malformed JSON", 0),
      0u);
  EXPECT_EQ(law_error(std::string("\xFF\xFE{\0}\0", 6)),
            "P.json:1:1: starts with a UTF-16 byte-order mark: the readers take UTF-8 only (save "
            "it as UTF-8)");
}

TEST(JsonKeys, UnknownBeforeMissingWithTheNearestKey) {
  EXPECT_EQ(law_error(R"({"K1": 1000, )" + kLaw + "}"),
            "P.json.K1: unknown key (did you mean 'k1'? 'k1' is required and missing)");
  EXPECT_EQ(law_error(R"({"law": {"k1": 1000, )" + kLaw + "}}"),
            "P.json.law: unknown key: the block is wrapped in 'law': give its keys at the top "
            "level of P.json, not inside 'law'");
  EXPECT_EQ(law_error(R"({"k1": 1000, "mu-r": 0.1, )" + kLaw + "}"),
            "P.json.mu-r: unknown key (did you mean 'mu_r'?)");
  EXPECT_EQ(law_error(R"({"k1": 1000, "kahd": 5, "k2": 3500, "f0": 0, "e": 1, "mass_star": 1})"),
            "P.json.kahd: unknown key (did you mean 'kadh'? 'kadh' is required and missing)");
  // a sibling object holding the missing key is not taken for a wrapper of the block
  EXPECT_EQ(law_error(R"({"k1": 1000, "k2": 3500, "f0": 0, "kadh": 0, "mass_star": 1,
                          "hm": {"G": 1e7, "e": 0.5}})"),
            "P.json.e: missing (required)");
  // a wrongly typed key near an asked-for one
  const json top = {{"particles", 10}, {"particle", 300}};
  ObjectReader r(top, "c.json");
  (void)r.find("particles");
  try {
    (void)r.object("particle");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "c.json.particle: must be a JSON object (did you mean 'particles'?)");
  }
}
