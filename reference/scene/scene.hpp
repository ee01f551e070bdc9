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
//                             | { "types": [0, 0], "hertz_mindlin": { "G": Pa, "nu": .., "mu": 0, "e": .. } } ],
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
//                 "fixed": false, "program": [ { "move": [vx, vy, vz], "for": T } | { "hold": T } ] }
//               A free clump is placed with its centre of mass at "position" (its spheres'
//               centres are in an input frame that "orientation" rotates into the world). A
//               fixed body (infinite mass, no density) keeps the given sphere centres relative to
//               "position"; it moves only by its "program" (piecewise-constant velocity, still
//               after the last segment).
//   GENERATOR = { "count": N, "sphere": {..} | "clump": .., "density": rho, "type": 0,
//                 "region": { "box": { "min": [..], "max": [..] } }
//                         | { "cylinder": { "base": [..], "axis": [..], "radius": R, "height": H } },
//                 "orientation": "random" | "fixed", "velocity": [..], "gap": 0,
//                 "name_prefix": "p", "max_attempts": 100000 }
//               Random sequential addition: uniform centres whose bounding sphere lies inside the
//               region, does not overlap a wall and keeps "gap" from every body placed before
//               (explicit ones included); uniform random orientations (Shoemake). The random
//               stream is a 64-bit Mersenne twister seeded with seed * 1000003 + (index of the
//               generator among the generators), and uniform numbers are built from its bits
//               directly, so a scene places the same bodies on every platform.
//   WALL      = { "name": "floor", "plane": { "point": [..], "normal": [..] }
//                 | "disk": { "centre": [..], "normal": [..], "radius": R }
//                 | "cylinder_inside": { "point": [..], "axis": [..], "radius": R, "zmin": a, "zmax": b },
//                 "law": { "hertz_mindlin": { G, nu, G_wall, nu_wall, mu_wall, e } } | { "linear": { law block } },
//                 "mu_r": 0, "clamp_tension": false, "area": A,        (mu_r, clamp: Hertz–Mindlin only)
//                 "program": [ SEGMENT, ... ] }
//   SEGMENT   = { "move": [vx, vy, vz], "until": UNTIL } | { "hold": T } | "remove"
//   UNTIL     = { "time": T } | { "travel": D } | { "force": F } | { "stress": S }
//             | { "force_falls_to": F } | { "stress_falls_to": S } | "leaves_sample" | "never"
//   COLUMN    = "t" | "step" | "kinetic_energy" | "potential_energy" | "coordination"
//             | "sphere_contacts" | "body_contacts" | "tensile_contacts" | "mean_tensile_force"
//             | "wall:NAME.(load|stress|contacts|x|y|z|fx|fy|fz)"
//             | "body:NAME.(x|y|z|vx|vy|vz|wx|wy|wz|fx|fy|fz)"        (NAME or body index)
//
// Time step rules (SPEC §5). For every law the loader takes an effective stiffness k and the
// mass m* it acts on: pair laws k = max(n k2 d^(n-1), chi kadh d^(chi-1), kt) with m* = m_min/2
// (m_min if the scene has fixed bodies); linear walls k = max(k2, kt); Hertz–Mindlin walls
// k = max(2 E* sqrt(R d), 8 G* sqrt(R d)) for every distinct (mass, sphere radius), m* = body
// mass. d is the peak overlap of an impact at the scene's reference speed v_ref = the largest of
// the bodies' initial speeds (spin included), the walls' programmed speeds and sqrt(2 g H) (H the
// extent of the scene along g), at least 1e-3 m/s. Then
//   refuse  dt > sqrt(2 m*_min / k_max)   (InputError naming dt or dt_factor and the rule),
//   warn    dt > 0.3 sqrt(m_min / k_max)  (Scene::warnings),
// with the minimum over the laws; dt_factor means dt = dt_factor sqrt(m_min / k_ref), k_ref the
// largest effective normal (unloading) stiffness (k2 for n = 1: SPEC's sqrt(m/k2)).
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "reference/solver/solver.hpp"
#include "input/law_block.hpp"
#include "reference/scene/law_params.hpp"
#include "reference/solver/system.hpp"
#include "input/input_error.hpp"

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
    time, step, kinetic_energy, potential_energy, coordination, sphere_contacts, body_contacts,
    tensile_contacts, mean_tensile_force, wall, body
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

struct DtReport {
  double dt = 0;           // the time step used (after LoadOptions::dt_scale)
  double dt_unstable = 0;  // sqrt(2 m*_min / k_max): larger is refused
  double dt_warn = 0;      // 0.3 sqrt(m_min / k_max): larger warns
  double m_min = 0;        // smallest finite body mass
  double k_ref = 0;        // stiffness of the dt_factor rule
  double v_ref = 0;        // reference impact speed of the nonlinear laws
  std::string limiting;    // which law sets dt_unstable
};

struct Scene {
  DemSystem system;
  SolverOptions solver;
  std::uint64_t steps = 0;
  std::uint64_t seed = 1;
  std::vector<std::string> body_name;   // per body ("" when unnamed)
  std::vector<std::uint8_t> body_fixed; // per body: infinite mass
  std::vector<BodyProgram> programs;    // fixed bodies with a velocity program
  OutputSpec outputs;
  DtReport dt_info;
  bool has_pair_law = true;             // false: "materials" omitted, bodies must never touch
  std::vector<std::string> warnings;
  std::string where;                    // prefix of the messages ("case.json: scene")

  // A body by name, or by its index written as a decimal number; nullopt if none.
  std::optional<std::uint32_t> find_body(std::string_view name) const;
  std::optional<std::size_t> find_wall(std::string_view name) const;
  std::size_t free_bodies() const;
};

struct LoadOptions {
  double dt_scale = 1;                 // multiplies dt (convergence studies); steps follow duration
  std::optional<std::uint64_t> seed;   // replaces the scene's seed (seed ensembles)
};

// `where` prefixes every message. Throws input::InputError.
Scene load_scene(const nlohmann::json& j, const std::string& where, const LoadOptions& opt = {});
Scene load_scene_file(const std::string& path, const LoadOptions& opt = {});

// Hertz impact peak overlap (15 m v^2 / (16 E* sqrt(R)))^(2/5) (used by the dt rules).
double hertz_peak_overlap(double E_star, double R, double m, double v);

// The deterministic random stream of the generators: 64-bit Mersenne twister, uniform doubles
// in [0, 1) from the top 53 bits.
// (std::mt19937_64 is specified exactly by the standard; its distributions are not, so none is
// used.)
class SceneRandom {
 public:
  explicit SceneRandom(std::uint64_t seed) : mt_(seed) {}
  double uniform() { return static_cast<double>(mt_() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }

 private:
  std::mt19937_64 mt_;
};

}  // namespace demkit::ref::scene
