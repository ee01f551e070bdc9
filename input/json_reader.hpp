// Strict JSON input: a reader over one object that records which keys were read, so that
// finish() can reject every key it does not know (SPEC §9: unknown keys are an error).
#pragma once

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <string_view>

#include "input/input_error.hpp"

namespace demkit::input {

// Parses JSON text strictly: a syntax error, a number outside the double range, a key repeated
// in one object or nesting deeper than 64 levels is an InputError naming `where`:line:column
// (or the key's path) and the rule.
nlohmann::json parse_json(std::string_view text, const std::string& where);
// The same for a file; `path` is the `where` of the messages.
nlohmann::json load_json_file(const std::string& path);

class ObjectReader {
public:
  // `where` prefixes every message, e.g. "P.json" or "case.json: law".
  ObjectReader(const nlohmann::json& j, std::string where);

  bool has(std::string_view key) const;
  double number(std::string_view key);                      // required, finite
  double number_or(std::string_view key, double fallback);  // optional, finite
  bool boolean_or(std::string_view key, bool fallback);
  std::string string(std::string_view key);
  std::string string_or(std::string_view key, std::string fallback);
  const nlohmann::json& value(std::string_view key);  // required, any type
  const nlohmann::json* find(std::string_view key);   // optional, any type (marks it read)
  void finish() const;                                // unknown keys -> InputError

  [[noreturn]] void fail(std::string_view key, std::string_view rule) const;
  const std::string& where() const { return where_; }
  std::string field(std::string_view key) const { return where_ + "." + std::string(key); }

private:
  nlohmann::json j_;  // a copy: readers are built from temporaries too
  std::string where_;
  std::set<std::string, std::less<>> read_;
};

}  // namespace demkit::input
