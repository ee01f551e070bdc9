// The scene's bodies and walls as the probes and truths of a scene case see them (internal to
// cases/lib): names resolved to indices, the body pair or body-and-wall of a collision, its
// approach at t = 0, the reduced mass.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "input/json_reader.hpp"
#include "reference/scene/scene.hpp"

namespace demkit::cases::scene_view {

using V3 = Eigen::Vector3d;
using ref::scene::Scene;
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Identical contacts in parallel that a collision truth accepts ("contacts": 1 ... 8).
inline constexpr int kMaxParallelContacts = 8;

std::string num(double x, int digits = 4);

// A finite non-zero vector, normalised.
V3 unit_vector(input::ObjectReader& r, const char* key);

struct Between {
  std::uint32_t a = 0;
  bool wall = false;
  std::uint32_t b = 0;  // body, when !wall
  std::size_t w = 0;    // wall, when wall
};

std::uint32_t body_ref(const nlohmann::json& j, const Scene& s, const std::string& where);
std::uint32_t body_of(input::ObjectReader& r, const char* key, const Scene& s);
std::size_t wall_of(input::ObjectReader& r, const char* key, const Scene& s);
// "between": [A, B], B a body or "wall:NAME" (a plane or disk).
Between between_of(input::ObjectReader& r, const Scene& s, const char* key = "between");

std::vector<std::uint32_t> spheres_of(const ref::DemSystem& sys, std::uint32_t b);
// The radius of a one-sphere body's sphere (its first sphere).
double sphere_radius(const ref::DemSystem& sys, std::uint32_t b);
// The material type of the body's first sphere.
int body_type(const ref::DemSystem& sys, std::uint32_t b);

// m_a m_b / (m_a + m_b); m_a when b is fixed (infinite mass).
double reduced_mass(const ref::BodyArrays& B, std::uint32_t a, std::uint32_t b);

// Unit normal from B to A at the start, and the approach speed -(vA - vB).n.
struct Approach {
  V3 n;
  double v0;
};
Approach approach(const ref::DemSystem& sys, const Between& t);

}  // namespace demkit::cases::scene_view
