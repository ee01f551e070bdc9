#include "input/csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <istream>
#include <sstream>

namespace demkit::input {
namespace {

constexpr std::size_t kMaxLine = 1 << 20;  // bytes: a longer line is not a numeric CSV row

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
  while (std::getline(ss, cell, ','))
    out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// What a cell's text says about its precision.
struct Printed {
  int digits = 0;    // significant digits (leading zeros excluded)
  int decimals = 0;  // digits after the point
  int exponent = 0;  // the e-part, clamped to +-999
  bool has_exponent = false;
};
Printed printed(const std::string& s) {
  Printed p;
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
  bool point = false, leading = true;
  for (; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '.') {
      point = true;
    } else if (c >= '0' && c <= '9') {
      if (point) ++p.decimals;
      if (c != '0') leading = false;
      if (!leading) ++p.digits;
    } else {
      break;
    }
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    p.has_exponent = true;
    ++i;
    int sign = 1;
    if (i < s.size() && (s[i] == '-' || s[i] == '+')) sign = s[i++] == '-' ? -1 : 1;
    int e = 0;
    for (; i < s.size() && s[i] >= '0' && s[i] <= '9'; ++i)
      e = std::min(999, e * 10 + (s[i] - '0'));
    p.exponent = sign * e;
  }
  return p;
}

std::string at(const std::string& where, int line) {
  return where + ":" + std::to_string(line);
}

}  // namespace

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

CsvTable read_csv(const std::string& path, const std::vector<std::string>& required,
                  const std::vector<std::string>& optional, bool allow_extra) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path + ": is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  return read_csv(in, path, required, optional, allow_extra);
}

CsvTable read_csv(std::istream& in, const std::string& path,
                  const std::vector<std::string>& required,
                  const std::vector<std::string>& optional, bool allow_extra) {
  CsvTable t;
  std::string line;
  int lineno = 0;
  const auto next = [&] {
    if (!std::getline(in, line)) return false;
    ++lineno;
    if (line.size() > kMaxLine)
      throw InputError(at(path, lineno) + ": line longer than " + std::to_string(kMaxLine) +
                       " bytes");
    if (line.find('\0') != std::string::npos)
      throw InputError(at(path, lineno) + ": NUL byte (not a text file)");
    return true;
  };
  while (next())
    if (!trim(line).empty()) break;
  if (trim(line).empty()) throw InputError(path + ": empty file (expected a header row)");
  t.header = split(line);
  for (const auto& h : t.header) {
    if (h.empty()) throw InputError(at(path, lineno) + ": empty column name in the header");
    bool known = allow_extra;
    for (const auto& r : required)
      known = known || r == h;
    for (const auto& o : optional)
      known = known || o == h;
    if (!known) throw InputError(at(path, lineno) + ": unknown column '" + h + "'");
    int count = 0;
    for (const auto& h2 : t.header)
      count += h2 == h;
    if (count > 1) throw InputError(at(path, lineno) + ": duplicate column '" + h + "'");
  }
  for (const auto& r : required)
    if (t.column(r) < 0)
      throw InputError(at(path, lineno) + ": missing required column '" + r + "'");
  const std::size_t nc = t.header.size();
  t.columns.assign(nc, {});
  t.half_unit.assign(nc, {});
  t.precision.assign(nc, {});
  std::vector<int> decimals(nc, -1);
  std::vector<bool> fixed(nc, true);
  while (next()) {
    if (trim(line).empty()) continue;
    const auto cells = split(line);
    if (cells.size() != nc)
      throw InputError(at(path, lineno) + ": expected " + std::to_string(nc) + " fields, got " +
                       std::to_string(cells.size()));
    for (std::size_t c = 0; c < nc; ++c) {
      double x = 0;
      const auto& s = cells[c];
      const auto res = std::from_chars(s.data(), s.data() + s.size(), x);
      if (res.ec == std::errc::result_out_of_range && res.ptr == s.data() + s.size())
        throw InputError(at(path, lineno) + ": column '" + t.header[c] +
                         "': not a finite number: outside the double range: '" + s + "'");
      if (s.empty() || res.ec != std::errc() || res.ptr != s.data() + s.size() || !std::isfinite(x))
        throw InputError(at(path, lineno) + ": column '" + t.header[c] +
                         "': not a finite number: '" + s + "'");
      const auto p = printed(s);
      t.precision[c].digits = std::max(t.precision[c].digits, p.digits);
      if (p.has_exponent || (decimals[c] >= 0 && decimals[c] != p.decimals)) fixed[c] = false;
      decimals[c] = p.decimals;
      // the fixed-point reading; replaced below for columns that are not fixed-point
      t.half_unit[c].push_back(0.5 * std::pow(10.0, p.exponent - p.decimals));
      t.columns[c].push_back(x);
    }
    t.line.push_back(lineno);
  }
  if (t.rows() == 0) throw InputError(path + ": no data rows");
  for (std::size_t c = 0; c < nc; ++c) {
    t.precision[c].fixed = fixed[c];
    if (!fixed[c]) t.half_unit[c] = half_units(t, c, t.precision[c].digits);
  }
  return t;
}

std::vector<double> half_units(const CsvTable& t, std::size_t c, int digits) {
  if (t.precision[c].fixed) return t.half_unit[c];
  const int p = std::max(1, digits);
  std::vector<double> h(t.rows());
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const double x = std::abs(t.columns[c][r]);
    h[r] = x > 0 ? 0.5 * std::pow(10.0, std::floor(std::log10(x)) - p + 1) : 0.0;
  }
  return h;
}

namespace {
PathCsv to_path(const CsvTable& t, const std::string& path) {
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
      throw InputError(at(path, t.line[i]) + ": column 't': must not decrease");
  return p;
}
}  // namespace

PathCsv read_path_csv(const std::string& path) {
  return to_path(read_csv(path, {"t", "delta"}, {"delta_dot"}), path);
}

PathCsv read_path_csv(std::istream& in, const std::string& where) {
  return to_path(read_csv(in, where, {"t", "delta"}, {"delta_dot"}), where);
}

}  // namespace demkit::input
