// Numbers in messages: x with `digits` significant digits (the stream's default float format,
// e.g. 0.001, 1e-06, 3.5e+03 for 3500 at 2 digits).
#pragma once

#include <sstream>
#include <string>

namespace demkit::ref::io {

inline std::string with_digits(double x, int digits) {
  std::ostringstream o;
  o.precision(digits);
  o << x;
  return o.str();
}

}  // namespace demkit::ref::io
