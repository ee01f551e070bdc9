// Case files (cases/<group>/*.json): strict parsing into one typed spec per kind.
// Format (all keys checked, unknown keys are an error):
//   { "case": "single/<name>", "description": "...", "labels": ["single", ...],
//     "kind": "collision" | "capture" | "path" | "tangential" | "rolling" | "hertz_impact"
//           | "scene" (multi-body; cases/lib/scene_case.hpp)
//           | "uniaxial" (SPEC §6 flow function; cases/lib/uniaxial_spec.hpp),
//     "law": { SPEC §9 contact-law block + mass_star | m1, m2 [+ radius] },     (EEPA kinds)
//     ...kind keys (see the structs below) }
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "cases/lib/scene_case.hpp"
#include "cases/lib/uniaxial_case.hpp"
#include "input/law_block.hpp"

namespace demkit::cases {

// Head-on collision from first touch at approach speed v0 (or v0_capture_factor times the
// oracle's capture velocity). dt = dt_factor * sqrt(m* / k2_eff), k2_eff = n k2 delta_e^(n-1),
// delta_e the undamped energy estimate of the peak overlap on the k1 curve.
struct CollisionSpec {
  input::TwoBodyBlock body;
  std::optional<double> v0, v0_capture_factor;
  double dt_factor = 0.01;
};

// Capture velocity by bisection on the reference driver against the oracle's (n = 1 only, or
// give dt in seconds).
struct CaptureSpec {
  input::TwoBodyBlock body;
  double dt_factor = 0.01;
};

// Prescribed overlap path: straight segments between waypoints (m), steps_per_segment samples
// each; no dashpot (delta_dot = 0).
struct PathSpec {
  input::TwoBodyBlock body;
  std::vector<double> waypoints;
  int steps_per_segment = 100;
};

// Prescribed-displacement tangential ramp: load to load_to, hold the overlap at hold, slide at
// v_t for steps steps of dt.
struct TangentialSpec {
  input::TwoBodyBlock body;
  double load_to = 0, hold = 0, v_t = 0, dt = 0;
  int steps = 0;
};

// Rolling-friction spin-down of one sphere held at overlap delta on the loading branch.
struct RollingSpec {
  input::TwoBodyBlock body;  // radius required
  double delta = 0, omega0 = 0, inertia = 0, dt = 0;
  int steps = 0;
};

// Sphere against a Hertz–Mindlin wall (normal impact).
struct HertzImpactSpec {
  input::HertzMindlinBlock hm;
  double mass = 0, radius = 0, v0 = 0, dt_factor = 0.01;
};

using KindSpec = std::variant<CollisionSpec, CaptureSpec, PathSpec, TangentialSpec, RollingSpec,
                              HertzImpactSpec, SceneSpec, UniaxialSpec>;

struct Case {
  std::string id;    // "single/<name>": the path below cases/ without .json
  std::string file;  // the case file
  std::string kind;
  std::string description;
  std::vector<std::string> labels;
  KindSpec spec;
  std::string golden_file() const;  // <file without .json>.golden.json
};

// Throws input::InputError naming file and field.
Case load_case(const std::string& file);

// Whether the case has a time step factor (and so the single-case dt convergence study; scene
// cases run their own studies, see scene_case.hpp).
bool has_time_step(const Case& c);

}  // namespace demkit::cases
