#include "reference/scene/generator.hpp"

#include <cmath>
#include <numbers>

#include "input/input_error.hpp"

namespace demkit::ref::scene::detail {
namespace {

using input::InputError;
using input::ObjectReader;

Eigen::Quaterniond random_orientation(SceneRandom& rng) {
  // Shoemake (1992): uniform on SO(3).
  const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1), t = 2 * std::numbers::pi;
  return Eigen::Quaterniond(b * std::cos(t * u3), a * std::sin(t * u2), a * std::cos(t * u2),
                            b * std::sin(t * u3));
}

// Distance from x to the disk (the plate as a set of points, both faces and its rim).
double distance_to_disk(const WallGeometry& g, const V3& x) {
  const V3 rel = x - g.point;
  const double d = rel.dot(g.normal);
  const double rho = (rel - d * g.normal).norm();
  if (rho <= g.radius) return std::abs(d);
  return std::hypot(d, rho - g.radius);
}

struct Region {
  bool box = false;
  V3 lo = V3::Zero(), hi = V3::Zero();                                           // box
  V3 base = V3::Zero(), axis = V3::UnitZ(), e1 = V3::UnitX(), e2 = V3::UnitY();  // cylinder
  double R = 0, H = 0;

  V3 sample(SceneRandom& rng, double rb) const {
    V3 x;
    if (box) {
      for (int d = 0; d < 3; ++d)
        x[d] = rng.uniform(lo[d] + rb, hi[d] - rb);
    } else {
      const double rr = (R - rb) * std::sqrt(rng.uniform()),
                   ph = 2 * std::numbers::pi * rng.uniform();
      x = base + rng.uniform(rb, H - rb) * axis + rr * (std::cos(ph) * e1 + std::sin(ph) * e2);
    }
    return x;
  }
};

Region read_region(ObjectReader& g, double rb) {
  ObjectReader reg = g.object("region");
  Region R;
  const bool box = reg.has("box"), cyl = reg.has("cylinder");
  if (box == cyl) reg.fail("box", "give exactly one of box and cylinder");
  R.box = box;
  if (box) {
    ObjectReader q = reg.object("box");
    R.lo = vec3(q, "min");
    R.hi = vec3(q, "max");
    q.finish();
    if (!((R.hi - R.lo).minCoeff() > 2 * rb))
      reg.fail("box",
               "every side must exceed the bounding diameter " + num(2 * rb) + " m of the shape");
  } else {
    ObjectReader q = reg.object("cylinder");
    R.base = vec3(q, "base");
    R.axis = unit3(q, "axis");
    R.R = positive(q, "radius");
    R.H = positive(q, "height");
    q.finish();
    if (!(R.R > rb && R.H > 2 * rb))
      reg.fail("cylinder",
               "radius and height/2 must exceed the shape's bounding radius " + num(rb) + " m");
    R.e1 = R.axis.unitOrthogonal();
    R.e2 = R.axis.cross(R.e1);
  }
  reg.finish();
  return R;
}

}  // namespace

bool clear_of_walls(const WallSet& walls, const V3& x, double r) {
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const WallGeometry& g = walls.geometry[w];
    if (g.kind == WallKind::disk) {
      if (distance_to_disk(g, x) < r) return false;
    } else if (wall_contact(g, V3::Zero(), x, r).touching) {
      return false;
    }
  }
  return true;
}

void generate_bodies(const nlohmann::json& j, const std::string& where, std::size_t index,
                     GeneratorContext& c) {
  ObjectReader g(j, where);
  const std::uint64_t count = positive_int(g, "count", 10'000'000);
  const Shape shape = read_shape(g, c.templates);
  const double density = positive(g, "density");
  const int type = material_type(g);
  c.max_type = std::max(c.max_type, type);
  const V3 v = vec3_or(g, "velocity", V3::Zero());
  const std::string orient = g.string_or("orientation", "random");
  if (orient != "random" && orient != "fixed")
    g.fail("orientation", "must be \"random\" or \"fixed\"");
  const double gap = g.has("gap") ? nonnegative(g, "gap") : 0.0;
  const std::string prefix = g.string_or("name_prefix", "");
  const std::uint64_t attempts =
      g.has("max_attempts") ? positive_int(g, "max_attempts") : 1000 * count + 100000;
  const Clump* clump = shape.sphere ? nullptr : &c.factory.clump_of(shape, density);
  const double rb = BodyFactory::bounding_radius(shape, clump);
  const Region region = read_region(g, rb);
  g.finish();
  Scene& s = c.scene;
  SceneRandom rng(s.seed * 1000003ull + index);
  std::uint64_t tries = 0;
  for (std::uint64_t k = 0; k < count; ++k) {
    bool placed = false;
    while (!placed) {
      if (++tries > attempts)
        throw InputError(where + ": placed only " + std::to_string(k) + " of " +
                         std::to_string(count) + " bodies in " + std::to_string(attempts) +
                         " attempts (region too small for non-overlapping placement; enlarge it "
                         "or raise max_attempts)");
      const V3 x = region.sample(rng, rb);
      bool ok = true;
      for (const auto& bd : c.bounds) {
        const double m = bd.radius + rb + gap;
        if ((bd.centre - x).squaredNorm() < m * m) {
          ok = false;
          break;
        }
      }
      if (!ok || !clear_of_walls(s.system.walls, x, rb + gap)) continue;
      const Eigen::Quaterniond q =
          orient == "random" ? random_orientation(rng) : Eigen::Quaterniond::Identity();
      c.factory.add_free(shape, density, static_cast<std::uint8_t>(type), x, q, v, V3::Zero());
      const std::string name = prefix.empty() ? "" : prefix + std::to_string(k);
      c.names.add(name, where);
      s.body_name.push_back(name);
      s.body_fixed.push_back(0);
      c.bounds.push_back({x, rb});
      placed = true;
    }
  }
}

}  // namespace demkit::ref::scene::detail
