// A force trace of another implementation: one row per step, columns t, delta, delta_dot, f_n
// (delta_dot > 0 approaching, f_n > 0 repulsive), optionally f_hys and delta_p; other extra
// columns are allowed and ignored. Read with input::read_csv (errors name file:line).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace demkit::verify {

struct Trace {
  std::string source;  // file name, for messages
  std::vector<double> t, delta, delta_dot, f_n;
  std::vector<double> f_hys, delta_p;  // empty when the trace has no such column
  std::vector<int> line;               // source line of each row
  std::size_t rows() const { return t.size(); }
};

Trace load_trace(const std::string& path);

}  // namespace demkit::verify
