#include "cases/lib/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "cases/lib/golden.hpp"
#include "demkit/oracles/collision.hpp"
#include "input/json_reader.hpp"
#include "input/oracle_law.hpp"
#include "reference/io/atomic_file.hpp"
#include "reference/scene/law_params.hpp"
#include "reference/single/two_body.hpp"

namespace demkit::cases {
namespace fs = std::filesystem;
using nlohmann::json;

bool is_case_file(const fs::path& root, const fs::path& file) {
  const auto name = file.filename().string();
  const auto rel = fs::absolute(file).lexically_normal().lexically_relative(
      fs::absolute(root).lexically_normal());
  // exactly <group>/<name>.json: two components, neither "..", not a golden
  std::size_t parts = 0;
  for (const auto& c : rel) {
    if (c == "..") return false;
    ++parts;
  }
  return parts == 2 && file.extension() == ".json" && name.find(".golden.") == std::string::npos;
}

std::vector<std::string> find_cases(const fs::path& root, const std::string& group) {
  std::vector<std::string> files;
  if (!fs::is_directory(root)) throw input::InputError(root.string() + ": not a directory");
  // Only root/<group>/<name>.json: JSON deeper below (a peer code's report/, its verdicts and
  // timings) is data beside the cases, never a case. tests/CMakeLists.txt registers the same set.
  for (const auto& g : fs::directory_iterator(root)) {
    if (!g.is_directory() || (!group.empty() && g.path().filename() != group)) continue;
    for (const auto& e : fs::directory_iterator(g.path()))
      if (e.is_regular_file() && is_case_file(root, e.path())) files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

json quantities_json(const CaseResult& r) {
  json q = json::object();
  for (const auto& x : r.quantities)
    q[x.name] = {{"reference", x.reference}, {"oracle", x.oracle}};
  return q;
}

std::string loop_csv(const CaseResult& r) {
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

namespace {

// Compares r with the case's golden (when there is one) into entry["check"] and entry["pass"].
bool check_against_golden(const Case& c, const CaseResult& r, json& entry) {
  bool pass = false;
  if (fs::exists(c.golden_file())) {
    const auto rep = compare_with_golden(c, r, input::load_json_file(c.golden_file()));
    pass = rep.pass;
    json lines = json::array();
    for (const auto& l : rep.lines)
      lines.push_back(l.text);
    entry["check"] = lines;
  }
  entry["pass"] = pass;
  return pass;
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
        const auto o = oracles::collide(input::to_oracle_law(b, m), v0);
        ref::CollisionSetup cs;
        cs.mass_star = m;
        cs.v0 = v0;
        cs.dt = 0.01 * std::sqrt(m / k2);
        const auto r = ref::collide_eepa(ref::make_eepa_coeffs(ref::scene::eepa_params(b)), cs);
        const double ro = o.stuck ? 0.0 : o.restitution, rr = r.stuck ? 0.0 : r.restitution;
        char line[160];
        std::snprintf(line, sizeof line, "%g,%g,%d,%.10g,%.10g\n", k2, e, lf ? 1 : 0, ro, rr);
        csv += line;
        rows.push_back(
            {{"k2", k2}, {"e", e}, {"limit_force", lf}, {"oracle", ro}, {"reference", rr}});
      }
    }
  }
  return rows;
}

}  // namespace

int write_report(const std::string& root, const std::string& out_dir) {
  const fs::path out(out_dir);
  json summary;
  summary["cases"] = json::array();
  const std::vector<double> factors = {0.3, 0.1, 0.03, 0.01};
  summary["dt_factors"] = factors;
  int failed = 0;
  const auto files = find_cases(fs::path(root), "single");
  for (const auto& f : files) {
    const auto c = load_case(f);
    RunOptions o;
    o.want_loops = true;
    const auto r = run_case(c, o);
    json entry;
    entry["id"] = c.id;
    entry["kind"] = c.kind;
    entry["description"] = c.description;
    entry["quantities"] = quantities_json(r);
    const bool pass = check_against_golden(c, run_case(c), entry);
    failed += pass ? 0 : 1;
    if (has_time_step(c)) {
      const auto pts = convergence_study(c, factors);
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
            const double ob = observed_order(pts[i - 1], pts[i], q.name);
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
    ref::io::write_file_atomically((out / "data" / (name + ".loop.csv")).string(), loop_csv(r));
    entry["loop_csv"] = "data/" + name + ".loop.csv";
    summary["cases"].push_back(entry);
    std::cerr << (pass ? "PASS " : "FAIL ") << c.id << "\n";
  }
  // Scene cases (cases/assembly/...): each run once against its golden (their dt studies and seed
  // ensembles live in the goldens). Listed under "scene_cases" for the report generator.
  summary["scene_cases"] = json::array();
  std::size_t scene_total = 0, scene_failed = 0;
  for (const auto& f : find_cases(fs::path(root), "")) {
    const auto c = load_case(f);
    if (!std::holds_alternative<SceneSpec>(c.spec)) continue;
    ++scene_total;
    const auto r = run_case(c);
    json entry;
    entry["id"] = c.id;
    entry["description"] = c.description;
    entry["labels"] = c.labels;
    entry["steps"] = r.steps;
    entry["seconds"] = r.seconds;
    entry["quantities"] = quantities_json(r);
    const bool pass = check_against_golden(c, r, entry);
    scene_failed += pass ? 0 : 1;
    summary["scene_cases"].push_back(entry);
    std::cerr << (pass ? "PASS " : "FAIL ") << c.id << " (" << r.seconds << " s)\n";
  }
  std::string csv;
  summary["restitution_vs_e"] = restitution_sweep(csv);
  ref::io::write_file_atomically((out / "data" / "restitution_vs_e.csv").string(), csv);
  ref::io::write_file_atomically((out / "summary.json").string(), summary.dump(1));
  std::cerr << files.size() - failed << "/" << files.size() << " single cases and "
            << scene_total - scene_failed << "/" << scene_total << " scene cases pass; wrote "
            << (out / "summary.json").string() << "\n";
  return failed == 0 && scene_failed == 0 ? 0 : 1;
}

}  // namespace demkit::cases
