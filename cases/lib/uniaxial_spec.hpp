// The spec of a uniaxial flow-function case (kind "uniaxial", cases/uniaxial/*.json) and its
// reader: SPEC §6 run by the stage program of reference/protocol, several seeds and sigma1
// levels. The case file:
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
// The time step: dt_factor sqrt(m/max(k2, kadh)) [choice: the stiffest branch; SPEC §5 names k2],
// reference/protocol/uniaxial_setup.hpp. The tasks (uniaxial_tasks.hpp) and the run and golden
// (uniaxial_case.hpp) take the spec; the reader is the only code that reads the file.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "input/json_reader.hpp"
#include "reference/protocol/uniaxial_params.hpp"
#include "reference/protocol/uniaxial_setup.hpp"

namespace demkit::cases {

struct UniaxialSpec {
  ref::protocol::UniaxialParams params;
  bool branching = true;
  bool vtk = true;
  double golden_k = 3;
  nlohmann::json resolved;  // every parameter as used (echoed into result.json)
  // uniaxial_layout(params): geometry, masses and the time step, the same for every seed (known
  // without building a system; the wall indices are the defaults build_uniaxial_system assigns)
  ref::protocol::UniaxialLayout layout;
};

// Refusals (input::InputError, one line naming the field and the rule) for bad values and for
// sets the protocol cannot run (rain region outside the mould, an unstable dt, a sigma1 level not
// above the sample's own weight stress).
UniaxialSpec read_uniaxial_spec(input::ObjectReader& top, const std::string& file);

}  // namespace demkit::cases
