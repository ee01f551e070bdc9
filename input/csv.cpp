#include "input/csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace demkit::input {
namespace {
std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}
}  // namespace

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

CsvTable read_csv(const std::string& path, const std::vector<std::string>& required,
                  const std::vector<std::string>& optional, bool allow_extra) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  CsvTable t;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (!trim(line).empty()) break;
  }
  if (trim(line).empty()) throw InputError(path + ": empty file (expected a header row)");
  t.header = split(line);
  for (const auto& h : t.header) {
    bool known = allow_extra;
    for (const auto& r : required) known = known || r == h;
    for (const auto& o : optional) known = known || o == h;
    if (!known) throw InputError(path + ":" + std::to_string(lineno) + ": unknown column '" + h + "'");
    int count = 0;
    for (const auto& h2 : t.header) count += h2 == h;
    if (count > 1) throw InputError(path + ":" + std::to_string(lineno) + ": duplicate column '" + h + "'");
  }
  for (const auto& r : required)
    if (t.column(r) < 0)
      throw InputError(path + ":" + std::to_string(lineno) + ": missing required column '" + r + "'");
  t.columns.assign(t.header.size(), {});
  while (std::getline(in, line)) {
    ++lineno;
    if (trim(line).empty()) continue;
    const auto cells = split(line);
    if (cells.size() != t.header.size())
      throw InputError(path + ":" + std::to_string(lineno) + ": expected " +
                       std::to_string(t.header.size()) + " fields, got " + std::to_string(cells.size()));
    for (std::size_t c = 0; c < cells.size(); ++c) {
      double x = 0;
      const auto& s = cells[c];
      const auto res = std::from_chars(s.data(), s.data() + s.size(), x);
      if (s.empty() || res.ec != std::errc() || res.ptr != s.data() + s.size() || !std::isfinite(x))
        throw InputError(path + ":" + std::to_string(lineno) + ": column '" + t.header[c] +
                         "': not a finite number: '" + s + "'");
      t.columns[c].push_back(x);
    }
    t.line.push_back(lineno);
  }
  if (t.rows() == 0) throw InputError(path + ": no data rows");
  return t;
}

PathCsv read_path_csv(const std::string& path) {
  const auto t = read_csv(path, {"t", "delta"}, {"delta_dot"});
  PathCsv p;
  p.t = t.columns[t.column("t")];
  p.delta = t.columns[t.column("delta")];
  if (t.column("delta_dot") >= 0) {
    p.delta_dot = t.columns[t.column("delta_dot")];
    p.has_delta_dot = true;
  } else {
    p.delta_dot.assign(p.t.size(), 0.0);
  }
  for (std::size_t i = 1; i < p.t.size(); ++i)
    if (p.t[i] < p.t[i - 1])
      throw InputError(path + ":" + std::to_string(t.line[i]) + ": column 't': must not decrease");
  return p;
}

}  // namespace demkit::input
