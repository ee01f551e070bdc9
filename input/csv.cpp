#include "input/csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <istream>
#include <sstream>

#include "input/near_name.hpp"
#include "input/text_encoding.hpp"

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
std::string at(const std::string& where, int line, std::size_t column) {
  return at(where, line) + ":" + std::to_string(column + 1);
}

// "header read as 't;delta;f_n' (one column)": what the reader took for the header.
std::string read_as(const std::string& raw, std::size_t columns) {
  constexpr std::size_t kShown = 80;
  std::string shown = trim(raw);
  if (shown.size() > kShown) shown = shown.substr(0, kShown) + "...";
  return "header read as '" + shown + "' (" +
         (columns == 1 ? std::string("one column") : std::to_string(columns) + " columns") + ")";
}

// The likely cause of a header that no numeric CSV has, with the column (0-based) where it is
// seen, or an empty cause.
struct HeaderCause {
  std::string why;
  std::size_t column = 0;
};
HeaderCause header_cause(const std::string& raw) {
  const auto first = raw.find_first_not_of(" \t\r");
  if (first != std::string::npos && raw[first] == '#')
    return {"comment lines are not allowed ('#' starts the line; the first line is the header)",
            first};
  if (const auto q = raw.find_first_of("\"'"); q != std::string::npos)
    return {"quoted column names are not allowed (write t,delta, not \"t\",\"delta\")", q};
  if (const auto c = raw.find(';'); c != std::string::npos)
    return {"separators must be ',', not ';'", c};
  if (const auto c = raw.find('\t', first);
      c != std::string::npos && c < raw.find_last_not_of(" \t\r"))
    return {"separators must be ',', not tabs", c};
  return {};
}

// "t, delta and optionally delta_dot"
std::string column_list(const std::vector<std::string>& required,
                        const std::vector<std::string>& optional) {
  const auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v)
      s += (s.empty() ? "" : ", ") + x;
    return s;
  };
  return join(required) + (optional.empty() ? "" : " and optionally " + join(optional));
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
    if (lineno == 1) line.erase(0, line.size() - skip_utf8_bom(line, path).size());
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
  const std::string raw = line;
  t.header = split(line);
  const auto header_error = [&](const std::string& what) {
    return InputError(at(path, lineno) + ": " + what + ": " + read_as(raw, t.header.size()));
  };
  if (const auto cause = header_cause(raw); !cause.why.empty())
    throw InputError(at(path, lineno, cause.column) + ": " + read_as(raw, t.header.size()) + ": " +
                     cause.why);
  std::vector<std::string> known = required, absent;
  known.insert(known.end(), optional.begin(), optional.end());
  for (const auto& k : known)
    if (std::find(t.header.begin(), t.header.end(), k) == t.header.end()) absent.push_back(k);
  for (const auto& h : t.header) {
    if (h.empty()) throw header_error("empty column name in the header");
    if (std::find(known.begin(), known.end(), h) == known.end()) {
      // an extra column named like an absent known one is a misspelling, not an extra quantity
      const auto near = nearest_name(h, absent, /*form_only=*/allow_extra);
      if (!near.empty())
        throw InputError(at(path, lineno) + ": unknown column '" + h + "' (did you mean '" + near +
                         "'?)" +
                         (allow_extra ? ": extra columns are ignored, but not one named like a "
                                        "known column"
                                      : ""));
      if (!allow_extra)
        throw InputError(at(path, lineno) + ": unknown column '" + h + "' (the columns are " +
                         column_list(required, optional) + ")");
    }
    int count = 0;
    for (const auto& h2 : t.header)
      count += h2 == h;
    if (count > 1) throw InputError(at(path, lineno) + ": duplicate column '" + h + "'");
  }
  for (const auto& r : required)
    if (t.column(r) < 0) throw header_error("missing required column '" + r + "'");
  const std::size_t nc = t.header.size();
  t.columns.assign(nc, {});
  t.half_unit.assign(nc, {});
  t.precision.assign(nc, {});
  std::vector<int> decimals(nc, -1);
  std::vector<bool> fixed(nc, true);
  while (next()) {
    if (trim(line).empty()) continue;
    if (trim(line)[0] == '#')
      throw InputError(at(path, lineno, line.find('#')) +
                       ": comment lines are not allowed ('#' starts the line)");
    const auto cells = split(line);
    if (cells.size() != nc)
      throw InputError(at(path, lineno) + ": expected " + std::to_string(nc) + " fields, got " +
                       std::to_string(cells.size()) +
                       (line.find_first_of(";\t") != std::string::npos
                            ? " (separators must be ',', not ';' or tabs)"
                            : ""));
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
    // Every cell a bare "0" (or "-0"), no decimal point: the exact zeros a code writes for a
    // force out of contact (a %g or %.17g printer writes exactly 0 so), not a %.0f rounding of
    // forces below 0.5 N. Without this a trace whose rows are all out of contact read as "rounding
    // moves f_n by 0.5 N" and "the trace cannot resolve" its tolerance. "0.000" keeps its 5e-4.
    if (fixed[c] && decimals[c] == 0 && t.precision[c].digits == 0)
      t.half_unit[c].assign(t.rows(), 0.0);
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
  p.has_v_t = t.column("v_t") >= 0;
  p.v_t = p.has_v_t ? t.columns[t.column("v_t")] : std::vector<double>(p.t.size(), 0.0);
  for (std::size_t i = 1; i < p.t.size(); ++i)
    if (p.t[i] < p.t[i - 1])
      throw InputError(at(path, t.line[i]) + ": column 't': must not decrease");
  return p;
}
}  // namespace

PathCsv read_path_csv(const std::string& path) {
  return to_path(read_csv(path, {"t", "delta"}, {"delta_dot", "v_t"}), path);
}

PathCsv read_path_csv(std::istream& in, const std::string& where) {
  return to_path(read_csv(in, where, {"t", "delta"}, {"delta_dot", "v_t"}), where);
}

}  // namespace demkit::input
