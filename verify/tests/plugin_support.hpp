// Shared set-up of the plug-in tests (test_mutants, test_variants, test_plugin_check): the
// issue-21 law set with adhesion and friction, and the path of a catalogue plug-in built by
// plugins/CMakeLists.txt.
#pragma once

#include <cmath>
#include <string>

#include "verify/law_input.hpp"

namespace demkit::verify::test {

// n = 1.5, chi = 1.25, f0 = -3 mN, kadh > 0 (k1 and kadh scaled so that delta_c ~ 10 um),
// k2/k1 = 3.5, mu = 0.5, e = 0.4, kt = 2/7 k1: almost every fault shows on it.
inline input::TwoBodyBlock rich_block() {
  input::TwoBodyBlock b;
  auto& l = b.law;
  l.n = 1.5;
  l.chi = 1.25;
  l.k1 = 1000 * std::pow(1e-5, -0.5);
  l.k2 = 3.5 * l.k1;
  l.f0 = -0.003;
  l.kadh = 500 * std::pow(1e-5, -0.25);
  l.mu = 0.5;
  l.e = 0.4;
  l.kt = 2.0 / 7.0 * l.k1;
  b.mass_star = 2.618e-6;
  return b;
}

// DEMKIT_PLUGIN_DIR/libdemkit_<kind>_<id>.so, '-' in the catalogue id as '_' in the target name
// (kind: mutant, variant or plugin).
inline std::string catalogue_lib(const std::string& kind, std::string id) {
  for (auto& c : id)
    c = c == '-' ? '_' : c;
  return std::string(DEMKIT_PLUGIN_DIR) + "/libdemkit_" + kind + "_" + id + ".so";
}

}  // namespace demkit::verify::test
