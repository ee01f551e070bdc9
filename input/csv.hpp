// Strict numeric CSV: a header row, then rows of finite numbers. Errors name file:line.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "input/input_error.hpp"

namespace demkit::input {

// How finely a column was printed: the most significant digits of any cell, and whether it is
// fixed-point (every cell without an exponent and with the same number of decimals).
struct ColumnPrecision {
  int digits = 0;  // most significant digits printed in one cell (0 when every cell is zero)
  bool fixed = false;
};

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> columns;  // columns[c][row]
  // half a unit in the last printed place of each cell (columns[c][row] is exact to +- this):
  // fixed-point columns by the cell's decimals, others by the column's significant digits
  // (a %g printer drops trailing zeros, so "0.1" in a 4-digit column is good to 5e-5)
  std::vector<std::vector<double>> half_unit;
  std::vector<ColumnPrecision> precision;
  std::vector<int> line;                      // source line of each row
  int column(const std::string& name) const;  // -1 when absent
  std::size_t rows() const { return line.size(); }
};

// `required` columns must be present; columns outside required+optional are an error unless
// allow_extra. Every cell must parse as a finite number.
CsvTable read_csv(const std::string& path, const std::vector<std::string>& required,
                  const std::vector<std::string>& optional, bool allow_extra = false);
// The same from a stream; `where` names the source in messages.
CsvTable read_csv(std::istream& in, const std::string& where,
                  const std::vector<std::string>& required,
                  const std::vector<std::string>& optional, bool allow_extra = false);

// Half a unit in the last place of every cell of column c as if it were printed with `digits`
// significant digits (%g style; the stored half_unit of a fixed-point column is kept). A file
// printed with one %.<P>g format shows P digits only in some cells of a column whose values are
// short (e.g. a prescribed overlap of 1.23e-6 m): its readers may know P better than the column.
std::vector<double> half_units(const CsvTable& t, std::size_t c, int digits);

// The prescribed path of `demkit contact path` (columns t, delta[, delta_dot][, v_t]); t must
// not decrease. v_t is the tangential speed of the files `verify plugin` writes (a
// counterexample's trailing tangential ramp): read so that such a file can be shown, 0 without it.
struct PathCsv {
  std::vector<double> t, delta, delta_dot, v_t;
  bool has_delta_dot = false;
  bool has_v_t = false;
};
PathCsv read_path_csv(const std::string& path);
PathCsv read_path_csv(std::istream& in, const std::string& where);

}  // namespace demkit::input
