#include "reference/scene/read_common.hpp"

#include <cmath>
#include <sstream>

#include "input/input_error.hpp"
#include "reference/io/text.hpp"

namespace demkit::ref::scene::detail {

using input::InputError;
using input::ObjectReader;
using nlohmann::json;

std::string num(double x) {
  return io::with_digits(x, 6);
}

std::string indexed(const std::string& field, std::size_t i) {
  std::string s = field;
  s += '[';
  s += std::to_string(i);
  s += ']';
  return s;
}

V3 vec3(const json& v, const std::string& field) {
  if (!v.is_array() || v.size() != 3) throw InputError(field + ": must be an array of 3 numbers");
  V3 x;
  for (int i = 0; i < 3; ++i) {
    if (!v[i].is_number()) throw InputError(field + ": must be an array of 3 numbers");
    x[i] = v[i].get<double>();
    if (!std::isfinite(x[i])) throw InputError(field + ": must be finite");
  }
  return x;
}

V3 vec3(ObjectReader& r, const char* key) {
  return vec3(r.value(key), r.field(key));
}

V3 vec3_or(ObjectReader& r, const char* key, const V3& fallback) {
  return r.has(key) ? vec3(r, key) : fallback;
}

V3 unit3(ObjectReader& r, const char* key) {
  const V3 v = vec3(r, key);
  if (!(v.norm() > 0)) r.fail(key, "must be a non-zero vector");
  return v.normalized();
}

double positive(ObjectReader& r, const char* key) {
  const double x = r.number(key);
  if (!(x > 0)) r.fail(key, "must be > 0 (got " + num(x) + ")");
  return x;
}

double nonnegative(ObjectReader& r, const char* key) {
  const double x = r.number(key);
  if (!(x >= 0)) r.fail(key, "must be >= 0 (got " + num(x) + ")");
  return x;
}

std::uint64_t positive_int(ObjectReader& r, const char* key, std::uint64_t max) {
  const auto& v = r.value(key);
  if (!v.is_number_integer() || v.get<long long>() <= 0 ||
      static_cast<std::uint64_t>(v.get<long long>()) > max)
    r.fail(key, "must be a positive integer (<= " + std::to_string(max) + ")");
  return static_cast<std::uint64_t>(v.get<long long>());
}

int material_type(ObjectReader& r) {
  const int type = r.has("type") ? static_cast<int>(r.number("type")) : 0;
  if (r.has("type") && (!r.value("type").is_number_integer() || type < 0 || type > kMaxType))
    r.fail("type", "must be an integer in 0 ... " + std::to_string(kMaxType));
  return type;
}

}  // namespace demkit::ref::scene::detail
