#include "cases/lib/case_file.hpp"

#include <filesystem>
#include <initializer_list>
#include <utility>

#include "input/json_reader.hpp"

namespace demkit::cases {
namespace {

using input::ObjectReader;

input::TwoBodyBlock law_block(ObjectReader& top, bool mass_required) {
  ObjectReader r(top.value("law"), top.field("law"));
  auto b = input::read_two_body(r, mass_required);
  r.finish();
  return b;
}

double positive(ObjectReader& r, const char* key) {
  const double x = r.number(key);
  if (!(x > 0)) r.fail(key, "must be > 0");
  return x;
}

// Required numbers > 0, read in the order given (the first bad one is the error).
void read_positive(ObjectReader& r, std::initializer_list<std::pair<const char*, double*>> fields) {
  for (const auto& [key, x] : fields)
    *x = positive(r, key);
}

int positive_int(ObjectReader& r, const char* key) {
  const auto& v = r.value(key);
  if (!v.is_number_integer() || v.get<long long>() <= 0 || v.get<long long>() > 100000000)
    r.fail(key, "must be a positive integer (<= 1e8)");
  return static_cast<int>(v.get<long long>());
}

KindSpec read_kind(const std::string& kind, ObjectReader& r, const std::string& file) {
  if (kind == "scene") return read_scene_spec(r, file);
  if (kind == "uniaxial") return read_uniaxial_spec(r, file);
  if (kind == "collision") {
    CollisionSpec s;
    s.body = law_block(r, true);
    if (r.has("v0") == r.has("v0_capture_factor"))
      r.fail("v0", "give exactly one of v0 (m/s) and v0_capture_factor");
    if (r.has("v0")) s.v0 = positive(r, "v0");
    if (r.has("v0_capture_factor")) s.v0_capture_factor = positive(r, "v0_capture_factor");
    s.dt_factor = r.has("dt_factor") ? positive(r, "dt_factor") : 0.01;
    return s;
  }
  if (kind == "capture") {
    CaptureSpec s;
    s.body = law_block(r, true);
    s.dt_factor = r.has("dt_factor") ? positive(r, "dt_factor") : 0.01;
    if (s.body.law.n != 1.0 || s.body.law.chi != 1.0)
      r.fail("law", "capture cases need n = chi = 1 (the time scale sqrt(m*/k2))");
    return s;
  }
  if (kind == "path") {
    PathSpec s;
    s.body = law_block(r, false);
    const auto& w = r.value("waypoints");
    if (!w.is_array() || w.size() < 2) r.fail("waypoints", "must be an array of >= 2 overlaps (m)");
    for (const auto& x : w) {
      if (!x.is_number()) r.fail("waypoints", "must contain numbers only");
      s.waypoints.push_back(x.get<double>());
    }
    s.steps_per_segment = r.has("steps_per_segment") ? positive_int(r, "steps_per_segment") : 100;
    return s;
  }
  if (kind == "tangential") {
    TangentialSpec s;
    s.body = law_block(r, true);
    read_positive(r, {{"load_to", &s.load_to}, {"hold", &s.hold}, {"v_t", &s.v_t}, {"dt", &s.dt}});
    s.steps = positive_int(r, "steps");
    return s;
  }
  if (kind == "rolling") {
    RollingSpec s;
    s.body = law_block(r, false);
    if (!s.body.radius) r.fail("law", "rolling cases need law.radius");
    read_positive(
        r, {{"delta", &s.delta}, {"omega0", &s.omega0}, {"inertia", &s.inertia}, {"dt", &s.dt}});
    s.steps = positive_int(r, "steps");
    return s;
  }
  if (kind == "hertz_impact") {
    HertzImpactSpec s;
    ObjectReader h(r.value("hertz_mindlin"), r.field("hertz_mindlin"));
    s.hm = input::read_hertz_mindlin(h);
    h.finish();
    read_positive(r, {{"mass", &s.mass}, {"radius", &s.radius}, {"v0", &s.v0}});
    s.dt_factor = r.has("dt_factor") ? positive(r, "dt_factor") : 0.01;
    return s;
  }
  r.fail("kind", "must be one of collision, capture, path, tangential, rolling, hertz_impact, "
                 "scene, uniaxial (got \"" +
                     kind + "\")");
}

std::string case_id(const std::string& file) {
  namespace fs = std::filesystem;
  const fs::path p = fs::absolute(file).lexically_normal();
  return (p.parent_path().filename() / p.stem()).generic_string();
}

}  // namespace

std::string Case::golden_file() const {
  std::filesystem::path p(file);
  return (p.parent_path() / (p.stem().string() + ".golden.json")).string();
}

Case load_case(const std::string& file) {
  const auto j = input::load_json_file(file);
  ObjectReader r(j, file);
  Case c;
  c.file = file;
  c.id = r.string("case");
  if (c.id != case_id(file))
    r.fail("case", "\"" + c.id + "\" is not the file's place below cases/: set \"case\" to \"" +
                       case_id(file) + "\", the file's folder and name");
  c.description = r.string_or("description", "");
  if (const auto* l = r.find("labels")) {
    if (!l->is_array()) r.fail("labels", "must be an array of strings");
    for (const auto& x : *l) {
      if (!x.is_string()) r.fail("labels", "must be an array of strings");
      c.labels.push_back(x.get<std::string>());
    }
  }
  c.kind = r.string("kind");
  c.spec = read_kind(c.kind, r, file);
  r.finish();
  return c;
}

bool has_time_step(const Case& c) {
  return std::holds_alternative<CollisionSpec>(c.spec) ||
         std::holds_alternative<CaptureSpec>(c.spec) ||
         std::holds_alternative<HertzImpactSpec>(c.spec);
}

}  // namespace demkit::cases
