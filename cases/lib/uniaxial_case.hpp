// Uniaxial flow-function cases (kind "uniaxial", cases/uniaxial/*.json): SPEC §6 run by the stage
// program of reference/protocol, several seeds and sigma1 levels, as independent processes.
//
//   { "case": "uniaxial/<name>", "description": "...", "labels": ["full"], "kind": "uniaxial",
//     "material": { SPEC §9 law block; missing keys take SPEC §6's values: k1 1000, k2 3500,
//                   f0 -0.003, kadh 0, e 0.4, mu 0.5, mu_r 0.001, kt 2/7 k1 },
//     "particles": 2200, "sigma1": [16e3, ...] (Pa, ascending, each above the sample's own
//                   weight stress N m g / (pi R^2): a lower level is refused), "seeds": [1, ...],
//     "particle": { "diameter": 1e-3, "centre_distance": 5e-4, "density": 1e4 },
//     "geometry": { "mould_radius", "rain_margin", "rain_solid_fraction", "mould_above_rain",
//                   "platen_radius", "platen_gap" },
//     "walls": { "bottom" | "mould" | "top": { Hertz–Mindlin block: G, nu, G_wall, nu_wall,
//                mu_wall, e } },                       (SPEC §6 values by default)
//     "stages": { any field of ref::protocol::UniaxialStages by name },
//     "dt_factor": 0.1 | "dt": s, "gravity": 9.81, "threads": 1,
//     "branching": true,    one loading path per seed, checkpointed at each sigma1 crossing
//                           (false: every level loads from the fill checkpoint on its own)
//     "vtk": true,          VTK snapshots at the end of every stage (with --out)
//     "golden_k": 3 }       golden tolerance = golden_k sample standard deviations over the seeds
//
// Outputs with `demkit run CASE --out DIR` (every file atomic): DIR/result.json, and per seed
// DIR/seed<S>/fill.csv, per level DIR/seed<S>/sigma<kPa>/{confined,unloading,unconfined}.csv and
// vtk/<stage>.vtk. Quantities (and goldens): regression values, mean over the seeds.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "input/json_reader.hpp"
#include "reference/protocol/uniaxial_params.hpp"

namespace demkit::cases {

struct Case;
struct CaseResult;
struct RunOptions;

struct UniaxialSpec {
  ref::protocol::UniaxialParams params;
  bool branching = true;
  bool vtk = true;
  double golden_k = 3;
  nlohmann::json resolved;  // every parameter as used (echoed into result.json)
};

// How uniaxial cases run their tasks (set by the CLI): jobs at a time (0: the core count), the
// demkit binary to start them with ("" runs them in this process), progress on stderr or not.
struct UniaxialSettings {
  int jobs = 0;
  std::string exe;
  bool quiet = false;
};
UniaxialSettings& uniaxial_settings();

UniaxialSpec read_uniaxial_spec(input::ObjectReader& top, const std::string& file);

CaseResult run_uniaxial_case(const Case& c, const UniaxialSpec& s, const RunOptions& opt);

nlohmann::json make_uniaxial_golden(const Case& c, const UniaxialSpec& s);
// The same golden from the result.json of an earlier `demkit run CASE --out DIR` (no re-run);
// InputError when the result is of another case or of other parameters.
nlohmann::json uniaxial_golden_from_result(const Case& c, const UniaxialSpec& s,
                                           const nlohmann::json& result);

}  // namespace demkit::cases
