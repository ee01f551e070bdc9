#include "cases/lib/uniaxial_tasks.hpp"

#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "input/input_error.hpp"
#include "input/json_reader.hpp"
#include "reference/io/atomic_file.hpp"
#include "reference/io/csv_series.hpp"
#include "reference/io/vtk.hpp"
#include "reference/protocol/uniaxial.hpp"

namespace demkit::cases::uniaxial {
namespace fs = std::filesystem;
using nlohmann::json;
using namespace ref::protocol;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string kpa(double sigma) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", sigma / 1000);
  return b;
}

const std::vector<std::string>& curve_columns() {
  static const std::vector<std::string> c = {"stage",
                                             "t",
                                             "step",
                                             "H",
                                             "eps_a",
                                             "sigma_a",
                                             "eta",
                                             "Z",
                                             "f_at",
                                             "tensile_contacts",
                                             "F_top",
                                             "F_bottom",
                                             "F_side",
                                             "kinetic_energy",
                                             "potential_energy",
                                             "inertial_number"};
  return c;
}

// The double members of a CurveRow in CSV column order, "stage" and "step" left out: t is column
// 1, the others columns 3, 4, ... (one table for writing the rows and for reading them back).
constexpr double CurveRow::*kRowDoubles[] = {
    &CurveRow::t,      &CurveRow::H,    &CurveRow::eps_a,   &CurveRow::sigma_a, &CurveRow::eta,
    &CurveRow::Z,      &CurveRow::f_at, &CurveRow::tensile, &CurveRow::F_top,   &CurveRow::F_bottom,
    &CurveRow::F_side, &CurveRow::ke,   &CurveRow::pe,      &CurveRow::inertial};

std::vector<double> curve_values(const CurveRow& r) {
  std::vector<double> v = {static_cast<double>(static_cast<int>(r.stage)), r.t,
                           static_cast<double>(r.step)};
  for (std::size_t k = 1; k < std::size(kRowDoubles); ++k)
    v.push_back(r.*kRowDoubles[k]);
  return v;
}

void write_curve(const std::string& path, const std::vector<CurveRow>& rows) {
  ref::io::CsvSeries csv(path, curve_columns());
  for (const auto& r : rows)
    csv.row(curve_values(r));
  csv.finish();
}

// Curve rows in a path-state file: each value as its bit pattern (a JSON number cannot hold
// NaN, and the resumed run must write the same CSV text, sign of NaN included).
json rows_json(const std::vector<CurveRow>& rows) {
  json a = json::array();
  for (const auto& r : rows) {
    json v = json::array();
    for (double x : curve_values(r))
      v.push_back(std::bit_cast<std::uint64_t>(x));
    a.push_back(std::move(v));
  }
  return a;
}

std::vector<CurveRow> rows_from_json(const json& a) {
  std::vector<CurveRow> rows;
  for (const auto& v : a) {
    if (!v.is_array() || v.size() != curve_columns().size())
      throw input::InputError("--resume: a curve row of the path state has " +
                              std::to_string(v.size()) + " values, not " +
                              std::to_string(curve_columns().size()));
    std::vector<double> x;
    for (const auto& e : v)
      x.push_back(std::bit_cast<double>(e.get<std::uint64_t>()));
    CurveRow r;
    r.stage = static_cast<Stage>(static_cast<int>(x[0]));
    r.step = static_cast<std::uint64_t>(x[2]);
    r.t = x[1];
    for (std::size_t k = 1; k < std::size(kRowDoubles); ++k)
      r.*kRowDoubles[k] = x[k + 2];
    if (std::memcmp(curve_values(r).data(), x.data(), x.size() * sizeof(double)) != 0)
      throw std::runtime_error("resume: a curve row of the path state does not round-trip");
    rows.push_back(r);
  }
  return rows;
}

// Progress lines on stderr, at most one every 5 s of wall time.
struct Progress {
  std::string label;
  bool quiet = false;
  double dt = 0;
  Clock::time_point start = Clock::now(), last = Clock::now();
  std::uint64_t last_steps = 0;
  double stage_estimate = 0;  // s of simulated time the stage is expected to take (0: unknown)
  void operator()(Stage s, double t_stage, std::uint64_t steps) {
    if (quiet) return;
    const auto now = Clock::now();
    const double since = std::chrono::duration<double>(now - last).count();
    if (since < 5) return;
    if (steps < last_steps) last_steps = 0;  // a new stage counts from 0
    const double rate = static_cast<double>(steps - std::min(steps, last_steps)) / since;
    last = now;
    last_steps = steps;
    std::ostringstream o;
    o.precision(3);
    o << "[" << label << "] " << to_string(s) << " t = " << t_stage << " s simulated, "
      << std::lround(rate) << " steps/s";
    if (stage_estimate > t_stage && rate > 0)
      o << ", stage ETA ~" << std::lround((stage_estimate - t_stage) / dt / rate) << " s";
    std::cerr << o.str() << "\n";
  }
};

json checks_json(const std::vector<BalanceCheck>& v) {
  json a = json::array();
  for (const auto& c : v)
    a.push_back({{"moment", c.moment},
                 {"t", c.t},
                 {"residual", c.residual},
                 {"scale", c.scale},
                 {"pass", c.pass},
                 {"quasi_static", c.quasi_static},
                 {"ke_pe", c.ke_pe}});
  return a;
}

json branch_json(const BranchResult& b) {
  return {{"sigma1", b.sigma1},
          {"sigma_cross", b.sigma_cross},
          {"sigma_u", b.sigma_u},
          {"strain_at_peak", b.strain_at_peak},
          {"peak_reached", b.peak_reached},
          {"stop_reason", b.stop_reason},
          {"porosity_c", b.porosity_c},
          {"H_c", b.H_c},
          {"H_sigma1", b.H_sigma1},
          {"H_eta_f", b.H_eta_f},
          {"fill_porosity", b.eta_f},
          {"fill_porosity_alt", b.eta_f_alt},
          {"Z_peak", b.Z_peak},
          {"f_atp", b.f_atp},
          {"bulk_plasticity", b.bulk_plasticity},
          {"rumpf", b.rumpf},
          {"rumpf_x", b.rumpf_x},
          {"inertial_number_max", b.inertial_number_max},
          {"H_unconfined_contact", b.H_unconfined_contact},
          {"t_peak", b.t_peak},
          {"branch_steps", b.steps}};
}

void write_json(const std::string& path, const json& j) {
  ref::io::write_file_atomically(path, j.dump(1) + "\n");
}

void save_checkpoint(const UniaxialTest& t, const std::string& path) {
  ref::io::AtomicFile f(path);
  t.save(f.stream());
  f.commit();
}

// A checkpoint the run wrote itself that does not load is a defect (internal error); one found by
// --resume in a work directory may have been damaged or replaced by hand: bad input (exit 2).
void load_checkpoint(UniaxialTest& t, const std::string& path, bool resume) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read checkpoint " + path);
  try {
    t.restore(in);
  } catch (const std::runtime_error& e) {
    if (!resume) throw;
    throw input::InputError("--resume: " + path + ": " + e.what() +
                            " (run without --resume to start afresh)");
  }
}

// Hooks that collect the rows and write VTK snapshots at the end of every stage.
struct Recorder {
  const UniaxialSpec& spec;
  const TaskContext& ctx;
  std::string dir;  // output directory of the current stage's snapshot ("" = none)
  std::vector<CurveRow> rows;
  Progress progress;
  Hooks hooks() {
    Hooks h;
    h.row = [this](const CurveRow& r) { rows.push_back(r); };
    h.stage_end = [this](Stage s, const ref::Solver& S) {
      if (ctx.out.empty() || !spec.vtk || dir.empty()) return;
      ref::io::write_vtk_spheres(
          (fs::path(ctx.out) / dir / "vtk" / (std::string(to_string(s)) + ".vtk")).string(),
          S.system(), S.time(), S.steps());
    };
    h.progress = [this](Stage s, double t, std::uint64_t n) { progress(s, t, n); };
    return h;
  }
  void write(const std::string& rel, std::size_t from = 0) {
    if (ctx.out.empty()) return;
    write_curve((fs::path(ctx.out) / rel).string(),
                std::vector<CurveRow>(rows.begin() + static_cast<long>(from), rows.end()));
  }
};

std::uint64_t sphere_steps(const UniaxialTest& t, std::uint64_t steps) {
  return steps * t.layout().spheres;
}

}  // namespace

std::string checkpoint_file(const TaskContext& ctx, std::uint64_t seed, int level) {
  return (fs::path(ctx.work) / ("seed" + std::to_string(seed)) /
          (level < 0 ? std::string("fill.ckpt") : "level" + std::to_string(level) + ".ckpt"))
      .string();
}
std::string path_result_file(const TaskContext& ctx, std::uint64_t seed) {
  return (fs::path(ctx.work) / ("seed" + std::to_string(seed)) / "path.json").string();
}
std::string level_result_file(const TaskContext& ctx, std::uint64_t seed, int level) {
  return (fs::path(ctx.work) / ("seed" + std::to_string(seed)) /
          ("level" + std::to_string(level) + ".json"))
      .string();
}
std::string path_state_file(const TaskContext& ctx, std::uint64_t seed, int level) {
  return (fs::path(ctx.work) / ("seed" + std::to_string(seed)) /
          (level < 0 ? std::string("fill.state.json")
                     : "level" + std::to_string(level) + ".state.json"))
      .string();
}
std::string seed_dir(std::uint64_t seed) {
  return "seed" + std::to_string(seed);
}
std::string level_dir(std::uint64_t seed, double sigma1) {
  return seed_dir(seed) + "/sigma" + kpa(sigma1) + "kPa";
}

void run_path_task(const UniaxialSpec& s, std::uint64_t seed, const TaskContext& ctx) {
  const auto t0 = Clock::now();
  const auto& p = s.params;
  const int n_levels = static_cast<int>(p.sigma1.size());
  Recorder rec{s, ctx, seed_dir(seed), {}, {}};
  rec.progress.label = "seed " + std::to_string(seed) + (s.branching ? " path" : " fill");
  rec.progress.quiet = ctx.quiet;
  UniaxialTest t(p, seed, rec.hooks());
  rec.progress.dt = t.layout().dt.dt;
  json r;
  r["seed"] = seed;
  std::uint64_t fill_steps = 0;
  json levels = json::array(), balance_before = json::array();
  double wall_before = 0;
  // A resumable point: the state file first, then the checkpoint (renamed into place last).
  auto checkpoint_here = [&](int level) {
    json st;
    st["fill"] = r["fill"];
    st["fill_steps"] = fill_steps;
    st["levels"] = levels;
    st["balance"] = balance_before;
    for (const auto& c : checks_json(t.balance_checks()))
      st["balance"].push_back(c);
    st["steps"] = t.solver().steps();
    st["wall_seconds"] = wall_before + seconds_since(t0);
    st["rows"] = rows_json(rec.rows);
    write_json(path_state_file(ctx, seed, level), st);
    save_checkpoint(t, checkpoint_file(ctx, seed, level));
  };
  int from = -2;  // the checkpoint resumed from (-1 the fill's), -2: none
  if (ctx.resume)
    for (int i = s.branching ? n_levels - 1 : -1; i >= -1 && from == -2; --i)
      if (fs::exists(checkpoint_file(ctx, seed, i)) && fs::exists(path_state_file(ctx, seed, i)))
        from = i;
  if (from == -2) {
    rec.progress.stage_estimate = 2 * std::sqrt(2 * t.layout().rain_top / p.gravity) + 0.05;
    const FillResult f = t.fill();
    rec.write(seed_dir(seed) + "/fill.csv");
    // the layout (rain_top, mould_top, ...) is in result.json's geometry
    r["fill"] = {{"time", f.time},       {"Z", f.Z},
                 {"ke_pe", f.ke_pe},     {"z_change", f.z_change},
                 {"highest", f.highest}, {"steps", f.steps}};
    fill_steps = t.solver().steps();
    rec.rows.clear();
    checkpoint_here(-1);
    from = -1;
  } else {
    const std::string ck = checkpoint_file(ctx, seed, from), sf = path_state_file(ctx, seed, from);
    load_checkpoint(t, ck, ctx.resume);
    const json st = input::load_json_file(sf);
    if (st.value("steps", std::uint64_t{0}) != t.solver().steps())
      throw input::InputError("--resume: " + sf + " is not the state of " + ck + " (step " +
                              st.value("steps", json(nullptr)).dump() + " against the " +
                              "checkpoint's " + std::to_string(t.solver().steps()) + ")");
    r["fill"] = st.at("fill");
    fill_steps = st.at("fill_steps").get<std::uint64_t>();
    levels = st.at("levels");
    balance_before = st.at("balance");
    wall_before = st.at("wall_seconds").get<double>();
    rec.rows = rows_from_json(st.at("rows"));
    if (!ctx.quiet)
      std::cerr << "[" << rec.progress.label << "] resumed from " << ck << " (step "
                << t.solver().steps() << ")\n";
  }
  if (s.branching) {
    rec.progress.stage_estimate = 0;
    for (int i = from + 1; i < n_levels; ++i) {
      const double sigma1 = p.sigma1[static_cast<std::size_t>(i)];
      rec.dir = level_dir(seed, sigma1);
      rec.progress.label = "seed " + std::to_string(seed) + " path to " + kpa(sigma1) + " kPa";
      t.load_to(sigma1);
      rec.write(rec.dir + "/confined.csv");
      const auto& L = t.loading();
      levels.push_back({{"sigma1", sigma1},
                        {"sigma_cross", L.sigma_cross},
                        {"H_sigma1", L.H_sigma1},
                        {"eps_sigma1", L.eps_sigma1},
                        {"t_sigma1", L.t_sigma1},
                        {"steps", t.solver().steps()}});
      checkpoint_here(i);
    }
    const auto& L = t.loading();
    r["fill_porosity"] = L.have_eta_f ? json(L.eta_f) : json(nullptr);
    r["fill_porosity_alt"] = L.have_eta_f_alt ? json(L.eta_f_alt) : json(nullptr);
    r["H_contact"] = L.H_contact;
  }
  r["levels"] = levels;
  r["fill_steps"] = fill_steps;
  r["steps"] = t.solver().steps();
  r["sphere_steps"] = sphere_steps(t, t.solver().steps());
  r["spheres"] = t.layout().spheres;
  r["wall_seconds"] = wall_before + seconds_since(t0);
  r["balance"] = balance_before;
  for (const auto& c : checks_json(t.balance_checks()))
    r["balance"].push_back(c);
  write_json(path_result_file(ctx, seed), r);
}

void run_level_task(const UniaxialSpec& s, std::uint64_t seed, int level, const TaskContext& ctx) {
  const auto t0 = Clock::now();
  const auto& p = s.params;
  const double sigma1 = p.sigma1.at(static_cast<std::size_t>(level));
  Recorder rec{s, ctx, level_dir(seed, sigma1), {}, {}};
  rec.progress.label = "seed " + std::to_string(seed) + " sigma1 " + kpa(sigma1) + " kPa";
  rec.progress.quiet = ctx.quiet;
  UniaxialTest t(p, seed, rec.hooks());
  rec.progress.dt = t.layout().dt.dt;
  json r;
  std::uint64_t loading_steps = 0;
  if (s.branching) {
    load_checkpoint(t, checkpoint_file(ctx, seed, level), ctx.resume);
  } else {
    load_checkpoint(t, checkpoint_file(ctx, seed, -1), ctx.resume);
    const std::uint64_t st0 = t.solver().steps();
    t.load_to(sigma1);
    loading_steps = t.solver().steps() - st0;
    rec.write(rec.dir + "/confined.csv");
    rec.rows.clear();
  }
  const auto& L = t.loading();
  r["H_contact"] = L.H_contact;
  r["t_sigma1"] = L.t_sigma1;
  r["eps_sigma1"] = L.eps_sigma1;
  const std::uint64_t steps0 = t.solver().steps();
  rec.progress.stage_estimate = 0;
  const BranchResult b = t.branch();
  // rows: unloading, then relax + unconfined
  std::size_t split = 0;
  while (split < rec.rows.size() && rec.rows[split].stage == Stage::unloading)
    ++split;
  if (!ctx.out.empty()) {
    write_curve(
        (fs::path(ctx.out) / rec.dir / "unloading.csv").string(),
        std::vector<CurveRow>(rec.rows.begin(), rec.rows.begin() + static_cast<long>(split)));
    rec.write(rec.dir + "/unconfined.csv", split);
  }
  r.update(branch_json(b));
  r["seed"] = seed;
  r["level"] = level;
  r["loading_steps"] = loading_steps;
  r["steps"] = loading_steps + (t.solver().steps() - steps0);
  r["sphere_steps"] = sphere_steps(t, loading_steps + (t.solver().steps() - steps0));
  r["wall_seconds"] = seconds_since(t0);
  r["balance"] = checks_json(t.balance_checks());
  write_json(level_result_file(ctx, seed, level), r);
}

}  // namespace demkit::cases::uniaxial
