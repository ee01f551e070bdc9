// Strict numeric CSV: a header row, then rows of finite numbers. Errors name file:line.
#pragma once

#include <string>
#include <vector>

#include "input/input_error.hpp"

namespace demkit::input {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> columns;  // columns[c][row]
  std::vector<int> line;                     // source line of each row
  int column(const std::string& name) const; // -1 when absent
  std::size_t rows() const { return line.size(); }
};

// `required` columns must be present; columns outside required+optional are an error unless
// allow_extra. Every cell must parse as a finite number.
CsvTable read_csv(const std::string& path, const std::vector<std::string>& required,
                  const std::vector<std::string>& optional, bool allow_extra = false);

// The prescribed path of `demkit contact path` (columns t, delta[, delta_dot]); t must not
// decrease.
struct PathCsv {
  std::vector<double> t, delta, delta_dot;
  bool has_delta_dot = false;
};
PathCsv read_path_csv(const std::string& path);

}  // namespace demkit::input
