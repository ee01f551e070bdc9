// Readers of the scene's bodies (internal to reference/scene): clump shapes and templates,
// orientations, fixed bodies' velocity programs, explicit bodies, and the factory that adds them
// to the DemSystem (with a cache of clump mass properties per shape and density).
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "reference/body/clump.hpp"
#include "reference/scene/read_common.hpp"
#include "reference/scene/scene.hpp"

namespace demkit::ref::scene::detail {

struct Shape {
  bool sphere = false;
  bool paired = false;
  double d = 0, c = 0;      // paired particle
  std::vector<V3> centres;  // input frame
  std::vector<double> radii;
  std::string key;  // identity for the mass-property cache
};
using Templates = std::map<std::string, Shape>;

Templates read_templates(input::ObjectReader& top);
// "sphere": {..} | "clump": NAME | CLUMP of the object r.
Shape read_shape(input::ObjectReader& r, const Templates& templates);
// "orientation" of r (identity when absent).
Eigen::Quaterniond read_orientation(input::ObjectReader& r);

// A body of the "bodies" array, read before any is added (generators keep clear of all of them).
struct ExplicitBody {
  Shape shape;
  bool fixed = false;
  double density = 0;
  std::uint8_t type = 0;
  V3 x, v, w;
  Eigen::Quaterniond q;
  std::string name;
  std::vector<BodySegment> program;
};
ExplicitBody read_explicit_body(input::ObjectReader& b, const Templates& templates);

// Adds bodies to a scene's system; clumps' mass properties are computed once per shape and
// density.
class BodyFactory {
public:
  explicit BodyFactory(Scene& s) : s_(s) {}
  const Clump& clump_of(const Shape& sh, double density);
  // Radius of the sphere about the body's reference point (centre of mass for a free clump)
  // that holds every sphere of the shape.
  static double bounding_radius(const Shape& sh, const Clump* c);
  std::uint32_t add_free(const Shape& sh, double density, std::uint8_t type, const V3& x,
                         const Eigen::Quaterniond& q, const V3& v, const V3& w);
  std::uint32_t add_fixed(const Shape& sh, std::uint8_t type, const V3& x,
                          const Eigen::Quaterniond& q, const V3& v);
  // Adds an explicit body and records its name, fixedness and program in the scene.
  std::uint32_t add(const ExplicitBody& e);
  // World centres and radii of e's spheres once added.
  void sphere_bounds(const ExplicitBody& e, std::vector<V3>& centres, std::vector<double>& radii);

private:
  Scene& s_;
  std::map<std::string, Clump> cache_;
};

// Body names are unique and not all digits (those name body indices).
class BodyNames {
public:
  void add(const std::string& name, const std::string& where);

private:
  std::map<std::string, int> names_;
};

}  // namespace demkit::ref::scene::detail
