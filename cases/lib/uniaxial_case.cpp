#include "cases/lib/uniaxial_case.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "cases/lib/build_id.hpp"
#include "cases/lib/case_file.hpp"
#include "cases/lib/runner.hpp"
#include "cases/lib/uniaxial_jobs.hpp"
#include "input/law_block.hpp"
#include "reference/io/atomic_file.hpp"
#include "reference/protocol/uniaxial_setup.hpp"
#include "reference/scene/law_params.hpp"

namespace demkit::cases {
namespace fs = std::filesystem;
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

struct Stat {
  double mean = NAN, sd = NAN;
  json per_seed = json::array();
};

Stat stat(const std::vector<double>& v) {
  Stat s;
  double sum = 0;
  int n = 0;
  for (double x : v) {
    s.per_seed.push_back(std::isfinite(x) ? json(x) : json(nullptr));
    if (std::isfinite(x)) {
      sum += x;
      ++n;
    }
  }
  if (n > 0) s.mean = sum / n;
  if (n > 1) {
    double q = 0;
    for (double x : v)
      if (std::isfinite(x)) q += (x - s.mean) * (x - s.mean);
    s.sd = std::sqrt(q / (n - 1));
  }
  return s;
}

json num_or_null(double x) {
  return std::isfinite(x) ? json(x) : json(nullptr);
}

json stat_json(const Stat& s) {
  // cov = sd / |mean| in every statistic: null where it is undefined (one seed: no sd; mean 0)
  return {{"mean", num_or_null(s.mean)},
          {"sd", num_or_null(s.sd)},
          {"cov", s.mean != 0 ? num_or_null(s.sd / std::abs(s.mean)) : json(nullptr)},
          {"per_seed", s.per_seed}};
}

double get(const json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : NAN;
}

std::string kpa_name(double sigma) {
  char b[32];
  std::snprintf(b, sizeof b, "%gkPa", sigma / 1000);
  return b;
}

const char* const kLevelFields[] = {"sigma_u",
                                    "strain_at_peak",
                                    "porosity_c",
                                    "Z_peak",
                                    "f_atp",
                                    "bulk_plasticity",
                                    "inertial_number_max",
                                    "rumpf",
                                    "rumpf_x",
                                    "sigma_cross",
                                    "H_c",
                                    "H_sigma1"};
// The quantities a golden holds (regression values with the seeds' scatter).
const char* const kGoldenFields[] = {"sigma_u", "strain_at_peak", "porosity_c", "Z_peak"};

// One seed: strain_at_peak is neither in the golden nor among the checked quantities (see the
// golden's "one_seed" note); the run and the golden writer both ask here.
bool golden_holds(const char* field, std::size_t seeds) {
  return seeds > 1 || std::strcmp(field, "strain_at_peak") != 0;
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
  // Geometry and dt rules are checked now (bad input: exit 2 before any work).
  ref::protocol::UniaxialLayout L;
  try {
    ref::protocol::UniaxialParams probe = p;
    probe.particles = 1;
    (void)ref::protocol::build_uniaxial_system(probe, 0, L);
  } catch (const std::invalid_argument& e) {
    throw input::InputError(top.where() + ": " + e.what());
  }
  check_sigma1_levels(top, p, L.body_mass, L.area);
  return s;
}

UniaxialSettings& uniaxial_settings() {
  static UniaxialSettings s;
  return s;
}

CaseResult run_uniaxial_case(const Case& c, const UniaxialSpec& s, const RunOptions& opt) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const auto& p = s.params;
  const auto& set = uniaxial_settings();
  uniaxial::JobOptions jo;
  jo.jobs = set.jobs > 0 ? set.jobs : uniaxial::default_jobs();
  jo.exe = set.exe;
  jo.case_file = fs::absolute(c.file).string();
  jo.ctx.quiet = set.quiet;
  jo.ctx.out = opt.out_dir.empty() ? "" : fs::absolute(opt.out_dir).string();
  std::string tmp;
  if (opt.out_dir.empty()) {
    std::string templ = (fs::temp_directory_path() / "demkit-uniaxial-XXXXXX").string();
    if (!mkdtemp(templ.data())) throw std::runtime_error("cannot create a temporary directory");
    tmp = templ;
    jo.ctx.work = tmp;
  } else {
    jo.ctx.work = (fs::absolute(opt.out_dir) / "work").string();
    const std::string stamp = (fs::path(jo.ctx.work) / "case.json").string();
    const json mine = {{"case", c.id}, {"parameters", s.resolved}};
    jo.ctx.resume = opt.resume && fs::exists(stamp);
    if (jo.ctx.resume) {
      const json theirs = input::load_json_file(stamp);
      if (theirs != mine) {
        std::string what = theirs.value("case", json()) == mine["case"] ? "parameters" : "case";
        if (what == "parameters")
          for (const auto& [k, v] : mine["parameters"].items())
            if (theirs.value("parameters", json::object()).value(k, json()) != v) {
              what = "parameters." + k;
              break;
            }
        throw input::InputError("--resume: " + jo.ctx.work + " is a run of another case or " +
                                "other parameters (" + what + " differs); run without --resume " +
                                "to start afresh");
      }
      // The killed run's temporaries (AtomicFile's "<file>.tmp.<pid>", never renamed into place).
      std::vector<fs::path> stale;
      for (const auto& e : fs::recursive_directory_iterator(fs::absolute(opt.out_dir)))
        if (e.is_regular_file() && ref::io::is_atomic_temporary(e.path().filename().string()))
          stale.push_back(e.path());
      for (const auto& f : stale)
        fs::remove(f);
      if (!set.quiet)
        std::cerr << "demkit: resuming the run in " << jo.ctx.work << " (" << stale.size()
                  << " unfinished temporary file(s) of the killed run removed)\n";
    } else {
      if (opt.resume && !set.quiet)
        std::cerr << "demkit: --resume: no run to resume in " << jo.ctx.work
                  << "; starting from the beginning\n";
      fs::remove_all(jo.ctx.work);
      ref::io::write_file_atomically(stamp, mine.dump(1) + "\n");
    }
  }
  struct Cleanup {
    std::string dir;
    ~Cleanup() {
      std::error_code ec;
      if (!dir.empty()) fs::remove_all(dir, ec);
    }
  } cleanup{jo.ctx.work};
  uniaxial::run_tasks(s, jo);

  // Assemble the results of the tasks.
  ref::protocol::UniaxialLayout L;
  {
    ref::protocol::UniaxialParams probe = p;
    (void)ref::protocol::build_uniaxial_system(probe, p.seeds.front(), L);
  }
  json result;
  result["case"] = c.id;
  result["description"] = c.description;
  result["parameters"] = s.resolved;
  result["dt"] = L.dt.dt;
  result["dt_report"] = {{"pair_scale_sqrt_m_over_k2", L.dt.pair_scale},
                         {"wall_scale_sqrt_m_over_k_wall", L.dt.wall_scale},
                         {"k_wall", L.dt.k_wall},
                         {"v_impact", L.dt.v_impact},
                         {"wall_rule_dt", L.dt.wall_rule_dt},
                         {"dt_over_wall_scale", L.dt.dt / L.dt.wall_scale},
                         {"warnings", L.dt.warnings}};
  result["geometry"] = {
      {"area", L.area},
      {"rain_top", L.rain_top},
      {"mould_top", L.mould_top},
      {"body_volume", L.body_volume},
      {"solid_volume", L.solid_volume},
      {"weight", L.weight},
      {"spheres", L.spheres},
  };
  result["branching"] = s.branching;
  result["jobs"] = jo.jobs;
  json seeds = json::array();
  std::vector<double> fill_por, fill_por_alt, fill_time, fill_z;
  std::vector<std::vector<json>> per_level(p.sigma1.size());
  double sphere_steps = 0, task_seconds = 0, fill_ss = 0, path_ss = 0, level_ss = 0;
  json tasks = json::array();
  for (auto seed : p.seeds) {
    const json path = input::load_json_file(uniaxial::path_result_file(jo.ctx, seed));
    json entry;
    entry["seed"] = seed;
    entry["fill"] = path["fill"];
    entry["path"] = {{"steps", path["steps"]},
                     {"wall_seconds", path["wall_seconds"]},
                     {"levels", path["levels"]},
                     {"balance", path["balance"]}};
    const double ss = get(path, "sphere_steps");
    sphere_steps += ss;
    task_seconds += get(path, "wall_seconds");
    fill_ss += get(path, "fill_steps") * get(path, "spheres");
    path_ss += ss;
    tasks.push_back({{"task", "seed " + std::to_string(seed) + " path"},
                     {"wall_seconds", path["wall_seconds"]},
                     {"sphere_steps", ss}});
    json ff = json::array();
    for (std::size_t i = 0; i < p.sigma1.size(); ++i) {
      const json lv =
          input::load_json_file(uniaxial::level_result_file(jo.ctx, seed, static_cast<int>(i)));
      ff.push_back(lv);
      per_level[i].push_back(lv);
      sphere_steps += get(lv, "sphere_steps");
      level_ss += get(lv, "sphere_steps");
      task_seconds += get(lv, "wall_seconds");
      tasks.push_back({{"task", "seed " + std::to_string(seed) + " level " + kpa_name(p.sigma1[i])},
                       {"wall_seconds", lv["wall_seconds"]},
                       {"sphere_steps", lv["sphere_steps"]}});
    }
    entry["flow_function"] = ff;
    fill_por.push_back(get(ff[0], "fill_porosity"));
    fill_por_alt.push_back(get(ff[0], "fill_porosity_alt"));
    fill_time.push_back(get(path["fill"], "time"));
    fill_z.push_back(get(path["fill"], "Z"));
    seeds.push_back(entry);
  }
  result["fill_porosity"] = stat_json(stat(fill_por));
  result["fill_porosity_0.3kPa"] = stat_json(stat(fill_por_alt));
  result["fill_time"] = stat_json(stat(fill_time));
  result["fill_Z"] = stat_json(stat(fill_z));
  json ffs = json::array();
  CaseResult r;
  r.id = c.id;
  r.kind = c.kind;
  r.dt = L.dt.dt;
  r.warnings = L.dt.warnings;
  r.quantities.push_back({"fill_porosity", num_or_null(stat(fill_por).mean), nullptr});
  for (std::size_t i = 0; i < p.sigma1.size(); ++i) {
    json e;
    e["sigma1"] = p.sigma1[i];
    for (const char* f : kLevelFields) {
      std::vector<double> v;
      for (const auto& lv : per_level[i])
        v.push_back(get(lv, f));
      e[f] = stat_json(stat(v));
    }
    json reached = json::array(), reasons = json::array();
    for (const auto& lv : per_level[i]) {
      reached.push_back(lv["peak_reached"]);
      reasons.push_back(lv["stop_reason"]);
    }
    e["peak_reached"] = reached;
    e["stop_reason"] = reasons;
    for (const char* f : kGoldenFields)
      if (golden_holds(f, p.seeds.size()))
        r.quantities.push_back(
            {std::string(f) + "@" + kpa_name(p.sigma1[i]), e[f]["mean"], nullptr});
    ffs.push_back(e);
  }
  result["flow_function"] = ffs;
  if (p.sigma1.size() > 1 && ffs.front()["sigma_u"]["mean"].is_number() &&
      ffs.back()["sigma_u"]["mean"].is_number())
    result["sigma_u_ratio_last_first"] =
        ffs.back()["sigma_u"]["mean"].get<double>() / ffs.front()["sigma_u"]["mean"].get<double>();
  result["seeds"] = seeds;
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  result["wall_seconds"] = wall;
  result["timing"] = {
      {"sphere_steps", sphere_steps},
      {"fill_sphere_steps", fill_ss},
      {"loading_sphere_steps", path_ss - fill_ss},
      {"level_sphere_steps", level_ss},
      {"task_seconds", task_seconds},
      {"sphere_steps_per_second_per_process", task_seconds > 0 ? sphere_steps / task_seconds : 0.0},
      {"sphere_steps_per_second_wall", sphere_steps / wall},
      {"tasks", tasks},
      {"machine_cores", uniaxial::default_jobs()}};
  r.steps = static_cast<std::uint64_t>(sphere_steps / static_cast<double>(L.spheres));
  r.seconds = wall;
  r.features = "uniaxial";
  if (!opt.out_dir.empty()) {
    ref::io::write_file_atomically((fs::path(opt.out_dir) / "result.json").string(),
                                   result.dump(1) + "\n");
    r.files.push_back("result.json");
  }
  r.extra = result;
  return r;
}

json make_uniaxial_golden(const Case& c, const UniaxialSpec& s) {
  return uniaxial_golden_from_result(c, s, run_case(c).extra);
}

json uniaxial_golden_from_result(const Case& c, const UniaxialSpec& s, const json& res) {
  if (!res.is_object() || res.value("case", std::string()) != c.id || !res.contains("parameters"))
    throw input::InputError("--from-result: case: the result is not one of " + c.id);
  // The result may hold more seeds than the case (a scatter run): every other parameter must be
  // the case's, and the case's seeds must be among the result's. Each seed is its own task
  // sharing nothing with the others, so a seed's values do not depend on which seeds ran beside it.
  json want = s.resolved, got = res["parameters"];
  const json run_seeds = got.value("seeds", json::array());
  want.erase("seeds");
  got.erase("seeds");
  if (got != want)
    throw input::InputError("--from-result: parameters: the result was run with other "
                            "parameters than " +
                            c.file + " has now");
  std::vector<std::size_t> pick;  // index in the result's per_seed lists of each case seed
  for (auto seed : s.params.seeds) {
    std::size_t i = 0;
    while (i < run_seeds.size() && run_seeds[i] != seed)
      ++i;
    if (i == run_seeds.size())
      throw input::InputError("--from-result: seeds: the result has no seed " +
                              std::to_string(seed) + " of " + c.file);
    pick.push_back(i);
  }
  const std::size_t n = s.params.seeds.size(), m = run_seeds.size();
  json qs = json::object();
  auto add = [&](const std::string& name, const json& st) {
    // value: the mean over the case's seeds (what `check` recomputes); scatter: the sample sd
    // over every seed of the result (the more seeds, the surer the sd)
    std::vector<double> mine, all;
    for (const auto& x : st["per_seed"])
      if (x.is_number()) all.push_back(x.get<double>());
    for (auto i : pick)
      if (st["per_seed"][i].is_number()) mine.push_back(st["per_seed"][i].get<double>());
    json e;
    if (mine.size() != n) {
      e["value"] = nullptr;  // a seed without the quantity (no peak): nothing to regress
    } else {
      double mean = 0;
      for (double x : mine)
        mean += x / static_cast<double>(n);
      e["value"] = mean;
    }
    json case_values = json::array();
    for (auto i : pick)
      case_values.push_back(st["per_seed"][i]);
    if (n > 1 && all.size() > 1 && !e["value"].is_null()) {
      double mu = 0, ss = 0;
      for (double x : all)
        mu += x / static_cast<double>(all.size());
      for (double x : all)
        ss += (x - mu) * (x - mu);
      const double sd = std::sqrt(ss / static_cast<double>(all.size() - 1));
      // A code change that reshuffles the packings moves an n-seed mean by N(0, 2 sd^2 / n):
      // golden_k of those standard deviations.
      const double sd_diff = sd * std::sqrt(2.0 / static_cast<double>(n));
      e["abs_tol"] = s.golden_k * sd_diff;
      char why[600];
      std::snprintf(why, sizeof why,
                    "regression value: mean over the case's %zu seeds (per seed %s); tolerance "
                    "%g x sd sqrt(2/%zu) = %g x %.4g, sd = %.4g the sample standard deviation "
                    "over %zu seeds of the source run: the scatter of the difference of two "
                    "%zu-seed means when a change of the code reshuffles the packings (a move "
                    "larger than that is a change of the physics, not of the packing)",
                    n, case_values.dump().c_str(), s.golden_k, n, s.golden_k, sd_diff, sd,
                    all.size(), n);
      e["why"] = why;
    } else {
      e["rel_tol"] = 0.1;
      e["why"] = "regression value of one seed (" + case_values.dump() +
                 "): no scatter measured; 10 % relative, 3x the paper's repeatability COV of 3.4 %";
    }
    qs[name] = e;
  };
  add("fill_porosity", res["fill_porosity"]);
  for (const auto& e : res["flow_function"])
    for (const char* f : kGoldenFields)
      if (golden_holds(f, n)) add(std::string(f) + "@" + kpa_name(e["sigma1"].get<double>()), e[f]);
  json g;
  g["case"] = c.id;
  g["quantities"] = qs;
  g["oracle_rel_tol"] = 1e-9;
  g["produced_by"] = "./kit goldens --regenerate " + c.id;
  g["binary"] = std::string("demkit ") + build_id();
  g["scatter_seeds"] = m;
  if (n == 1)
    g["one_seed"] =
        "one seed: no scatter measured, so every quantity gets 10 % relative (3x the paper's "
        "repeatability COV of 3.4 %) and strain_at_peak has no golden: the peak's strain is the "
        "most packing-dependent quantity (COV 53 % at 16 kPa over the reduced case's 3 seeds), so "
        "a one-seed value cannot carry a tolerance that could fail for a reason";
  if (res.contains("wall_seconds"))
    g["source_run"] = {{"wall_seconds", res["wall_seconds"]},
                       {"sphere_steps", res["timing"]["sphere_steps"]}};
  return g;
}

}  // namespace demkit::cases
