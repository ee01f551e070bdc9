// Scenes as data: a JSON object -> a DemSystem plus everything a run needs (step count, solver
// options, velocity programs of fixed bodies, outputs). Strict input: every object is read with
// input::ObjectReader, unknown keys are errors, and every error is a input::InputError whose
// message names the field ("case.json: scene.bodies[3].density: must be > 0 (got -1)").
//
// Format (all lengths m, times s, masses kg; see README "Scenes (multi-body cases)"):
//   { "gravity": [0, 0, -9.81],                      optional, default 0
//     "dt": 1e-6  |  "dt_factor": 0.1,                at most one; default dt_factor 0.1
//     "duration": 0.01  |  "steps": 10000,            exactly one
//     "threads": 1, "skin": 1e-4, "seed": 1,          optional
//     "materials": { "types": 2,                      optional (default: from the bodies)
//                    "pairs": [ { "types": [0, 1], "law": { SPEC §9 law block } }
//                             | { "types": [0, 0], "hertz_mindlin": { "G": Pa, "nu": .., "mu": 0,
//                             "e": .. } } ],
//                               (Hertz–Mindlin between particles, SPEC §4: both types with G, nu;
//                                R*, m* per pair; mu optional, default 0)
//                    "default": { SPEC §9 law block } },   every type pair needs a law
//     "templates": { "NAME": CLUMP, ... },            optional named clump shapes
//     "bodies": [ BODY | { "generate": GENERATOR }, ... ],
//     "walls": [ WALL, ... ],
//     "outputs": { "csv": { "file": "series.csv", "every": 100, "columns": [COLUMN, ...] },
//                  "vtk": { "prefix": "snap", "every": 1000 } } }
//   CLUMP     = { "spheres": [ { "centre": [x, y, z], "radius": r }, ... ] }
//             | { "paired_particle": { "diameter": d, "centre_distance": c } }
//   BODY      = { "name": "a", "sphere": { "radius": r } | "clump": "NAME" | CLUMP,
//                 "density": rho, "type": 0, "position": [..], "velocity": [..], "omega": [..],
//                 "orientation": { "axis": [..], "angle": rad } | { "quaternion": [w, x, y, z] },
//                 "fixed": false, "program": [ { "move": [vx, vy, vz], "for": T } | { "hold": T } ]
//                 }
//               A free clump is placed with its centre of mass at "position" (its spheres'
//               centres are in an input frame that "orientation" rotates into the world). A
//               fixed body (infinite mass, no density) keeps the given sphere centres relative to
//               "position"; it moves only by its "program" (piecewise-constant velocity, still
//               after the last segment).
//   GENERATOR = { "count": N, "sphere": {..} | "clump": .., "density": rho, "type": 0,
//                 "region": { "box": { "min": [..], "max": [..] } }
//                         | { "cylinder": { "base": [..], "axis": [..], "radius": R, "height": H }
//                         },
//                 "orientation": "random" | "fixed", "velocity": [..], "gap": 0,
//                 "name_prefix": "p", "max_attempts": 100000 }
//               Random sequential addition (reference/scene/generator.hpp): non-overlapping,
//               clear of every wall (both sides of a disk), reproducible on every platform.
//   WALL      = { "name": "floor", "plane": { "point": [..], "normal": [..] }
//                 | "disk": { "centre": [..], "normal": [..], "radius": R }
//                 | "cylinder_inside": { "point": [..], "axis": [..], "radius": R, "zmin": a,
//                 "zmax": b }, "law": { "hertz_mindlin": { G, nu, G_wall, nu_wall, mu_wall, e } } |
//                 { "linear": { law block } }, "mu_r": 0, "clamp_tension": false, "area": A, (mu_r,
//                 clamp: Hertz–Mindlin only) "program": [ SEGMENT, ... ] }
//   SEGMENT   = { "move": [vx, vy, vz], "until": UNTIL } | { "hold": T } | "remove"
//   UNTIL     = { "time": T } | { "travel": D } | { "force": F } | { "stress": S }
//             | { "force_falls_to": F } | { "stress_falls_to": S } | "leaves_sample" | "never"
//   COLUMN    = "t" | "step" | "kinetic_energy" | "potential_energy" | "coordination"
//             | "sphere_contacts" | "body_contacts" | "tensile_contacts" | "mean_tensile_force"
//             | "wall:NAME.(load|stress|contacts|x|y|z|fx|fy|fz)"
//             | "body:NAME.(x|y|z|vx|vy|vz|wx|wy|wz|fx|fy|fz)"        (NAME or body index)
//
// Time step (SPEC §5): the rules of reference/solver/dt_rules.hpp, with the fixed bodies'
// programmed speeds in the reference speed. A dt above sqrt(2 m*_min / k_max) is refused
// (InputError naming dt or dt_factor and the rule), one above 0.3 sqrt(m_min / k_max) warns
// (Scene::warnings); dt_factor means dt = dt_factor sqrt(m_min / k_ref).
//
// The loader's parts: scene.cpp (load_scene, the time step), read_bodies.cpp, generator.cpp,
// read_walls.cpp, read_materials.cpp, read_outputs.cpp.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "input/input_error.hpp"
#include "input/law_block.hpp"
#include "reference/scene/law_params.hpp"
#include "reference/solver/dt_rules.hpp"
#include "reference/solver/solver.hpp"
#include "reference/solver/system.hpp"

namespace demkit::ref::scene {

struct BodySegment {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  double duration = 0;  // s
};
struct BodyProgram {
  std::uint32_t body = 0;
  std::vector<BodySegment> segments;
};

// One CSV column, resolved at load time.
struct OutputColumn {
  enum class Kind {
    time,
    step,
    kinetic_energy,
    potential_energy,
    coordination,
    sphere_contacts,
    body_contacts,
    tensile_contacts,
    mean_tensile_force,
    wall,
    body
  };
  std::string name;
  Kind kind = Kind::time;
  std::uint32_t index = 0;  // wall or body
  std::string field;        // wall: load|stress|contacts|x|y|z|fx|fy|fz; body: x..fz
};

struct OutputSpec {
  std::string csv_file;
  std::uint64_t csv_every = 0;  // 0: no CSV
  std::vector<OutputColumn> columns;
  std::string vtk_prefix;
  std::uint64_t vtk_every = 0;  // 0: no VTK
};

// The time step chosen and the rules it was checked against.
struct DtReport : DtLimits {
  double dt = 0;  // the time step used (after LoadOptions::dt_scale)
};

// The law blocks as read (SPEC §9 units), kept for the truths of the scene cases: they compute
// from the blocks, never from the solver's derived coefficients.
struct PairLawBlock {
  std::optional<input::LawBlock> eepa;                        // a law (or the default)
  std::optional<input::HertzMindlinPairBlock> hertz_mindlin;  // or Hertz–Mindlin
};
struct WallLawBlock {
  std::optional<input::HertzMindlinBlock> hertz_mindlin;  // or
  std::optional<input::LawBlock> linear;
  double mu_r = 0;  // Hertz–Mindlin walls' rolling friction
};

struct Scene {
  DemSystem system;
  SolverOptions solver;
  std::uint64_t steps = 0;
  std::uint64_t seed = 1;
  std::vector<std::string> body_name;    // per body ("" when unnamed)
  std::vector<std::uint8_t> body_fixed;  // per body: infinite mass
  std::vector<BodyProgram> programs;     // fixed bodies with a velocity program
  OutputSpec outputs;
  DtReport dt_info;
  bool has_pair_law = true;               // false: "materials" omitted, bodies must never touch
  std::vector<PairLawBlock> pair_blocks;  // types x types (empty without materials)
  std::vector<WallLawBlock> wall_blocks;  // per wall
  std::vector<std::string> warnings;
  std::string where;  // prefix of the messages ("case.json: scene")

  // A body by name, or by its index written as a decimal number; nullopt if none.
  std::optional<std::uint32_t> find_body(std::string_view name) const;
  std::optional<std::size_t> find_wall(std::string_view name) const;
  std::size_t free_bodies() const;
  // The law block of the type pair (a, b); throws input::InputError (prefixed `where`) when the
  // scene has no materials.
  const PairLawBlock& pair_block(int a, int b, const std::string& where) const;
};

struct LoadOptions {
  double dt_scale = 1;                // multiplies dt (convergence studies); steps follow duration
  std::optional<std::uint64_t> seed;  // replaces the scene's seed (seed ensembles)
};

// `where` prefixes every message. Throws input::InputError.
Scene load_scene(const nlohmann::json& j, const std::string& where, const LoadOptions& opt = {});
Scene load_scene_file(const std::string& path, const LoadOptions& opt = {});

}  // namespace demkit::ref::scene
