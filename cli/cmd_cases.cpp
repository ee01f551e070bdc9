// Case commands:
//   demkit check CASE.json...                 run, compare with the golden (exit 0 pass, 1 fail, 2 bad input)
//   demkit run CASE.json [--out DIR]           run, print the quantities (JSON); --out also writes files
//                                             (scene cases: the scene's CSV/VTK outputs in DIR/<case>/)
//   demkit goldens --regenerate CASE... [--cases DIR] | --all   recompute goldens, print the diff
//   demkit report --cases DIR --out DIR        run everything with convergence studies (for ./kit run);
//                                             scene cases are run once each ("scene_cases" in summary.json)
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cases/lib/adapters.hpp"
#include "cases/lib/golden.hpp"
#include "cli/commands.hpp"
#include "demkit/oracles/collision.hpp"
#include "reference/single/two_body.hpp"
#include "input/json_reader.hpp"

namespace demkit::cli {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Writes next to the target and renames: no half-written output on failure.
void write_atomically(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  const fs::path tmp = p.string() + ".tmp";
  {
    std::ofstream o(tmp);
    o << text;
    if (!o) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, p);
}

json quantities_json(const cases::CaseResult& r) {
  json q = json::object();
  for (const auto& x : r.quantities) q[x.name] = {{"reference", x.reference}, {"oracle", x.oracle}};
  return q;
}

// Case files below root (not goldens). group: only files directly in a directory of that name
// ("single" for the report); empty: every group (single, assembly, ...).
std::vector<std::string> find_cases(const fs::path& root, const std::string& group = "single") {
  std::vector<std::string> files;
  if (!fs::is_directory(root)) throw input::InputError(root.string() + ": not a directory");
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const auto name = e.path().filename().string();
    if (e.is_regular_file() && e.path().extension() == ".json" && name.find(".golden.") == std::string::npos &&
        (group.empty() || e.path().parent_path().filename() == group))
      files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string resolve_case(const std::string& arg, const std::string& root) {
  if (fs::exists(arg) && fs::is_regular_file(arg)) return arg;
  const fs::path p = fs::path(root) / (arg + ".json");
  if (fs::exists(p)) return p.string();
  throw input::InputError(arg + ": no such case (looked for " + p.string() + ")");
}

std::string loop_csv(const cases::CaseResult& r) {
  std::string s = "source,x,y\n";
  char line[128];
  for (const auto& p : r.reference_loop) {
    std::snprintf(line, sizeof line, "reference,%.10g,%.10g\n", p[0], p[1]);
    s += line;
  }
  for (const auto& p : r.oracle_loop) {
    std::snprintf(line, sizeof line, "oracle,%.10g,%.10g\n", p[0], p[1]);
    s += line;
  }
  return s;
}

int check(const std::vector<std::string>& files) {
  bool all = true;
  for (const auto& f : files) {
    const auto c = cases::load_case(f);
    if (!fs::exists(c.golden_file()))
      throw input::InputError(c.golden_file() + ": missing golden (create it with ./kit goldens --regenerate " + c.id + ")");
    const auto g = input::load_json_file(c.golden_file());
    const auto r = cases::run_case(c);
    for (const auto& w : r.warnings) std::cerr << "demkit: warning: " << w << "\n";
    const auto rep = cases::compare_with_golden(c, r, g);
    for (const auto& l : rep.lines) std::cout << (l.pass ? "PASS " : "FAIL ") << l.text << "\n";
    std::cout << (rep.pass ? "PASS " : "FAIL ") << c.id;
    if (r.steps) std::cout << " (" << r.steps << " steps, " << r.seconds << " s)";
    std::cout << "\n";
    all = all && rep.pass;
  }
  return all ? 0 : 1;
}

// Restitution against e for both limit_force settings (SPEC §1): plastic k2/k1 = 3.5, no adhesion.
json restitution_sweep(std::string& csv) {
  csv = "k2,e,limit_force,oracle,reference\n";
  json rows = json::array();
  for (double k2 : {1000.0, 3500.0}) {
    for (int i = 1; i <= 20; ++i) {
      const double e = i / 20.0;
      for (bool lf : {false, true}) {
        input::LawBlock b;
        b.k1 = 1000;
        b.k2 = k2;
        b.e = e;
        b.kt = 2.0 / 7.0 * 1000;
        b.limit_force = lf;
        const double m = 2.618e-6, v0 = 0.1;
        const auto o = oracles::collide(cases::to_oracle(b, m), v0);
        ref::CollisionSetup cs;
        cs.mass_star = m;
        cs.v0 = v0;
        cs.dt = 0.01 * std::sqrt(m / k2);
        const auto r = ref::collide_eepa(ref::make_eepa_coeffs(cases::to_reference(b)), cs);
        const double ro = o.stuck ? 0.0 : o.restitution, rr = r.stuck ? 0.0 : r.restitution;
        char line[160];
        std::snprintf(line, sizeof line, "%g,%g,%d,%.10g,%.10g\n", k2, e, lf ? 1 : 0, ro, rr);
        csv += line;
        rows.push_back({{"k2", k2}, {"e", e}, {"limit_force", lf}, {"oracle", ro}, {"reference", rr}});
      }
    }
  }
  return rows;
}

int report(const std::string& root, const std::string& out_dir) {
  const fs::path out(out_dir);
  json summary;
  summary["cases"] = json::array();
  const std::vector<double> factors = {0.3, 0.1, 0.03, 0.01};
  summary["dt_factors"] = factors;
  int failed = 0;
  const auto files = find_cases(fs::path(root) / "single");
  for (const auto& f : files) {
    const auto c = cases::load_case(f);
    cases::RunOptions o;
    o.want_loops = true;
    const auto r = cases::run_case(c, o);
    json entry;
    entry["id"] = c.id;
    entry["kind"] = c.kind;
    entry["description"] = c.description;
    entry["quantities"] = quantities_json(r);
    bool pass = false;
    if (fs::exists(c.golden_file())) {
      const auto rep = cases::compare_with_golden(c, cases::run_case(c), input::load_json_file(c.golden_file()));
      pass = rep.pass;
      json lines = json::array();
      for (const auto& l : rep.lines) lines.push_back(l.text);
      entry["check"] = lines;
    }
    entry["pass"] = pass;
    failed += pass ? 0 : 1;
    if (cases::has_time_step(c)) {
      const auto pts = cases::convergence_study(c, factors);
      json conv = json::array();
      for (std::size_t i = 0; i < pts.size(); ++i) {
        json p;
        p["dt_factor"] = pts[i].dt_factor;
        p["dt"] = pts[i].result.dt;
        json errs = json::object();
        for (const auto& q : pts[i].result.quantities)
          if (q.reference.is_number_float() && q.oracle.is_number_float())
            errs[q.name] = std::abs(q.reference.get<double>() - q.oracle.get<double>());
        p["abs_error"] = errs;
        if (i > 0) {
          json ord = json::object();
          for (const auto& q : pts[i].result.quantities) {
            const double ob = cases::observed_order(pts[i - 1], pts[i], q.name);
            if (std::isfinite(ob)) ord[q.name] = ob;
          }
          p["order_from_previous"] = ord;
        }
        conv.push_back(p);
      }
      entry["convergence"] = conv;
    }
    std::string name = c.id;
    std::replace(name.begin(), name.end(), '/', '_');
    write_atomically(out / "data" / (name + ".loop.csv"), loop_csv(r));
    entry["loop_csv"] = "data/" + name + ".loop.csv";
    summary["cases"].push_back(entry);
    std::cerr << (pass ? "PASS " : "FAIL ") << c.id << "\n";
  }
  // Scene cases (cases/assembly/...): each run once against its golden (their dt studies and seed
  // ensembles live in the goldens). Listed under "scene_cases" for the report generator.
  summary["scene_cases"] = json::array();
  std::size_t scene_total = 0, scene_failed = 0;
  for (const auto& f : find_cases(fs::path(root), "")) {
    const auto c = cases::load_case(f);
    if (!std::holds_alternative<cases::SceneSpec>(c.spec)) continue;
    ++scene_total;
    const auto r = cases::run_case(c);
    json entry;
    entry["id"] = c.id;
    entry["description"] = c.description;
    entry["labels"] = c.labels;
    entry["steps"] = r.steps;
    entry["seconds"] = r.seconds;
    entry["quantities"] = quantities_json(r);
    bool pass = false;
    if (fs::exists(c.golden_file())) {
      const auto rep = cases::compare_with_golden(c, r, input::load_json_file(c.golden_file()));
      pass = rep.pass;
      json lines = json::array();
      for (const auto& l : rep.lines) lines.push_back(l.text);
      entry["check"] = lines;
    }
    entry["pass"] = pass;
    scene_failed += pass ? 0 : 1;
    summary["scene_cases"].push_back(entry);
    std::cerr << (pass ? "PASS " : "FAIL ") << c.id << " (" << r.seconds << " s)\n";
  }
  std::string csv;
  summary["restitution_vs_e"] = restitution_sweep(csv);
  write_atomically(out / "data" / "restitution_vs_e.csv", csv);
  write_atomically(out / "summary.json", summary.dump(1));
  std::cerr << files.size() - failed << "/" << files.size() << " single cases and " << scene_total - scene_failed << "/"
            << scene_total << " scene cases pass; wrote " << (out / "summary.json").string() << "\n";
  return failed == 0 && scene_failed == 0 ? 0 : 1;
}

}  // namespace

void add_case_commands(CLI::App& app, Action& action) {
  static std::vector<std::string> files;
  static std::string out_dir, cases_dir = "cases";
  static bool regenerate = false, all = false;

  auto* chk = app.add_subcommand("check", "Run case(s) and compare with their goldens");
  chk->add_option("cases", files, "case JSON files")->required();
  chk->add_option("--jobs", cases::uniaxial_settings().jobs, "uniaxial cases: processes at a time (default: cores)");
  chk->add_flag("--quiet", cases::uniaxial_settings().quiet, "uniaxial cases: no progress on stderr");
  chk->callback([&action] { action = [] { return check(files); }; });

  auto* run = app.add_subcommand("run", "Run a case and print its quantities");
  run->add_option("case", files, "case JSON file")->required()->expected(1);
  run->add_option("--out", out_dir,
                  "also write <DIR>/<case>.json and the loop CSV (single cases) or the scene's outputs (scene cases)");
  run->add_option("--jobs", cases::uniaxial_settings().jobs, "uniaxial cases: processes at a time (default: cores)");
  run->add_flag("--quiet", cases::uniaxial_settings().quiet, "uniaxial cases: no progress on stderr");
  run->callback([&action] {
    action = [] {
      const auto c = cases::load_case(files.at(0));
      const bool uniaxial = std::holds_alternative<cases::UniaxialSpec>(c.spec);
      const bool scene = uniaxial || std::holds_alternative<cases::SceneSpec>(c.spec);
      std::string name = c.id;
      std::replace(name.begin(), name.end(), '/', '_');
      cases::RunOptions o;
      o.want_loops = !out_dir.empty() && !scene;
      if (scene && !out_dir.empty()) o.out_dir = uniaxial ? out_dir : (fs::path(out_dir) / name).string();
      const auto r = cases::run_case(c, o);
      for (const auto& w : r.warnings) std::cerr << "demkit: warning: " << w << "\n";
      json j;
      j["case"] = c.id;
      j["dt"] = r.dt;
      if (scene) {
        j["steps"] = r.steps;
        j["seconds"] = r.seconds;
        j["features"] = r.features;
        if (!r.warnings.empty()) j["warnings"] = r.warnings;
        if (!out_dir.empty()) {
          json f = json::array();
          for (const auto& x : r.files) f.push_back(uniaxial ? x : name + "/" + x);
          j["files"] = f;
        }
      }
      j["quantities"] = quantities_json(r);
      if (!out_dir.empty()) {
        write_atomically(fs::path(out_dir) / (name + ".json"), j.dump(1) + "\n");
        if (!scene) write_atomically(fs::path(out_dir) / (name + ".loop.csv"), loop_csv(r));
      }
      std::cout << j.dump(1) << "\n";
      return 0;
    };
  });

  auto* gold = app.add_subcommand("goldens", "Recompute goldens from the oracles (prints the diff)");
  gold->add_flag("--regenerate", regenerate, "write the golden files")->required();
  gold->add_option("cases", files, "case ids (single/<name>) or files");
  gold->add_option("--cases", cases_dir, "the cases/ directory");
  gold->add_flag("--all", all, "every case (all groups)");
  gold->add_option("--jobs", cases::uniaxial_settings().jobs, "uniaxial cases: processes at a time (default: cores)");
  gold->add_flag("--quiet", cases::uniaxial_settings().quiet, "uniaxial cases: no progress on stderr");
  gold->callback([&action] {
    action = [] {
      std::vector<std::string> list;
      if (all) list = find_cases(fs::path(cases_dir), "");
      for (const auto& a : files) list.push_back(resolve_case(a, cases_dir));
      if (list.empty()) throw input::InputError("goldens: name at least one case, or --all");
      for (const auto& f : list) {
        const auto c = cases::load_case(f);
        const json g = cases::make_golden(c);
        json old;
        if (fs::exists(c.golden_file())) old = input::load_json_file(c.golden_file());
        std::cout << "== " << c.id << " -> " << c.golden_file() << "\n";
        for (auto it = g["quantities"].begin(); it != g["quantities"].end(); ++it) {
          const json* o = old.is_object() && old.contains("quantities") && old["quantities"].contains(it.key())
                              ? &old["quantities"][it.key()]
                              : nullptr;
          if (!o) {
            std::cout << "  + " << it.key() << " = " << it.value().dump() << "\n";
          } else if (*o != it.value()) {
            std::cout << "  - " << it.key() << " = " << o->dump() << "\n  + " << it.key() << " = "
                      << it.value().dump() << "\n";
          }
        }
        if (old.is_object() && old.contains("quantities"))
          for (auto it = old["quantities"].begin(); it != old["quantities"].end(); ++it)
            if (!g["quantities"].contains(it.key())) std::cout << "  - " << it.key() << " (removed)\n";
        write_atomically(c.golden_file(), g.dump(2) + "\n");
      }
      return 0;
    };
  });

  auto* rep = app.add_subcommand("report", "Run every single case with convergence studies; write report data");
  rep->add_option("--cases", cases_dir, "the cases/ directory");
  rep->add_option("--out", out_dir, "output directory (reports/)")->required();
  rep->callback([&action] { action = [] { return report(cases_dir, out_dir); }; });
}

}  // namespace demkit::cli
