#include "input/json_reader.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace demkit::input {

nlohmann::json load_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return nlohmann::json::parse(ss.str());
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path + ": malformed JSON: " + e.what());
  }
}

ObjectReader::ObjectReader(const nlohmann::json& j, std::string where)
    : j_(j), where_(std::move(where)) {
  if (!j_.is_object()) throw InputError(where_ + ": must be a JSON object");
}

bool ObjectReader::has(std::string_view key) const { return j_.contains(std::string(key)); }

void ObjectReader::fail(std::string_view key, std::string_view rule) const {
  throw InputError(field(key) + ": " + std::string(rule));
}

const nlohmann::json* ObjectReader::find(std::string_view key) {
  auto it = j_.find(std::string(key));
  if (it == j_.end()) return nullptr;
  read_.emplace(key);
  return &*it;
}

const nlohmann::json& ObjectReader::value(std::string_view key) {
  const auto* v = find(key);
  if (!v) fail(key, "missing (required)");
  return *v;
}

double ObjectReader::number(std::string_view key) {
  const auto& v = value(key);
  if (!v.is_number()) fail(key, "must be a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(key, "must be finite");
  return x;
}

double ObjectReader::number_or(std::string_view key, double fallback) {
  return has(key) ? number(key) : fallback;
}

bool ObjectReader::boolean_or(std::string_view key, bool fallback) {
  const auto* v = find(key);
  if (!v) return fallback;
  if (!v->is_boolean()) fail(key, "must be true or false");
  return v->get<bool>();
}

std::string ObjectReader::string(std::string_view key) {
  const auto& v = value(key);
  if (!v.is_string()) fail(key, "must be a string");
  return v.get<std::string>();
}

std::string ObjectReader::string_or(std::string_view key, std::string fallback) {
  return has(key) ? string(key) : std::move(fallback);
}

void ObjectReader::finish() const {
  for (auto it = j_.begin(); it != j_.end(); ++it)
    if (!read_.contains(it.key())) fail(it.key(), "unknown key");
}

}  // namespace demkit::input
