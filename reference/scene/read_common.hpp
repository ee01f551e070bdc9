// Small strict readers shared by the scene readers (vectors, positive numbers, integers) and the
// number format of their messages. Internal to reference/scene.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "input/json_reader.hpp"

namespace demkit::ref::scene::detail {

using V3 = Eigen::Vector3d;
inline constexpr double kInf = std::numeric_limits<double>::infinity();
// Material types are 0 ... kMaxType (one byte per sphere; the law table is types x types).
inline constexpr int kMaxType = 63;

std::string num(double x);  // 6 significant digits
// "field[i]"
std::string indexed(const std::string& field, std::size_t i);

V3 vec3(const nlohmann::json& v, const std::string& field);
V3 vec3(input::ObjectReader& r, const char* key);
V3 vec3_or(input::ObjectReader& r, const char* key, const V3& fallback);
V3 unit3(input::ObjectReader& r, const char* key);
double positive(input::ObjectReader& r, const char* key);
double nonnegative(input::ObjectReader& r, const char* key);
std::uint64_t positive_int(input::ObjectReader& r, const char* key,
                           std::uint64_t max = 1'000'000'000'000ull);
// "type": an integer 0 ... kMaxType (default 0).
int material_type(input::ObjectReader& r);

}  // namespace demkit::ref::scene::detail
