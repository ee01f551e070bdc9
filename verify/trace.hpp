// A force trace of another implementation: one row per step, columns t, delta, delta_dot, f_n
// (delta_dot > 0 approaching, f_n > 0 repulsive), optionally f_hys and delta_p; other extra
// columns are allowed and ignored. Read with input::read_csv (errors name file:line), which also
// records how many digits each column was printed with.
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
  // Printed precision (read from the text; empty / 0 for a trace built in memory, which is
  // exact): the most significant digits of any cell of each judged column, the trace's digits P
  // (the most of the three: a code prints its dump with one format, and prescribed overlaps or
  // rates are often short numbers), and half a unit in the P-th digit of each cell (in the last
  // decimal for a fixed-point column).
  std::vector<double> half_unit_delta, half_unit_delta_dot, half_unit_f_n;
  int digits_delta = 0, digits_delta_dot = 0, digits_f_n = 0, digits = 0;
  std::size_t rows() const { return t.size(); }
  bool printed() const { return !half_unit_f_n.empty(); }
};

Trace load_trace(const std::string& path);

}  // namespace demkit::verify
