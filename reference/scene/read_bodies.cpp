#include "reference/scene/read_bodies.hpp"

#include <algorithm>
#include <sstream>

#include "input/input_error.hpp"
#include "reference/solver/builder.hpp"

namespace demkit::ref::scene::detail {

using input::InputError;
using input::ObjectReader;
using nlohmann::json;

namespace {

Shape read_clump_object(const json& j, const std::string& where) {
  ObjectReader r(j, where);
  Shape s;
  if (r.has("spheres") == r.has("paired_particle"))
    r.fail("spheres", "give exactly one of \"spheres\" and \"paired_particle\"");
  if (r.has("paired_particle")) {
    ObjectReader p = r.object("paired_particle");
    s.paired = true;
    s.d = positive(p, "diameter");
    s.c = nonnegative(p, "centre_distance");
    if (s.c > s.d) p.fail("centre_distance", "must be <= diameter");
    p.finish();
    s.centres = {V3(0, 0, -0.5 * s.c), V3(0, 0, 0.5 * s.c)};
    s.radii = {0.5 * s.d, 0.5 * s.d};
  } else {
    const auto& a = r.value("spheres");
    if (!a.is_array() || a.empty())
      r.fail("spheres", "must be a non-empty array of {centre, radius}");
    for (std::size_t i = 0; i < a.size(); ++i) {
      ObjectReader q(a[i], indexed(r.field("spheres"), i));
      s.centres.push_back(vec3(q, "centre"));
      s.radii.push_back(positive(q, "radius"));
      q.finish();
    }
  }
  r.finish();
  std::ostringstream k;
  k.precision(17);
  k << (s.paired ? 'P' : 'S');
  for (std::size_t i = 0; i < s.radii.size(); ++i)
    k << s.centres[i].transpose() << ' ' << s.radii[i] << ';';
  s.key = k.str();
  return s;
}

std::vector<BodySegment> read_body_program(const json& a, const std::string& where) {
  if (!a.is_array() || a.empty())
    throw InputError(where + ": must be a non-empty array of segments");
  std::vector<BodySegment> segs;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string w = indexed(where, i);
    ObjectReader r(a[i], w);
    BodySegment s;
    if (r.has("hold")) {
      s.duration = nonnegative(r, "hold");
    } else {
      s.velocity = vec3(r, "move");
      if (r.has("for"))
        s.duration = nonnegative(r, "for");
      else if (i + 1 == a.size())
        s.duration = kInf;
      else
        r.fail("for", "missing (only the last segment may run forever)");
    }
    r.finish();
    segs.push_back(s);
  }
  return segs;
}

}  // namespace

Templates read_templates(ObjectReader& r) {
  Templates templates;
  if (const auto* t = r.find("templates")) {
    if (!t->is_object()) r.fail("templates", "must be an object of named clump shapes");
    for (auto it = t->begin(); it != t->end(); ++it)
      templates.emplace(it.key(),
                        read_clump_object(it.value(), r.field("templates") + "." + it.key()));
  }
  return templates;
}

Shape read_shape(ObjectReader& r, const Templates& templates) {
  if (r.has("sphere") == r.has("clump"))
    r.fail("sphere", "give exactly one of \"sphere\" and \"clump\"");
  if (r.has("sphere")) {
    ObjectReader q = r.object("sphere");
    Shape s;
    s.sphere = true;
    s.radii = {positive(q, "radius")};
    s.centres = {V3::Zero()};
    q.finish();
    std::ostringstream k;
    k.precision(17);
    k << "R" << s.radii[0];
    s.key = k.str();
    return s;
  }
  const auto& c = r.value("clump");
  if (c.is_string()) {
    const auto it = templates.find(c.get<std::string>());
    if (it == templates.end())
      r.fail("clump", "no template \"" + c.get<std::string>() + "\" in scene.templates");
    return it->second;
  }
  return read_clump_object(c, r.field("clump"));
}

Eigen::Quaterniond read_orientation(ObjectReader& r) {
  if (!r.has("orientation")) return Eigen::Quaterniond::Identity();
  ObjectReader o = r.object("orientation");
  Eigen::Quaterniond q;
  if (o.has("quaternion") == (o.has("axis") || o.has("angle")))
    o.fail("quaternion", "give either \"quaternion\" [w, x, y, z] or \"axis\" and \"angle\"");
  if (o.has("quaternion")) {
    const auto& a = o.value("quaternion");
    if (!a.is_array() || a.size() != 4) o.fail("quaternion", "must be [w, x, y, z]");
    double c[4];
    for (int i = 0; i < 4; ++i) {
      if (!a[i].is_number()) o.fail("quaternion", "must be [w, x, y, z]");
      c[i] = a[i].get<double>();
    }
    q = Eigen::Quaterniond(c[0], c[1], c[2], c[3]);
    if (!(q.norm() > 0) || !std::isfinite(q.norm()))
      o.fail("quaternion", "must be finite and non-zero");
    q.normalize();
  } else {
    const V3 axis = unit3(o, "axis");
    q = Eigen::Quaterniond(Eigen::AngleAxisd(o.number("angle"), axis));
  }
  o.finish();
  return q;
}

ExplicitBody read_explicit_body(ObjectReader& b, const Templates& templates) {
  ExplicitBody e;
  e.name = b.string_or("name", "");
  e.shape = read_shape(b, templates);
  e.fixed = b.boolean_or("fixed", false);
  e.type = static_cast<std::uint8_t>(material_type(b));
  e.x = vec3(b, "position");
  e.q = read_orientation(b);
  e.w = vec3_or(b, "omega", V3::Zero());
  if (e.fixed) {
    if (b.has("density")) b.fail("density", "a fixed body has infinite mass: no density");
    if (b.has("omega")) b.fail("omega", "a fixed body does not rotate");
    if (b.has("program") && b.has("velocity"))
      b.fail("velocity", "a fixed body with a program takes its velocity from it");
    if (b.has("program")) e.program = read_body_program(b.value("program"), b.field("program"));
    e.v = e.program.empty() ? vec3_or(b, "velocity", V3::Zero()) : e.program.front().velocity;
    e.density = 0;
  } else {
    if (b.has("program")) b.fail("program", "only fixed bodies follow a velocity program");
    e.density = positive(b, "density");
    e.v = vec3_or(b, "velocity", V3::Zero());
  }
  b.finish();
  return e;
}

const Clump& BodyFactory::clump_of(const Shape& sh, double density) {
  std::ostringstream k;
  k.precision(17);
  k << sh.key << '|' << density;
  auto it = cache_.find(k.str());
  if (it != cache_.end()) return it->second;
  Clump c = sh.paired ? paired_particle(sh.d, sh.c, density)
                      : Clump::from_spheres(sh.centres, sh.radii, density);
  return cache_.emplace(k.str(), std::move(c)).first->second;
}

double BodyFactory::bounding_radius(const Shape& sh, const Clump* c) {
  if (sh.sphere) return sh.radii[0];
  if (c) return c->bounding_radius();
  double r = 0;
  for (std::size_t i = 0; i < sh.radii.size(); ++i)
    r = std::max(r, sh.centres[i].norm() + sh.radii[i]);
  return r;
}

std::uint32_t BodyFactory::add_free(const Shape& sh, double density, std::uint8_t type, const V3& x,
                                    const Eigen::Quaterniond& q, const V3& v, const V3& w) {
  DemSystem& S = s_.system;
  if (sh.sphere) return add_sphere_body(S, x, sh.radii[0], density, type, v, w);
  return add_clump_body(S, clump_of(sh, density), x, q, type, v, w);
}

std::uint32_t BodyFactory::add_fixed(const Shape& sh, std::uint8_t type, const V3& x,
                                     const Eigen::Quaterniond& q, const V3& v) {
  DemSystem& S = s_.system;
  const std::uint32_t b = S.bodies.add(kInf, V3::Zero(), x, q, v, V3::Zero());
  // Offsets are in the body frame, which is the input frame rotated by q.
  for (std::size_t i = 0; i < sh.radii.size(); ++i)
    S.spheres.add(b, sh.centres[i], sh.radii[i], type);
  if (sh.radii.size() > 1 || sh.centres[0].squaredNorm() > 0) S.rotation = RotationMode::rigid;
  return b;
}

std::uint32_t BodyFactory::add(const ExplicitBody& e) {
  const std::uint32_t b = e.fixed ? add_fixed(e.shape, e.type, e.x, e.q, e.v)
                                  : add_free(e.shape, e.density, e.type, e.x, e.q, e.v, e.w);
  s_.body_name.push_back(e.name);
  s_.body_fixed.push_back(e.fixed ? 1 : 0);
  if (!e.program.empty()) s_.programs.push_back({b, e.program});
  return b;
}

void BodyFactory::sphere_bounds(const ExplicitBody& e, std::vector<V3>& centres,
                                std::vector<double>& radii) {
  if (e.fixed || e.shape.sphere) {
    for (std::size_t k = 0; k < e.shape.radii.size(); ++k) {
      centres.push_back(e.x + e.q * e.shape.centres[k]);
      radii.push_back(e.shape.radii[k]);
    }
    return;
  }
  const Clump& c = clump_of(e.shape, e.density);
  const Eigen::Quaterniond qb = e.q * c.body_to_input;
  for (std::size_t k = 0; k < c.size(); ++k) {
    centres.push_back(e.x + qb * c.offsets[k]);
    radii.push_back(c.radii[k]);
  }
}

void BodyNames::add(const std::string& n, const std::string& w) {
  if (n.empty()) return;
  if (!names_.emplace(n, 0).second)
    throw InputError(w + ".name: duplicate body name \"" + n + "\"");
  if (std::all_of(n.begin(), n.end(), [](char ch) { return ch >= '0' && ch <= '9'; }))
    throw InputError(w + ".name: \"" + n + "\" is all digits (reserved for body indices)");
}

}  // namespace demkit::ref::scene::detail
