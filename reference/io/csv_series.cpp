#include "reference/io/csv_series.hpp"

#include <cstdio>
#include <stdexcept>

namespace demkit::ref::io {

CsvSeries::CsvSeries(std::string path, std::vector<std::string> columns)
    : file_(std::make_unique<AtomicFile>(std::move(path))), columns_(std::move(columns)) {
  auto& o = file_->stream();
  for (std::size_t i = 0; i < columns_.size(); ++i)
    o << (i ? "," : "") << columns_[i];
  o << "\n";
}

void CsvSeries::row(std::span<const double> values) {
  if (values.size() != columns_.size())
    throw std::invalid_argument("CsvSeries::row: " + std::to_string(values.size()) +
                                " values for " + std::to_string(columns_.size()) + " columns");
  auto& o = file_->stream();
  char buf[40];
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.17g", values[i]);
    if (i) o << ',';
    o << buf;
  }
  o << '\n';
  ++rows_;
}

void CsvSeries::finish() {
  file_->commit();
}

}  // namespace demkit::ref::io
