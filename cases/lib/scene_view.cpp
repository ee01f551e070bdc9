#include "cases/lib/scene_view.hpp"

#include <cmath>
#include <sstream>

namespace demkit::cases::scene_view {

using input::InputError;
using input::ObjectReader;
using nlohmann::json;

std::string num(double x, int digits) {
  std::ostringstream o;
  o.precision(digits);
  o << x;
  return o.str();
}

V3 unit_vector(ObjectReader& r, const char* key) {
  const auto& v = r.value(key);
  if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
    r.fail(key, "must be an array of 3 numbers");
  const V3 x(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
  if (!(x.norm() > 0) || !x.allFinite()) r.fail(key, "must be a finite non-zero vector");
  return x.normalized();
}

std::uint32_t body_ref(const json& j, const Scene& s, const std::string& where) {
  std::string name;
  if (j.is_string())
    name = j.get<std::string>();
  else if (j.is_number_integer())
    name = std::to_string(j.get<long long>());
  else
    throw InputError(where + ": must name a body (its name or index)");
  const auto b = s.find_body(name);
  if (!b) throw InputError(where + ": no body \"" + name + "\" in the scene");
  return *b;
}

std::uint32_t body_of(ObjectReader& r, const char* key, const Scene& s) {
  return body_ref(r.value(key), s, r.field(key));
}

std::size_t wall_of(ObjectReader& r, const char* key, const Scene& s) {
  const std::string n = r.string(key);
  const auto w = s.find_wall(n);
  if (!w) r.fail(key, "no wall \"" + n + "\" in the scene");
  return *w;
}

Between between_of(ObjectReader& r, const Scene& s, const char* key) {
  const auto& a = r.value(key);
  if (!a.is_array() || a.size() != 2)
    r.fail(key, "must be [A, B] (bodies, or a body and \"wall:NAME\")");
  Between t;
  t.a = body_ref(a[0], s, r.field(key) + "[0]");
  if (a[1].is_string() && a[1].get<std::string>().rfind("wall:", 0) == 0) {
    const std::string n = a[1].get<std::string>().substr(5);
    const auto w = s.find_wall(n);
    if (!w) r.fail(key, "no wall \"" + n + "\" in the scene");
    const auto k = s.system.walls.geometry[*w].kind;
    if (k == ref::WallKind::cylinder_inside)
      r.fail(key, "collision probes need a plane or disk wall");
    t.wall = true;
    t.w = *w;
  } else {
    t.b = body_ref(a[1], s, r.field(key) + "[1]");
    if (t.b == t.a) r.fail(key, "A and B must differ");
  }
  return t;
}

std::vector<std::uint32_t> spheres_of(const ref::DemSystem& sys, std::uint32_t b) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < sys.spheres.size(); ++i)
    if (sys.spheres.body[i] == b) out.push_back(i);
  return out;
}

double sphere_radius(const ref::DemSystem& sys, std::uint32_t b) {
  return sys.spheres.radius[spheres_of(sys, b)[0]];
}

int body_type(const ref::DemSystem& sys, std::uint32_t b) {
  return sys.spheres.type[spheres_of(sys, b)[0]];
}

double reduced_mass(const ref::BodyArrays& B, std::uint32_t a, std::uint32_t b) {
  if (!std::isfinite(B.mass[b])) return B.mass[a];
  return B.mass[a] * B.mass[b] / (B.mass[a] + B.mass[b]);
}

Approach approach(const ref::DemSystem& sys, const Between& t) {
  const auto& B = sys.bodies;
  Approach a;
  if (t.wall) {
    a.n = sys.walls.geometry[t.w].normal;
    a.v0 = -(B.velocity[t.a] - sys.walls.velocity[t.w]).dot(a.n);
  } else {
    a.n = (B.position[t.a] - B.position[t.b]).normalized();
    a.v0 = -(B.velocity[t.a] - B.velocity[t.b]).dot(a.n);
  }
  return a;
}

}  // namespace demkit::cases::scene_view
