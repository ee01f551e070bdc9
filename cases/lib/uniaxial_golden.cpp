// A uniaxial case's golden (uniaxial_case.hpp): regression values over the seeds with the
// seeds' scatter, from a run or from an earlier run's result.json.
#include <cmath>
#include <cstdio>

#include "cases/lib/build_id.hpp"
#include "cases/lib/case_file.hpp"
#include "cases/lib/runner.hpp"
#include "cases/lib/uniaxial_case.hpp"
#include "cases/lib/uniaxial_quantities.hpp"
#include "input/input_error.hpp"

namespace demkit::cases {
using nlohmann::json;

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
