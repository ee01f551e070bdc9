// A CSV time series written row by row: header line of column names, then one line per sample,
// numbers with 17 significant digits (round-trip exact). Rows stream into an AtomicFile; the
// series appears under its name at finish() (or never, if the run fails first).
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "reference/io/atomic_file.hpp"

namespace demkit::ref::io {

class CsvSeries {
public:
  CsvSeries(std::string path, std::vector<std::string> columns);
  // Throws std::invalid_argument unless values.size() == columns().size().
  void row(std::span<const double> values);
  void finish();
  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return rows_; }

private:
  std::unique_ptr<AtomicFile> file_;
  std::vector<std::string> columns_;
  std::size_t rows_ = 0;
};

}  // namespace demkit::ref::io
