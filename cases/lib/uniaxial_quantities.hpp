// The quantities of a uniaxial case's result that its golden holds, and their names (shared by
// the run's assembly, uniaxial_run.cpp, and the golden writer, uniaxial_golden.cpp).
#pragma once

#include <cstddef>
#include <cstdio>
#include <cstring>
#include <string>

namespace demkit::cases {

// "16kPa": a level's name in the quantities and the output folders.
inline std::string kpa_name(double sigma) {
  char b[32];
  std::snprintf(b, sizeof b, "%gkPa", sigma / 1000);
  return b;
}

// The quantities a golden holds (regression values with the seeds' scatter).
inline const char* const kGoldenFields[] = {"sigma_u", "strain_at_peak", "porosity_c", "Z_peak"};

// One seed: strain_at_peak is neither in the golden nor among the checked quantities (see the
// golden's "one_seed" note); the run and the golden writer both ask here.
inline bool golden_holds(const char* field, std::size_t seeds) {
  return seeds > 1 || std::strcmp(field, "strain_at_peak") != 0;
}

}  // namespace demkit::cases
