// Case commands:
//   demkit check CASE.json...                   run, compare with the golden (exit 0 pass, 1 fail,
//                                               2 bad input)
//   demkit run CASE.json [--out DIR]            run, print the quantities (JSON); --out also
//                                               writes files (scene cases: the scene's CSV/VTK
//                                               outputs in DIR/<case>/)
//   demkit run CASE.json --out DIR --resume     uniaxial: continue a killed run from DIR/work
//   demkit goldens --regenerate CASE... [--cases DIR] | --all   recompute goldens, print the diff
//   demkit goldens --regenerate CASE --from-result DIR/result.json   (uniaxial: no re-run)
//   demkit report --cases DIR --out DIR         run everything with convergence studies (for
//                                               ./kit run); scene cases are run once each
//                                               ("scene_cases" in summary.json)
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cases/lib/golden.hpp"
#include "cases/lib/report.hpp"
#include "cli/commands.hpp"
#include "input/input_error.hpp"
#include "input/json_reader.hpp"
#include "reference/io/atomic_file.hpp"

namespace demkit::cli {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string resolve_case(const std::string& arg, const std::string& root) {
  if (fs::exists(arg) && fs::is_regular_file(arg)) return arg;
  const fs::path p = fs::path(root) / (arg + ".json");
  if (fs::exists(p)) return p.string();
  throw input::InputError(arg + ": no such case (looked for " + p.string() + ")");
}

int check(const std::vector<std::string>& files) {
  bool all = true;
  for (const auto& f : files) {
    const auto c = cases::load_case(f);
    if (!fs::exists(c.golden_file()))
      throw input::InputError(c.golden_file() +
                              ": missing golden (create it with ./kit goldens --regenerate " +
                              c.id + ")");
    const auto g = input::load_json_file(c.golden_file());
    const auto r = cases::run_case(c);
    for (const auto& w : r.warnings)
      std::cerr << "demkit: warning: " << w << "\n";
    const auto rep = cases::compare_with_golden(c, r, g);
    for (const auto& l : rep.lines)
      std::cout << (l.pass ? "PASS " : "FAIL ") << l.text << "\n";
    std::cout << (rep.pass ? "PASS " : "FAIL ") << c.id;
    if (r.steps) std::cout << " (" << r.steps << " steps, " << r.seconds << " s)";
    std::cout << "\n";
    all = all && rep.pass;
  }
  return all ? 0 : 1;
}

}  // namespace

void add_uniaxial_options(CLI::App* sub) {
  sub->add_option("--jobs", cases::uniaxial_settings().jobs,
                  "uniaxial cases: processes at a time (default: cores)");
  sub->add_flag("--quiet", cases::uniaxial_settings().quiet,
                "uniaxial cases: no progress on stderr");
}

void add_case_commands(CLI::App& app, Action& action) {
  static std::vector<std::string> files;
  static std::string out_dir, cases_dir = "cases";
  static bool regenerate = false, all = false;
  static std::string from_result;

  auto* chk = app.add_subcommand("check", "Run case(s) and compare with their goldens");
  chk->add_option("cases", files, "case JSON files")->required();
  add_uniaxial_options(chk);
  chk->callback([&action] { action = [] { return check(files); }; });

  auto* run = app.add_subcommand("run", "Run a case and print its quantities");
  run->add_option("case", files, "case JSON file")->required()->expected(1);
  run->add_option("--out", out_dir,
                  "also write <DIR>/<case>.json and the loop CSV (single cases) or the scene's "
                  "outputs (scene cases)");
  add_uniaxial_options(run);
  static bool resume = false;
  run->add_flag("--resume", resume,
                "uniaxial cases: continue the killed run in --out DIR from its last checkpoints "
                "(the result is the uninterrupted run's, bit for bit)");
  run->callback([&action] {
    action = [] {
      const auto c = cases::load_case(files.at(0));
      const bool uniaxial = std::holds_alternative<cases::UniaxialSpec>(c.spec);
      if (resume && !uniaxial)
        throw input::InputError("--resume: only uniaxial cases run from checkpoints (" + c.id +
                                " is not one)");
      if (resume && out_dir.empty())
        throw input::InputError("--resume: needs --out DIR, the directory of the run to resume");
      const bool scene = uniaxial || std::holds_alternative<cases::SceneSpec>(c.spec);
      std::string name = c.id;
      std::replace(name.begin(), name.end(), '/', '_');
      cases::RunOptions o;
      o.want_loops = !out_dir.empty() && !scene;
      o.resume = resume;
      if (scene && !out_dir.empty())
        o.out_dir = uniaxial ? out_dir : (fs::path(out_dir) / name).string();
      const auto r = cases::run_case(c, o);
      for (const auto& w : r.warnings)
        std::cerr << "demkit: warning: " << w << "\n";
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
          for (const auto& x : r.files)
            f.push_back(uniaxial ? x : name + "/" + x);
          j["files"] = f;
        }
      }
      j["quantities"] = cases::quantities_json(r);
      if (!out_dir.empty()) {
        ref::io::write_file_atomically((fs::path(out_dir) / (name + ".json")).string(),
                                       j.dump(1) + "\n");
        if (!scene)
          ref::io::write_file_atomically((fs::path(out_dir) / (name + ".loop.csv")).string(),
                                         cases::loop_csv(r));
      }
      std::cout << j.dump(1) << "\n";
      return 0;
    };
  });

  auto* gold =
      app.add_subcommand("goldens", "Recompute goldens from the oracles (prints the diff)");
  gold->add_flag("--regenerate", regenerate, "write the golden files")->required();
  gold->add_option("cases", files, "case ids (single/<name>) or files");
  gold->add_option("--cases", cases_dir, "the cases/ directory");
  gold->add_flag("--all", all, "every case (all groups)");
  gold->add_option("--from-result", from_result,
                   "uniaxial: the golden from a run's result.json (one case, no re-run)");
  add_uniaxial_options(gold);
  gold->callback([&action] {
    action = [] {
      std::vector<std::string> list;
      if (all) list = cases::find_cases(fs::path(cases_dir), "");
      for (const auto& a : files)
        list.push_back(resolve_case(a, cases_dir));
      if (list.empty()) throw input::InputError("goldens: name at least one case, or --all");
      if (!from_result.empty() && list.size() != 1)
        throw input::InputError("goldens: --from-result: name exactly one case");
      for (const auto& f : list) {
        const auto c = cases::load_case(f);
        const json g = from_result.empty()
                           ? cases::make_golden(c)
                           : cases::make_golden_from_result(c, input::load_json_file(from_result));
        json old;
        if (fs::exists(c.golden_file())) old = input::load_json_file(c.golden_file());
        std::cout << "== " << c.id << " -> " << c.golden_file() << "\n";
        for (auto it = g["quantities"].begin(); it != g["quantities"].end(); ++it) {
          const json* o =
              old.is_object() && old.contains("quantities") && old["quantities"].contains(it.key())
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
            if (!g["quantities"].contains(it.key()))
              std::cout << "  - " << it.key() << " (removed)\n";
        ref::io::write_file_atomically(c.golden_file(), g.dump(2) + "\n");
      }
      return 0;
    };
  });

  auto* rep = app.add_subcommand(
      "report", "Run every single case with convergence studies; write report data");
  rep->add_option("--cases", cases_dir, "the cases/ directory");
  rep->add_option("--out", out_dir, "output directory (reports/)")->required();
  rep->callback([&action] { action = [] { return cases::write_report(cases_dir, out_dir); }; });
}

}  // namespace demkit::cli
