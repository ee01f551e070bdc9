// load_scene: the order of the readers (bodies first known, walls, bodies added and generated,
// materials, time step, outputs) and the time step of SPEC §5.
#include "reference/scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "input/json_reader.hpp"
#include "reference/scene/generator.hpp"
#include "reference/scene/read_bodies.hpp"
#include "reference/scene/read_common.hpp"
#include "reference/scene/readers.hpp"

namespace demkit::ref::scene {
namespace {

using input::InputError;
using input::ObjectReader;
using nlohmann::json;
using namespace detail;

// One entry of "bodies": an explicit body (read up front) or a generator (read when its turn
// comes, after every explicit body is known).
struct BodyItem {
  bool generator = false;
  json j;
  std::string where;
  std::optional<ExplicitBody> body;
};

std::vector<BodyItem> read_body_items(ObjectReader& r, const Templates& templates,
                                      BodyFactory& factory, std::vector<Bound>& bounds,
                                      int& max_type) {
  const auto& bodies = r.value("bodies");
  if (!bodies.is_array() || bodies.empty()) r.fail("bodies", "must be a non-empty array");
  std::vector<BodyItem> items;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const std::string w = indexed(r.field("bodies"), i);
    if (bodies[i].is_object() && bodies[i].contains("generate")) {
      ObjectReader g(bodies[i], w);
      items.push_back({true, g.value("generate"), g.field("generate"), std::nullopt});
      g.finish();
    } else {
      items.push_back({false, bodies[i], w, std::nullopt});
    }
  }
  // Generators keep clear of every sphere of the explicit bodies (world positions).
  std::vector<V3> centres;
  std::vector<double> radii;
  for (auto& item : items) {
    if (item.generator) continue;
    ObjectReader b(item.j, item.where);
    item.body = read_explicit_body(b, templates);
    max_type = std::max(max_type, static_cast<int>(item.body->type));
    factory.sphere_bounds(*item.body, centres, radii);
  }
  for (std::size_t k = 0; k < centres.size(); ++k)
    bounds.push_back({centres[k], radii[k]});
  return items;
}

// An overlap beyond the smaller radius at the start (sphere-sphere of different bodies, not both
// fixed; or sphere-wall) is refused: the laws are not meant for it and the first step would throw
// the bodies apart at an arbitrary speed.
void check_start_overlaps(ObjectReader& r, const Scene& s,
                          const std::vector<std::string>& wall_names) {
  const auto& S = s.system.spheres;
  auto body = [&](std::uint32_t b) {
    return s.body_name[b].empty() ? "body " + std::to_string(b) : "body \"" + s.body_name[b] + "\"";
  };
  // sweep over x: only spheres whose x ranges meet can overlap
  std::vector<std::uint32_t> order(S.size());
  for (std::uint32_t i = 0; i < S.size(); ++i)
    order[i] = i;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) {
    return S.position[a].x() - S.radius[a] < S.position[b].x() - S.radius[b];
  });
  for (std::size_t ii = 0; ii < order.size(); ++ii) {
    const std::uint32_t i = order[ii];
    for (std::size_t jj = ii + 1; jj < order.size(); ++jj) {
      const std::uint32_t j = order[jj];
      if (S.position[j].x() - S.radius[j] > S.position[i].x() + S.radius[i]) break;
      const std::uint32_t bi = S.body[i], bj = S.body[j];
      if (bi == bj || (s.body_fixed[bi] && s.body_fixed[bj])) continue;
      const double delta = S.radius[i] + S.radius[j] - (S.position[i] - S.position[j]).norm();
      const double rmin = std::min(S.radius[i], S.radius[j]);
      if (delta > rmin)
        r.fail("bodies", body(std::min(bi, bj)) + " and " + body(std::max(bi, bj)) +
                             " overlap by " + num(delta) +
                             " m at the start, more than the smaller sphere radius " + num(rmin) +
                             " m: the contact laws are not meant for that; separate them");
    }
  }
  for (std::size_t w = 0; w < s.system.walls.size(); ++w)
    for (std::uint32_t i = 0; i < S.size(); ++i) {
      if (s.body_fixed[S.body[i]]) continue;
      const auto c = s.system.walls.contact(w, S.position[i], S.radius[i]);
      if (c.touching && c.delta > S.radius[i])
        r.fail("bodies", body(S.body[i]) + " overlaps " + wall_names.at(w) + " by " + num(c.delta) +
                             " m at the start, more than its sphere radius " + num(S.radius[i]) +
                             " m; move it clear");
    }
}

void apply_time_step(ObjectReader& r, Scene& s, const DtRuleOptions& rules,
                     const LoadOptions& opt) {
  DtReport& d = s.dt_info;
  static_cast<DtLimits&>(d) = dt_limits(s.system, rules);
  if (r.has("dt") && r.has("dt_factor")) r.fail("dt", "give either dt (s) or dt_factor, not both");
  const char* field = r.has("dt") ? "dt" : "dt_factor";
  if (r.has("dt")) {
    d.dt = positive(r, "dt");
  } else {
    const double f = r.has("dt_factor") ? positive(r, "dt_factor") : 0.1;
    if (!(d.k_ref > 0) || !std::isfinite(d.m_min))
      r.fail("dt_factor", "needs a contact law and a body of finite mass (or give dt in s)");
    d.dt = d.dt_for_factor(f);
  }
  d.dt *= opt.dt_scale;
  const std::string scaled =
      opt.dt_scale != 1.0 ? " (after the dt study's scale " + num(opt.dt_scale) + ")" : "";
  if (d.dt > d.dt_unstable)
    r.fail(field, "dt = " + num(d.dt) + " s" + scaled +
                      " is unstable: the rule is dt <= " + d.unstable_rule + "; reduce " + field);
  if (d.dt > d.dt_warn)
    s.warnings.push_back(r.field(field) + ": dt = " + num(d.dt) + " s" + scaled + " exceeds " +
                         d.warn_rule + " (accuracy, SPEC §5)");
  s.system.dt = d.dt;
  if (r.has("duration") == r.has("steps"))
    r.fail("duration", "give exactly one of duration (s) and steps");
  // the step count as a double first: a cast of a value beyond the integer range is undefined
  const double n = r.has("duration")
                       ? std::ceil(positive(r, "duration") / d.dt - 1e-9)
                       : std::round(static_cast<double>(positive_int(r, "steps")) / opt.dt_scale);
  if (!(n >= 1 && n <= 2e9))
    r.fail(r.has("steps") ? "steps" : "duration", "gives " + num(n) + " steps (must be 1 ... 2e9)");
  s.steps = static_cast<std::uint64_t>(n);
}

double program_speed(const Scene& s) {
  double v = 0;
  for (const auto& p : s.programs)
    for (const auto& seg : p.segments)
      v = std::max(v, seg.velocity.norm());
  return v;
}

}  // namespace

std::optional<std::uint32_t> Scene::find_body(std::string_view name) const {
  for (std::size_t b = 0; b < body_name.size(); ++b)
    if (!body_name[b].empty() && body_name[b] == name) return static_cast<std::uint32_t>(b);
  if (!name.empty() && name.size() <= 18 &&  // an index; more digits would overflow stoull
      std::all_of(name.begin(), name.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    const auto i = std::stoull(std::string(name));
    if (i < body_name.size()) return static_cast<std::uint32_t>(i);
  }
  return std::nullopt;
}

std::optional<std::size_t> Scene::find_wall(std::string_view name) const {
  const std::size_t w = system.walls.find(name);
  if (w < system.walls.size()) return w;
  return std::nullopt;
}

std::size_t Scene::free_bodies() const {
  return static_cast<std::size_t>(std::count(body_fixed.begin(), body_fixed.end(), 0));
}

const PairLawBlock& Scene::pair_block(int a, int b, const std::string& w) const {
  if (pair_blocks.empty()) throw InputError(w + ": the scene has no materials (no pair law)");
  return pair_blocks.at(static_cast<std::size_t>(a * system.types + b));
}

Scene load_scene(const json& j, const std::string& where, const LoadOptions& opt) {
  ObjectReader r(j, where);
  Scene s;
  s.where = where;
  DemSystem& S = s.system;
  s.seed = r.has("seed") ? positive_int(r, "seed") : 1;
  if (opt.seed) s.seed = *opt.seed;
  S.gravity = vec3_or(r, "gravity", V3::Zero());
  if (r.has("threads")) s.solver.threads = static_cast<int>(positive_int(r, "threads", 256));
  if (r.has("skin")) s.solver.skin = nonnegative(r, "skin");
  const Templates templates = read_templates(r);

  BodyFactory factory(s);
  std::vector<Bound> bounds;
  int max_type = 0;
  auto items = read_body_items(r, templates, factory, bounds, max_type);
  DtRuleOptions rules;
  rules.wall_names = read_walls(r, s);  // before the generators, which avoid the walls
  // The bodies in order.
  BodyNames names;
  GeneratorContext gen{s, factory, names, templates, bounds, max_type};
  std::size_t generators = 0;
  for (const auto& item : items) {
    if (item.generator) {
      generate_bodies(item.j, item.where, generators++, gen);
      continue;
    }
    names.add(item.body->name, item.where);
    factory.add(*item.body);
  }
  rules.pair_names = read_materials(r, s, max_type);
  rules.pair_laws = s.has_pair_law;

  // sphere world positions (for the dt rules and the outputs before the first step)
  sphere_world_positions(S.bodies, S.spheres.body, S.spheres.offset, S.spheres.position,
                         S.rotation == RotationMode::rigid ? RotationMode::rigid
                                                           : RotationMode::isotropic);
  if (s.free_bodies() == 0) r.fail("bodies", "the scene needs at least one body that is not fixed");
  check_start_overlaps(r, s, rules.wall_names);
  rules.extra_speed = program_speed(s);
  apply_time_step(r, s, rules, opt);
  read_outputs(r, s);
  r.finish();
  return s;
}

Scene load_scene_file(const std::string& path, const LoadOptions& opt) {
  return load_scene(input::load_json_file(path), path, opt);
}

}  // namespace demkit::ref::scene
