#include <set>
#include <stdexcept>

#include "input/input_error.hpp"
#include "input/law_block.hpp"
#include "reference/scene/law_params.hpp"
#include "reference/scene/read_common.hpp"
#include "reference/scene/readers.hpp"
#include "reference/solver/builder.hpp"

namespace demkit::ref::scene::detail {
namespace {

using input::InputError;
using input::ObjectReader;
using nlohmann::json;

constexpr const char* kSegmentForms =
    "a segment is {\"move\": [..], \"until\": ..}, {\"hold\": T} or \"remove\"";

MotionSegment read_until(ObjectReader& r, const V3& v) {
  const auto& u = r.value("until");
  if (u.is_string()) {
    const std::string s = u.get<std::string>();
    if (s == "leaves_sample") return MotionSegment::until_free(v);
    if (s == "never") return MotionSegment::forever(v);
    r.fail("until", "must be \"leaves_sample\", \"never\" or an object "
                    "{time|travel|force|stress|force_falls_to|stress_falls_to: x}");
  }
  ObjectReader q(u, r.field("until"));
  MotionSegment m;
  if (q.has("time"))
    m = MotionSegment::move_for(v, nonnegative(q, "time"));
  else if (q.has("travel"))
    m = MotionSegment::move_by(v, nonnegative(q, "travel"));
  else if (q.has("force"))
    m = MotionSegment::until_force(v, q.number("force"));
  else if (q.has("stress"))
    m = MotionSegment::until_stress(v, q.number("stress"));
  else if (q.has("force_falls_to"))
    m = MotionSegment::until_force_falls(v, q.number("force_falls_to"));
  else if (q.has("stress_falls_to"))
    m = MotionSegment::until_stress_falls(v, q.number("stress_falls_to"));
  else
    q.fail("time", "give one of time, travel, force, stress, force_falls_to, stress_falls_to");
  q.finish();
  return m;
}

MotionSegment read_wall_segment(const json& j, const std::string& where) {
  if (j.is_string()) {
    if (j.get<std::string>() == "remove") return MotionSegment::remove();
    throw InputError(where + ": " + kSegmentForms);
  }
  ObjectReader r(j, where);
  if (r.has("hold")) {
    const double T = nonnegative(r, "hold");
    r.finish();
    return MotionSegment::hold_for(T);
  }
  if (!r.has("move")) r.fail("move", kSegmentForms);
  const MotionSegment m = read_until(r, vec3(r, "move"));
  r.finish();
  return m;
}

WallGeometry read_geometry(ObjectReader& q) {
  const int kinds = q.has("plane") + q.has("disk") + q.has("cylinder_inside");
  if (kinds != 1) q.fail("plane", "give exactly one of plane, disk, cylinder_inside");
  WallGeometry g;
  if (q.has("plane")) {
    ObjectReader p = q.object("plane");
    g = WallGeometry::plane(vec3(p, "point"), unit3(p, "normal"));
    p.finish();
  } else if (q.has("disk")) {
    ObjectReader p = q.object("disk");
    const V3 c = vec3(p, "centre");
    const V3 n = unit3(p, "normal");
    g = WallGeometry::disk(c, n, positive(p, "radius"));
    p.finish();
  } else {
    ObjectReader p = q.object("cylinder_inside");
    const V3 a = vec3(p, "point");
    const V3 k = unit3(p, "axis");
    const double R = positive(p, "radius");
    const double z0 = p.number_or("zmin", -kInf), z1 = p.number_or("zmax", kInf);
    if (!(z0 < z1)) p.fail("zmax", "must be > zmin");
    g = WallGeometry::cylinder_inside(a, k, R, z0, z1);
    p.finish();
  }
  return g;
}

// The wall's law: adds the wall to the system; returns its index.
std::size_t add_wall_with_law(ObjectReader& q, const WallGeometry& g, const std::string& name,
                              Scene& s, std::string& label) {
  DemSystem& S = s.system;
  ObjectReader law = q.object("law");
  const bool hm = law.has("hertz_mindlin"), lin = law.has("linear");
  if (hm == lin) law.fail("hertz_mindlin", "give exactly one of hertz_mindlin and linear");
  WallLawBlock block;
  std::size_t idx;
  if (hm) {
    ObjectReader h = law.object("hertz_mindlin");
    block.hertz_mindlin = input::read_hertz_mindlin(h);
    h.finish();
    block.mu_r = q.has("mu_r") ? nonnegative(q, "mu_r") : 0.0;
    idx = add_wall(S, g,
                   make_wall_law(hertz_mindlin_params(*block.hertz_mindlin),
                                 q.boolean_or("clamp_tension", false), block.mu_r),
                   name);
    label += " hertz_mindlin";
  } else {
    ObjectReader l = law.object("linear");
    block.linear = input::read_law(l);
    l.finish();
    const EepaParams p = eepa_params(*block.linear);
    if (p.k1 != p.k2 || p.f0 != 0 || p.kadh != 0)
      law.fail("linear", "a linear wall law is elastic without adhesion: k1 = k2, f0 = kadh = 0");
    if (q.has("mu_r")) q.fail("mu_r", "rolling friction on walls: hertz_mindlin walls only");
    if (q.has("clamp_tension"))
      q.fail("clamp_tension", "hertz_mindlin walls only (linear walls: law.limit_force)");
    idx = add_linear_wall(S, g, p, name);
    label += " linear";
  }
  law.finish();
  s.wall_blocks.push_back(block);
  return idx;
}

void read_program(ObjectReader& q, WallSet& walls, std::size_t idx) {
  const auto& pa = q.value("program");
  if (!pa.is_array()) q.fail("program", "must be an array of segments");
  std::vector<MotionSegment> segs;
  for (std::size_t k = 0; k < pa.size(); ++k)
    segs.push_back(read_wall_segment(pa[k], indexed(q.field("program"), k)));
  try {
    walls.set_program(idx, std::move(segs));
  } catch (const std::invalid_argument& e) {
    q.fail("program", e.what());
  }
}

}  // namespace

std::vector<std::string> read_walls(ObjectReader& r, Scene& s) {
  std::vector<std::string> wall_names;
  const auto* wl = r.find("walls");
  if (!wl) return wall_names;
  if (!wl->is_array()) r.fail("walls", "must be an array");
  std::set<std::string> wnames;
  for (std::size_t i = 0; i < wl->size(); ++i) {
    const std::string w = indexed(r.field("walls"), i);
    ObjectReader q((*wl)[i], w);
    const std::string name = q.string_or("name", "");
    if (!name.empty() && !wnames.insert(name).second)
      q.fail("name", "duplicate wall name \"" + name + "\"");
    const WallGeometry g = read_geometry(q);
    std::string label =
        "walls[" + std::to_string(i) + "]" + (name.empty() ? "" : " (" + name + ")");
    const std::size_t idx = add_wall_with_law(q, g, name, s, label);
    if (q.has("area")) s.system.walls.set_area(idx, positive(q, "area"));
    if (q.has("program")) read_program(q, s.system.walls, idx);
    q.finish();
    wall_names.push_back(label);
  }
  return wall_names;
}

}  // namespace demkit::ref::scene::detail
