// The uniaxial case file's reader (uniaxial_spec.hpp).
#include "cases/lib/uniaxial_spec.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "input/input_error.hpp"
#include "input/law_block.hpp"
#include "reference/scene/law_params.hpp"

namespace demkit::cases {
using input::ObjectReader;
using nlohmann::json;

namespace {

// Reads the optional numbers of a sub-object into fields, by name; unknown keys are errors.
struct Fields {
  ObjectReader r;
  json echo = json::object();
  void num(const char* key, double& x) {
    x = r.number_or(key, x);
    echo[key] = x;
  }
};

ObjectReader sub(ObjectReader& top, const char* key) {
  static const json empty = json::object();
  const json* j = top.find(key);
  if (j && !j->is_object()) top.fail(key, "must be an object" + top.hint(key));
  return ObjectReader(j ? *j : empty, top.field(key));
}

ref::HertzMindlinParams wall_block(ObjectReader& walls, const char* key,
                                   const ref::HertzMindlinParams& def, json& echo) {
  json merged = {{"G", def.G},
                 {"nu", def.nu},
                 {"G_wall", def.G_wall},
                 {"nu_wall", def.nu_wall},
                 {"mu_wall", def.mu_wall},
                 {"e", def.e}};
  if (const json* j = walls.find(key)) {
    if (!j->is_object()) walls.fail(key, "must be a Hertz–Mindlin block");
    for (auto it = j->begin(); it != j->end(); ++it)
      merged[it.key()] = it.value();
  }
  ObjectReader r(merged, walls.field(key));
  const auto b = input::read_hertz_mindlin(r);
  r.finish();
  echo[key] = merged;
  return ref::scene::hertz_mindlin_params(b);
}

int positive_int(ObjectReader& r, const char* key, int def) {
  const json* v = r.find(key);
  if (!v) return def;
  if (!v->is_number_integer() || v->get<long long>() <= 0 || v->get<long long>() > 10000000)
    r.fail(key, "must be a positive integer");
  return static_cast<int>(v->get<long long>());
}

// A level sigma1 at or below the stress of the sample's own weight on the mould's cross-section,
// N m g / (pi R^2) (= rho_bulk g H of the filled sample, whatever its porosity), is no
// consolidation: the platen would barely touch a sample that its weight already compresses more.
// Such a level is a unit slip (kPa for Pa) or a mistake; refused with the rule.
std::string g4(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", x);
  return b;
}

void check_sigma1_levels(ObjectReader& top, const ref::protocol::UniaxialParams& p,
                         double body_mass, double area) {
  const double weight_stress = p.particles * body_mass * p.gravity / area;
  for (const double s1 : p.sigma1) {
    if (s1 > weight_stress) continue;
    std::string msg =
        "the level " + g4(s1) +
        " Pa is not above the sample's own weight stress N m g / (pi R^2) = " + g4(weight_stress) +
        " Pa (N = " + std::to_string(p.particles) + " particles of m = " + g4(body_mass) +
        " kg, g = " + g4(p.gravity) + " m/s^2, mould radius R = " + g4(p.geometry.mould_radius) +
        " m): sigma1 is in Pa";
    if (1e3 * s1 > weight_stress)
      msg += "; " + g4(s1) + " looks like kPa (" + g4(s1) +
             " kPa = " + std::to_string(std::lround(1e3 * s1)) + " Pa)";
    top.fail("sigma1", msg);
  }
}

}  // namespace

UniaxialSpec read_uniaxial_spec(ObjectReader& top, const std::string& file) {
  (void)file;
  UniaxialSpec s;
  auto& p = s.params;
  json& echo = s.resolved;
  // material: SPEC §6 values for the keys the case leaves out
  json mat = {{"k1", 1000.0}, {"k2", 3500.0}, {"f0", -0.003}, {"kadh", 0.0},
              {"e", 0.4},     {"mu", 0.5},    {"mu_r", 0.001}};
  if (const json* m = top.find("material")) {
    if (!m->is_object()) top.fail("material", "must be a SPEC §9 law block");
    for (auto it = m->begin(); it != m->end(); ++it)
      mat[it.key()] = it.value();
  }
  {
    ObjectReader r(mat, top.field("material"));
    const auto b = input::read_law(r);
    r.finish();
    if (b.n != 1.0) r.fail("n", "the uniaxial protocol runs n = 1 (the paper)");
    if (b.chi != 1.0)
      r.fail("chi",
             "the uniaxial protocol runs chi = 1 (the paper): its time step takes kadh as the "
             "adhesive branch's stiffness");
    p.law = ref::scene::eepa_params(b);
    echo["material"] = mat;
    echo["material"]["kt"] = b.kt;
  }
  p.particles = positive_int(top, "particles", p.particles);
  echo["particles"] = p.particles;
  if (const json* v = top.find("sigma1")) {
    if (!v->is_array() || v->empty())
      top.fail("sigma1", "must be a non-empty array of stresses (Pa)");
    p.sigma1.clear();
    for (const auto& x : *v) {
      if (!x.is_number() || !(x.get<double>() > 0))
        top.fail("sigma1", "must hold positive numbers (Pa)");
      if (!p.sigma1.empty() && !(x.get<double>() > p.sigma1.back()))
        top.fail("sigma1", "must ascend strictly");
      p.sigma1.push_back(x.get<double>());
    }
  }
  echo["sigma1"] = p.sigma1;
  if (const json* v = top.find("seeds")) {
    if (!v->is_array() || v->empty()) top.fail("seeds", "must be a non-empty array of seeds");
    p.seeds.clear();
    for (const auto& x : *v) {
      if (!x.is_number_unsigned()) top.fail("seeds", "must hold non-negative integers");
      for (auto y : p.seeds)
        if (y == x.get<std::uint64_t>()) top.fail("seeds", "must be distinct");
      p.seeds.push_back(x.get<std::uint64_t>());
    }
  }
  echo["seeds"] = p.seeds;
  // The numbers of the sub-objects "particle", "geometry" and "stages", by name (unknown keys
  // are errors); each echoed into result.json as used.
  {
    auto& g = p.geometry;
    auto& st = p.stages;
    enum Rule { any, positive, non_negative };
    struct Number {
      const char* section;
      const char* key;
      double* x;
      Rule rule;
    };
    const Number numbers[] = {
        {"particle", "diameter", &p.particle_diameter, positive},
        {"particle", "centre_distance", &p.centre_distance, any},
        {"particle", "density", &p.density, positive},
        {"geometry", "mould_radius", &g.mould_radius, positive},
        {"geometry", "rain_margin", &g.rain_margin, positive},
        {"geometry", "rain_solid_fraction", &g.rain_solid_fraction, positive},
        {"geometry", "mould_above_rain", &g.mould_above_rain, positive},
        {"geometry", "platen_radius", &g.platen_radius, positive},
        {"geometry", "platen_gap", &g.platen_gap, positive},
        {"stages", "consolidation_speed", &st.consolidation_speed, positive},
        {"stages", "unconfined_speed", &st.unconfined_speed, positive},
        {"stages", "relax_time", &st.relax_time, non_negative},
        {"stages", "settle_ke_pe", &st.settle_ke_pe, positive},
        {"stages", "settle_z_change", &st.settle_z_change, positive},
        {"stages", "settle_window", &st.settle_window, positive},
        {"stages", "settle_check_interval", &st.settle_check_interval, positive},
        {"stages", "fill_max_time", &st.fill_max_time, positive},
        {"stages", "drop_fraction", &st.drop_fraction, positive},
        {"stages", "post_peak_strain", &st.post_peak_strain, positive},
        {"stages", "max_strain", &st.max_strain, positive},
        {"stages", "arm_strain", &st.arm_strain, non_negative},
        {"stages", "eta_f_stress", &st.eta_f_stress, positive},
        {"stages", "eta_f_stress_alt", &st.eta_f_stress_alt, positive},
        {"stages", "inertial_min_stress", &st.inertial_min_stress, positive},
        {"stages", "inertial_limit", &st.inertial_limit, positive},
        {"stages", "rumpf_diameter", &st.rumpf_diameter, positive},
        {"stages", "sample_interval", &st.sample_interval, positive},
        {"stages", "balance_rel_tol", &st.balance_rel_tol, positive},
        {"stages", "balance_window", &st.balance_window, positive},
        {"stages", "relax_balance_window", &st.relax_balance_window, positive},
        {"stages", "fill_balance_wait", &st.fill_balance_wait, non_negative},
    };
    for (const std::string section : {"particle", "geometry", "stages"}) {
      Fields f{sub(top, section.c_str())};
      if (section == "stages" && f.r.has("peak_arm_stress"))
        f.r.fail("peak_arm_stress",
                 "retired (issue 22): the drop rule is armed from the sample's response, by "
                 "'arm_strain' (cases/uniaxial/README.md, \"Unconfined stop rules\")");
      for (const auto& n : numbers) {
        if (section != n.section) continue;
        f.num(n.key, *n.x);
        if (n.rule == positive && !(*n.x > 0)) f.r.fail(n.key, "must be > 0");
        if (n.rule == non_negative && !(*n.x >= 0)) f.r.fail(n.key, "must be >= 0");
      }
      if (section == "particle" &&
          !(p.centre_distance >= 0 && p.centre_distance < p.particle_diameter))
        f.r.fail("centre_distance", "must be in [0, diameter)");
      f.r.finish();
      echo[section] = f.echo;
    }
  }
  {
    ObjectReader w = sub(top, "walls");
    json we = json::object();
    p.bottom = wall_block(w, "bottom", p.bottom, we);
    p.mould = wall_block(w, "mould", p.mould, we);
    p.top = wall_block(w, "top", p.top, we);
    w.finish();
    echo["walls"] = we;
  }
  if (top.has("dt") && top.has("dt_factor")) top.fail("dt", "give at most one of dt and dt_factor");
  if (top.has("dt")) {
    p.dt = top.number("dt");
    if (!(*p.dt > 0)) top.fail("dt", "must be > 0");
    echo["dt"] = *p.dt;
  } else {
    p.dt_factor = top.number_or("dt_factor", p.dt_factor);
    if (!(p.dt_factor > 0)) top.fail("dt_factor", "must be > 0");
    echo["dt_factor"] = p.dt_factor;
  }
  p.gravity = top.number_or("gravity", p.gravity);
  if (!(p.gravity > 0)) top.fail("gravity", "must be > 0 (m/s^2, along -z)");
  echo["gravity"] = p.gravity;
  p.threads = positive_int(top, "threads", 1);
  echo["threads"] = p.threads;
  s.branching = top.boolean_or("branching", true);
  s.vtk = top.boolean_or("vtk", true);
  s.golden_k = top.number_or("golden_k", 3);
  if (!(s.golden_k > 0)) top.fail("golden_k", "must be > 0");
  echo["branching"] = s.branching;
  // Geometry and dt rules are checked now (bad input: exit 2 before any work), and the layout
  // (the same for every seed) is kept for the assembly of the results.
  try {
    s.layout = ref::protocol::uniaxial_layout(p);
  } catch (const std::invalid_argument& e) {
    throw input::InputError(top.where() + ": " + e.what());
  }
  check_sigma1_levels(top, p, s.layout.body_mass, s.layout.area);
  return s;
}

}  // namespace demkit::cases
