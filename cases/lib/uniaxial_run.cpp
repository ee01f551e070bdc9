// A uniaxial case's run (uniaxial_case.hpp): the work folder (stamp, --resume), the tasks
// (uniaxial_jobs.hpp), and result.json assembled from the tasks' results and the spec's layout.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "cases/lib/case_file.hpp"
#include "cases/lib/runner.hpp"
#include "cases/lib/uniaxial_case.hpp"
#include "cases/lib/uniaxial_jobs.hpp"
#include "cases/lib/uniaxial_quantities.hpp"
#include "input/input_error.hpp"
#include "reference/io/atomic_file.hpp"

namespace demkit::cases {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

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
}  // namespace

UniaxialSettings& uniaxial_settings() {
  static UniaxialSettings s;
  return s;
}

json uniaxial_stamp(const Case& c, const UniaxialSpec& s) {
  return {{"case", c.id}, {"parameters", s.resolved}};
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
    const json mine = uniaxial_stamp(c, s);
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

  // Assemble the results of the tasks: the layout is the spec's (known without a system).
  const ref::protocol::UniaxialLayout& L = s.layout;
  json result;
  result["case"] = c.id;
  result["description"] = c.description;
  result["parameters"] = s.resolved;
  result["dt"] = L.dt.dt;
  result["dt_report"] = {{"pair_scale_sqrt_m_over_k2", L.dt.pair_scale},
                         {"k_pair", L.dt.k_pair},  // max(k2, kadh): dt_factor's branch
                         {"pair_scale_sqrt_m_over_k_pair", L.dt.stiff_scale},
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

}  // namespace demkit::cases
