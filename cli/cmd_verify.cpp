// demkit verify trace     --params P.json --trace T.csv [--rtol R] [--atol A] [--require-branches]
//                         [--format text|json]
// demkit verify collision --params P.json --v0 V --restitution E [--contact-time T]
//                         [--max-overlap D] [--dt DT] [--rtol R] [--format text|json]
// demkit verify plugin    LIB.so --params P.json [--paths N] [--seed S] [--rtol R] [--atol A]
//                         [--delta-scale D] [--counterexample FILE] [--format text|json]
// demkit verify plugin    LIB.so --params P.json --replay PATH.csv [--trace-out FILE] ...
//                         (both plugin forms also take --require-branches)
// demkit verify path      --print [--params P.json] [--delta-scale D]   (the standard path CSV)
// demkit verify uniaxial  --run DIR --reference DIR|RESULT.json|CASE.json [--format text|json]
//                         [--diagnose [--variant KEY=VALUE]... [--contact-verdict V.json]...]
//                         [--seeds LIST] [--out DIR]
//                         [--jobs N] [--quiet]
//                         (another code's uniaxial run, interchange format; exit 1 also when
//                         undecided; --diagnose does not change the exit code)
// Judge another implementation against the oracles (docs/validating-your-code.md).
// Exit 0 pass, 1 fail, 2 bad input (one stderr line, nothing on stdout, no file written).
#include <stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "cases/bulk/bulk_diagnose.hpp"
#include "cases/bulk/bulk_judge.hpp"
#include "cases/lib/uniaxial_case.hpp"
#include "cli/commands.hpp"
#include "input/input_error.hpp"
#include "input/json_reader.hpp"
#include "reference/io/atomic_file.hpp"
#include "verify/collision_check.hpp"
#include "verify/format.hpp"
#include "verify/fuzz.hpp"
#include "verify/judge.hpp"
#include "verify/law_input.hpp"
#include "verify/report_collision.hpp"
#include "verify/report_plugin.hpp"
#include "verify/report_trace.hpp"

namespace demkit::cli {
namespace {

struct VerifyArgs {
  std::string params, trace, format = "text", lib, replay, trace_out, counterexample;
  std::string run, reference, seeds, out;
  std::vector<std::string> variants, contact_verdicts;
  bool diagnose = false;
  double rtol = verify::Tolerance{}.rtol, atol = verify::Tolerance{}.atol_rel;
  double v0 = NAN, restitution = NAN, contact_time = NAN, max_overlap = NAN, dt = NAN;
  double delta_scale = NAN;
  std::size_t paths = 2000;
  std::uint64_t seed = 1;
  bool require_branches = false, print = false;
};

VerifyArgs& args() {
  static VerifyArgs a;
  return a;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw input::InputError(what);
}

verify::Tolerance tolerance() {
  require(std::isfinite(args().rtol) && args().rtol >= 0, "--rtol: must be a finite number >= 0");
  require(std::isfinite(args().atol) && args().atol >= 0, "--atol: must be a finite number >= 0");
  return {args().rtol, args().atol};
}

std::optional<double> positive(double x, const char* name) {
  if (std::isnan(x)) return std::nullopt;  // not given
  require(std::isfinite(x) && x > 0, std::string(name) + ": must be a finite number > 0");
  return x;
}

// An output file's folder must exist (it is not created: a mistyped path would make folders
// anywhere) and the file must not be a folder; checked before any work, so that nothing is written.
void check_output_file(const std::string& path, const char* option) {
  if (path.empty()) return;
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path dir = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : ".";
  const std::string cannot = std::string(option) + ": cannot write " + path + ": ";
  if (fs::is_directory(path, ec)) throw input::InputError(cannot + "it is a folder");
  if (!fs::is_directory(dir, ec))
    throw input::InputError(
        cannot + "the folder " + dir.string() +
        (fs::exists(dir, ec) ? " is not a folder" : " does not exist (create it first)"));
}

// Writes `text` to `path` atomically (reference/io); a failure is bad input naming the option.
void write_file(const std::string& path, const std::string& text, const char* option) {
  try {
    ref::io::write_file_atomically(path, text);
  } catch (const std::runtime_error& e) {
    throw input::InputError(std::string(option) + ": cannot write " + path + " (" + e.what() + ")");
  }
}

std::string trace_csv(const verify::Trace& tr) {
  std::string out = "t,delta,delta_dot,f_n,delta_p\n";
  char line[256];
  for (std::size_t i = 0; i < tr.rows(); ++i) {
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g\n", tr.t[i], tr.delta[i],
                  tr.delta_dot[i], tr.f_n[i], tr.delta_p.empty() ? 0.0 : tr.delta_p[i]);
    out += line;
  }
  return out;
}

int run_trace() {
  const auto tol = tolerance();
  const auto in = verify::load_law(args().params);
  const auto tr = verify::load_trace(args().trace);
  auto v = verify::judge_trace(in.law, tr, tol);
  v.require_branches = args().require_branches;
  if (args().format == "json")
    std::cout << verify::trace_verdict_json(tr.source, in.law, v).dump(1) << "\n";
  else
    std::cout << verify::trace_verdict_text("demkit verify trace", tr.source, in.law, v);
  return v.verdict() ? 0 : 1;
}

int run_collision() {
  verify::CollisionTolerance tol;
  tol.rtol = tolerance().rtol;
  const auto in = verify::load_law(args().params);
  require(in.block.mass_star > 0, args().params + ".mass_star: missing (required for a collision)");
  verify::CollisionClaim c;
  c.v0 = *positive(args().v0, "--v0");
  require(std::isfinite(args().restitution) && args().restitution >= 0,
          "--restitution: must be a finite number >= 0 (0 = the bodies stuck)");
  c.restitution = args().restitution;
  c.contact_time = positive(args().contact_time, "--contact-time");
  c.max_overlap = positive(args().max_overlap, "--max-overlap");
  c.dt = positive(args().dt, "--dt");
  const auto v = verify::judge_collision(in.law, c, tol);
  if (args().format == "json")
    std::cout << verify::collision_verdict_json(in.law, c, tol, v).dump(1) << "\n";
  else
    std::cout << verify::collision_verdict_text(in.law, c, tol, v);
  return v.pass ? 0 : 1;
}

int run_plugin() {
  verify::FuzzOptions opt;
  opt.tol = tolerance();
  // CLI11 wraps "-1" into 2^64 - 1: the upper bound catches it
  require(args().paths >= 1 && args().paths <= 10'000'000, "--paths: must be >= 1 and <= 10000000");
  opt.paths = args().paths;
  opt.seed = args().seed;
  if (auto d = positive(args().delta_scale, "--delta-scale")) opt.delta_scale = d;
  require(args().replay.empty() || args().counterexample.empty(),
          "--counterexample: not with --replay (a replay has nothing to shrink)");
  require(!args().replay.empty() || args().trace_out.empty(), "--trace-out: needs --replay");
  check_output_file(args().counterexample, "--counterexample");
  check_output_file(args().trace_out, "--trace-out");
  const auto in = verify::load_law(args().params);
  const verify::Plugin plugin(args().lib, in.block);
  if (!args().replay.empty()) {
    const auto path = verify::read_path_file(args().replay);
    const auto tr = verify::plugin_trace(plugin, path, args().replay);
    auto v = verify::judge_trace(in.law, tr, opt.tol, true, opt.delta_scale);
    v.require_branches = args().require_branches;
    // the whole path once more, ramp included (f_n on every ramp step, then f_t against the
    // stick-slip closed form); the normal rows are the trace judge's, reported there
    std::optional<verify::Mismatch> ramp_fail;
    const bool ramps = path.ramp_steps > 0 && verify::drives_ramps(plugin, in);
    if (auto m = verify::check_path(plugin, in, path, opt.tol); m && (m->on_ramp || v.pass))
      ramp_fail = m;
    const bool pass = v.verdict() && !ramp_fail;
    if (!args().trace_out.empty()) write_file(args().trace_out, trace_csv(tr), "--trace-out");
    const std::string src = args().replay + " through " + plugin.path();
    auto fail_json = [](const verify::Mismatch& m) {
      return nlohmann::json({{"step", m.step + 1},
                             {"force", m.tangential ? "f_t" : "f_n"},
                             {"branch", oracles::branch_name(m.oracle.branch)},
                             {"delta_p_plugin", m.delta_p_plugin},
                             {"f_plugin", m.f_plugin},
                             {"f_oracle", m.f_oracle},
                             {"bound", m.bound}});
    };
    if (args().format == "json") {
      auto j = verify::trace_verdict_json(src, in.law, v);
      j["verdict"] = pass ? "pass" : "fail";
      j["tangential_ramp"] =
          ramp_fail              ? fail_json(*ramp_fail)
          : path.ramp_steps == 0 ? nlohmann::json("none")
          : ramps                ? nlohmann::json("pass")
                                 : nlohmann::json(plugin.has_tangential() ? "skipped: kt = 0"
                                                                          : "skipped: not declared");
      std::cout << j.dump(1) << "\n";
    } else {
      std::string s = verify::trace_verdict_text("demkit verify plugin --replay", src, in.law, v);
      if (pass != v.verdict()) s.replace(s.find("PASS"), 4, "FAIL");
      if (ramp_fail) {
        const auto& m = *ramp_fail;
        s += std::string("  ") + (m.on_ramp ? "tangential ramp" : "path") + ": FAIL at step " +
             std::to_string(m.step + 1) + ": " + (m.tangential ? "tangential f_t" : "normal f_n") +
             " plug-in " + verify::fmt(m.f_plugin, 9) + " N, oracle " + verify::fmt(m.f_oracle, 9) +
             " N (bound " + verify::fmt(m.bound, 3) + " N), oracle branch " +
             oracles::branch_name(m.oracle.branch) + " (plug-in's delta_p " +
             verify::fmt(m.delta_p_plugin) + " m)\n";
      } else if (path.ramp_steps > 0) {
        s += ramps ? "  tangential ramp: " + std::to_string(path.ramp_steps) +
                         " steps ok (f_n and f_t)\n"
                   : std::string("  tangential ramp: skipped (") +
                         (plugin.has_tangential() ? "kt = 0" : "tangential: not declared") + ")\n";
      }
      std::cout << s;
    }
    return pass ? 0 : 1;
  }
  auto r = verify::fuzz_plugin(plugin, in, opt);
  r.require_branches = args().require_branches;
  if (r.minimal && !args().counterexample.empty())
    write_file(args().counterexample, verify::path_csv(r.minimal->path), "--counterexample");
  if (args().format == "json")
    std::cout << verify::plugin_verdict_json(plugin, in, opt, r).dump(1) << "\n";
  else
    std::cout << verify::plugin_verdict_text(plugin, in, opt, r);
  return r.verdict() ? 0 : 1;
}

int run_path() {
  require(args().print, "verify path: --print: required (writes the standard path CSV to stdout)");
  const auto ds = positive(args().delta_scale, "--delta-scale");
  const oracles::Law law =
      args().params.empty() ? oracles::Law{} : verify::load_law(args().params).law;
  std::cout << verify::path_csv(verify::standard_path(verify::path_scale(law, ds)));
  return 0;
}

// --seeds "13,14,15": distinct non-negative integers.
std::vector<std::uint64_t> seed_list(const std::string& text) {
  std::vector<std::uint64_t> v;
  std::size_t at = 0;
  const std::string rule = "--seeds: must be a comma-separated list of distinct non-negative "
                           "integers (got '" +
                           text + "')";
  while (at <= text.size()) {
    const std::size_t end = std::min(text.find(',', at), text.size());
    const std::string item = text.substr(at, end - at);
    if (item.empty() || item.size() > 18 ||
        item.find_first_not_of("0123456789") != std::string::npos)
      throw input::InputError(rule);
    const std::uint64_t x = std::stoull(item);
    if (std::find(v.begin(), v.end(), x) != v.end()) throw input::InputError(rule);
    v.push_back(x);
    at = end + 1;
  }
  return v;
}

// A folder the kit runs' outputs go to: created when missing (its parent must exist).
void check_output_dir(const std::string& path, const char* option) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path p = fs::absolute(path, ec);
  const std::string cannot = std::string(option) + ": cannot write " + path + ": ";
  if (fs::exists(p, ec) && !fs::is_directory(p, ec))
    throw input::InputError(cannot + "not a folder");
  if (!fs::exists(p, ec) && !fs::is_directory(p.parent_path(), ec))
    throw input::InputError(cannot + "the folder " + p.parent_path().string() +
                            " does not exist (create it first)");
}

// A temporary folder removed at the end (the kit runs' case files when --out is not given).
struct TempDir {
  std::string path;
  TempDir() {
    std::string t = (std::filesystem::temp_directory_path() / "demkit-diagnose-XXXXXX").string();
    if (!mkdtemp(t.data())) throw std::runtime_error("cannot create a temporary folder");
    path = t;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

// The other code's run (interchange format) against a kit result.json, a kit case it runs, or
// another run, all measured by the kit's measurement; exit 0 agree, 1 deviate or undecided.
// --diagnose: where it deviates, the kit case in the run's declared variants (information: the
// exit code stays the reference comparison's).
int run_uniaxial() {
  namespace bk = cases::bulk;
  namespace fs = std::filesystem;
  const auto& a = args();
  const bk::BulkRun run = bk::read_bulk_run(a.run);
  const std::string& ref = a.reference;
  std::error_code ec;
  enum { other_run, result_file, case_file } kind = result_file;
  std::string file = ref;
  nlohmann::json ref_json;
  if (fs::is_directory(ref, ec) && fs::exists(fs::path(ref) / "run.json")) {
    kind = other_run;
  } else {
    if (fs::is_directory(ref, ec)) file = (fs::path(ref) / "result.json").string();
    if (!fs::exists(file, ec))
      throw input::InputError("--reference: " + file +
                              ": missing (a kit result.json, a kit case file, or a folder with "
                              "run.json or result.json)");
    ref_json = input::load_json_file(file);
    if (ref_json.is_object() && ref_json.contains("kind")) kind = case_file;
  }
  const bool diagnose = a.diagnose;
  if (diagnose && kind == other_run)
    throw input::InputError("--diagnose: --reference " + ref +
                            " is a run in the interchange format, not a kit case: the kit has "
                            "nothing to run the variants from (give a kit case file or a kit "
                            "result.json)");
  const bool kit_runs = diagnose || kind == case_file;
  require(a.variants.empty() || diagnose, "--variant: needs --diagnose");
  require(a.contact_verdicts.empty() || diagnose, "--contact-verdict: needs --diagnose");
  require(a.seeds.empty() || kit_runs,
          "--seeds: only for kit runs (--diagnose, or a --reference case file)");
  require(a.out.empty() || kit_runs,
          "--out: only for kit runs (--diagnose, or a --reference case file)");
  if (!kit_runs) {
    bk::Side theirs, ours;
    if (kind == other_run) {
      ours = bk::side_from_run(bk::read_bulk_run(ref), bk::MeasureSettings{});
      theirs = bk::side_from_run(run, bk::MeasureSettings{});
    } else {
      ours = bk::side_from_result(ref_json, file);
      theirs = bk::side_from_run(run, bk::settings_from_result(ref_json));
    }
    const bk::Judgement j = bk::judge(theirs, ours);
    if (a.format == "json")
      std::cout << bk::judgement_json(j).dump(1) << "\n";
    else
      std::cout << bk::judgement_text(j);
    return j.verdict == "agree" ? 0 : 1;
  }

  // Kit runs: every case file written and checked before anything runs.
  const bk::ReferenceCase rc = kind == case_file ? bk::reference_case_from_file(file)
                                                 : bk::reference_case_from_result(ref_json, file);
  const std::vector<std::uint64_t> seeds = a.seeds.empty() ? run.seeds : seed_list(a.seeds);
  bk::Diagnosis d;
  d.seeds = seeds;
  d.sigma1 = run.sigma1;
  d.reference_case = rc.id + " (" + rc.source + ")";
  if (diagnose) {
    d.differences = bk::declared_differences(run.law, rc.law);
    for (const auto& v : a.variants)
      d.differences.push_back(bk::parse_variant(v, rc.law));
    for (const auto& f : a.contact_verdicts) {
      const auto cv = bk::contact_variants(input::load_json_file(f), f, run.law, rc.law);
      for (const auto& x : cv.differences) {
        bool dup = false;  // already declared or named
        for (const auto& y : d.differences)
          dup = dup || (y.key == x.key && y.run == x.run);
        if (!dup) d.differences.push_back(x);
      }
      d.notes.insert(d.notes.end(), cv.notes.begin(), cv.notes.end());
    }
  }
  const std::vector<bk::Variant> variants =
      diagnose ? bk::variants_of(d.differences) : std::vector<bk::Variant>{};
  if (!a.out.empty()) check_output_dir(a.out, "--out");
  std::optional<TempDir> tmp;
  if (a.out.empty()) tmp.emplace();
  const std::string dir = a.out.empty() ? tmp->path : a.out;
  const bool made_out = !a.out.empty() && !fs::exists(a.out, ec);
  if (!a.out.empty()) fs::create_directories(dir);
  d.out = a.out;
  std::vector<bk::KitRun> runs;
  try {
    runs =
        bk::plan_kit_runs(rc, variants, kind == case_file, dir, !a.out.empty(), seeds, run.sigma1);
  } catch (const input::InputError&) {  // a case the kit refuses: nothing left behind
    if (made_out) fs::remove_all(a.out, ec);
    throw;
  }
  auto label = [](const bk::KitRun& k) {
    return k.out.empty() ? "kit run (not kept)" : k.out + "/result.json";
  };
  // a kit run's side, named by the reference case and the variant (its file says "<folder>/case")
  auto kit_side = [&](const bk::KitRun& k) {
    nlohmann::json r = k.result;
    r["case"] = k.variant.switched.empty() ? rc.id : rc.id + " with " + k.variant.name;
    return bk::side_from_result(r, label(k));
  };
  bk::Side theirs, ours;
  if (kind == case_file) {
    bk::KitRun& r = runs.front();
    bk::run_kit_case(r, false);  // the reference itself: its failure is the command's
    ours = kit_side(r);
    theirs = bk::side_from_run(run, bk::settings_from_result(r.result));
    runs.erase(runs.begin());
  } else {
    ours = bk::side_from_result(ref_json, file);
    theirs = bk::side_from_run(run, bk::settings_from_result(ref_json));
  }
  const bk::Judgement j = bk::judge(theirs, ours);
  if (diagnose) {
    d.deviating = bk::deviating(j);
    if (d.deviating.empty()) {
      for (const auto& k : runs)  // planned, never run: only their case files
        fs::remove_all(fs::path(k.case_file).parent_path(), ec);
      runs.clear();
    }
    if (!runs.empty())
      for (const auto& c : bk::cost_notes(rc, variants))
        d.notes.push_back(c);
    const std::size_t n = runs.size();
    for (std::size_t i = 0; i < n; ++i) {
      bk::KitRun& k = runs[i];
      if (!cases::uniaxial_settings().quiet)
        std::cerr << "demkit: diagnosis: kit run " << i + 1 << "/" << n << ": " << k.variant.name
                  << "\n";
      bk::run_kit_case(k, true);
      if (k.ran) k.j = bk::judge(theirs, kit_side(k));
    }
    d.runs = std::move(runs);
    bk::conclude(d);
  }
  if (a.format == "json") {
    nlohmann::json out = bk::judgement_json(j);
    if (diagnose) out["diagnosis"] = bk::diagnosis_json(d);
    std::cout << out.dump(1) << "\n";
  } else {
    std::cout << bk::judgement_text(j) << (diagnose ? bk::diagnosis_text(d, j) : "");
  }
  return j.verdict == "agree" ? 0 : 1;
}

void add_common(CLI::App* c, bool tolerances) {
  auto& a = args();
  c->add_option("--params", a.params, "contact-law block (SPEC §9 [+ mass_star])")->required();
  if (tolerances) {
    c->add_option("--rtol", a.rtol, "relative force tolerance (default 1e-6)");
    c->add_option("--atol", a.atol,
                  "absolute force tolerance as a fraction of the force level (default 1e-6)");
  }
  c->add_option("--format", a.format, "text (default) or json")
      ->check(CLI::IsMember({"text", "json"}));
}

}  // namespace

void add_verify_commands(CLI::App& app, Action& action) {
  auto& a = args();
  auto* verify =
      app.add_subcommand("verify", "Judge another EEPA implementation against the oracles");
  verify->require_subcommand(1);

  auto* trace = verify->add_subcommand("trace", "Judge a force trace t,delta,delta_dot,f_n");
  add_common(trace, true);
  trace->add_flag("--require-branches", a.require_branches,
                  "fail when the rows miss a branch of the standard path");
  trace
      ->add_option("--trace", a.trace, "CSV with columns t,delta,delta_dot,f_n[,f_hys,delta_p,...]")
      ->required();
  trace->callback([&action] { action = run_trace; });

  auto* col = verify->add_subcommand("collision", "Judge a head-on collision result");
  add_common(col, false);
  col->add_option("--v0", a.v0, "approach speed at first touch, m/s")->required();
  col->add_option("--restitution", a.restitution, "the code's restitution (0 = stuck)")->required();
  col->add_option("--contact-time", a.contact_time, "the code's contact time, s");
  col->add_option("--max-overlap", a.max_overlap, "the code's largest overlap, m");
  col->add_option("--dt", a.dt, "the code's time step, s (widens the tolerance by C Omega dt)");
  col->add_option("--rtol", a.rtol, "relative tolerance without the dt term (default 1e-6)");
  col->callback([&action] { action = run_collision; });

  auto* plug =
      verify->add_subcommand("plugin", "Drive a contact plug-in (include/demkit/contact_plugin.h)");
  plug->add_option("lib", a.lib, "the plug-in shared library")->required();
  add_common(plug, true);
  // checked as text: CLI11 would wrap "-3" into a huge unsigned seed
  plug->add_option("--paths", a.paths, "number of random paths (default 2000)");
  plug->add_option("--seed", a.seed, "random seed (default 1)")->check(CLI::NonNegativeNumber);
  plug->add_option("--delta-scale", a.delta_scale, "overlap scale of the random paths, m");
  plug->add_option("--counterexample", a.counterexample,
                   "write the minimal failing path here (CSV)");
  plug->add_option("--replay", a.replay,
                   "instead: drive the plug-in along this path CSV (t,delta[,delta_dot][,v_t])");
  plug->add_option("--trace-out", a.trace_out,
                   "with --replay: write the plug-in's trace here (CSV)");
  plug->add_flag("--require-branches", a.require_branches,
                 "fail when the paths miss a branch of the standard path");
  plug->callback([&action] { action = run_plugin; });

  auto* path = verify->add_subcommand("path", "The standard path (t,delta,delta_dot,v_t)");
  path->add_flag("--print", a.print, "write the standard path CSV to stdout");
  path->add_option("--params", a.params, "contact-law block: the path's scale delta_c and dt");
  path->add_option("--delta-scale", a.delta_scale, "overlap scale delta_c, m");
  path->callback([&action] { action = run_path; });

  auto* uni = verify->add_subcommand(
      "uniaxial", "Judge another code's uniaxial run (interchange format) at the bulk level");
  uni->add_option("--run", a.run, "folder of the run: run.json + seed<S>/sigma<K>kPa/*.csv")
      ->required();
  uni->add_option("--reference", a.reference,
                  "a kit result.json (or its folder), a kit uniaxial case file (the kit runs "
                  "it), or another run's folder")
      ->required();
  uni->add_option("--format", a.format, "text (default) or json")
      ->check(CLI::IsMember({"text", "json"}));
  uni->add_flag("--diagnose", a.diagnose,
                "where the verdict is deviate: run the kit case in the run's declared variants "
                "and say which removes the deviation");
  uni->add_option("--variant", a.variants,
                  "with --diagnose: a variant to try besides the declared ones, KEY=VALUE (SPEC "
                  "§9 law key; repeatable)");
  uni->add_option("--contact-verdict", a.contact_verdicts,
                  "with --diagnose: a contact-level verdict (verify trace|plugin --format json) "
                  "whose cause gives variants to try (repeatable)");
  uni->add_option("--seeds", a.seeds, "kit runs: seeds, comma-separated (default: the run's)");
  uni->add_option("--out", a.out, "kit runs: keep their cases and outputs in DIR/<variant>/");
  add_uniaxial_options(uni);
  uni->callback([&action] { action = run_uniaxial; });
}

}  // namespace demkit::cli
