// Shared set-up of the verify tests: the SPEC §1 laws they drive (built on the oracle tests'
// oracles/tests/test_laws.hpp), a scratch file, and the check that a call is refused with a
// message naming file, line and rule.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "demkit/oracles/law.hpp"
#include "input/input_error.hpp"
#include "oracles/tests/test_laws.hpp"

namespace demkit::verify::test {

using oracles::test::kMassStar;

// The ESKAL set with adhesion: n = 1, k1 = 1 kN/m, k2 = 3.5 kN/m, f0 = -3 mN, kadh = 500 N/m.
inline oracles::Law eskal_adhesive(double e) {
  return {
      .k1 = 1000, .k2 = 3500, .f0 = -0.003, .kadh = 500, .n = 1, .e = e, .mass_star = kMassStar};
}

// oracles::test::scaled_law with the verify tests' argument order (k2/k1 = 3.5 by default).
inline oracles::Law scaled_law(double n, double chi, double f0, double kadh, double e,
                               double k2_over_k1 = 3.5, bool limit_force = false) {
  return oracles::test::scaled_law(n, chi, k2_over_k1, f0, kadh, e, limit_force);
}

// Writes text to DEMKIT_TEST_TMP/name and returns the path.
inline std::string write_tmp(const std::string& name, const std::string& text) {
  const std::string path = std::string(DEMKIT_TEST_TMP) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// f() must throw input::InputError whose message contains `part`.
template <class F> void expect_refusal(F&& f, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "accepted; expected a refusal containing \"" << part << "\"";
  } catch (const input::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

}  // namespace demkit::verify::test
