// Strict JSON input: a reader over one object that records which keys were read, so that
// finish() can reject every key it does not know (SPEC §9: unknown keys are an error). It also
// records every key it was asked for, present or not, so that its errors can say what the user
// probably meant: an unknown key near a known one ("unknown key (did you mean 'k1'?)"), a block
// wrapped in one more object ({"law": {...}} where the law's keys were expected), or a key whose
// value has the wrong type near one that would take it ("particle": 300 -> 'particles').
#pragma once

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <string_view>

#include "input/input_error.hpp"

namespace demkit::input {

// Parses JSON text strictly: a syntax error, a number outside the double range, a key repeated
// in one object or nesting deeper than 64 levels is an InputError naming `where`:line:column
// (or the key's path) and the rule. A leading UTF-8 byte-order mark is skipped (as the CSV reader
// does; RFC 8259 lets a parser ignore it); a UTF-16 or UTF-32 one is refused (save as UTF-8).
nlohmann::json parse_json(std::string_view text, const std::string& where);
// The same for a file; `path` is the `where` of the messages.
nlohmann::json load_json_file(const std::string& path);

class ObjectReader {
public:
  // `where` prefixes every message, e.g. "P.json" or "case.json: law".
  ObjectReader(const nlohmann::json& j, std::string where);

  bool has(std::string_view key) const;                     // (records the key as asked for)
  double number(std::string_view key);                      // required, finite
  double number_or(std::string_view key, double fallback);  // optional, finite
  bool boolean_or(std::string_view key, bool fallback);
  std::string string(std::string_view key);
  std::string string_or(std::string_view key, std::string fallback);
  const nlohmann::json& value(std::string_view key);  // required, any type
  const nlohmann::json* find(std::string_view key);   // optional, any type (marks it read)
  // The object under `key` (required) as a reader; not an object -> InputError with a hint.
  ObjectReader object(std::string_view key);
  // Unknown keys -> InputError, the first one named with the nearest known key or the block it
  // wraps.
  void finish() const;
  // " (did you mean 'X'?)" for the asked-for key X nearest to `key`, or "".
  std::string hint(std::string_view key) const;

  [[noreturn]] void fail(std::string_view key, std::string_view rule) const;
  const std::string& where() const { return where_; }
  std::string field(std::string_view key) const { return where_ + "." + std::string(key); }

private:
  [[noreturn]] void missing(std::string_view key) const;
  // The first key of the object that is near `key` and not asked for, or "".
  std::string unasked_near(std::string_view key) const;
  // The first key not asked for whose value is an object that looks more like this block than
  // the block itself (holds `key`, if given, and more of the asked-for keys), or "".
  std::string wrapper(std::string_view key) const;

  nlohmann::json j_;  // a copy: readers are built from temporaries too
  std::string where_;
  std::set<std::string, std::less<>> read_;
  mutable std::set<std::string, std::less<>> asked_;  // every key asked for, present or not
};

}  // namespace demkit::input
