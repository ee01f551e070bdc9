// Numbers in the bulk judge's text (the verdict table, the diagnosis): `digits` significant
// digits, printf's %g.
#pragma once

#include <cstdio>
#include <string>

namespace demkit::cases::bulk {

inline std::string g(double x, int digits = 4) {
  char b[40];
  std::snprintf(b, sizeof b, "%.*g", digits, x);
  return b;
}

}  // namespace demkit::cases::bulk
