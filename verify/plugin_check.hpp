// Driving a plug-in along test paths next to the oracle: the normal force at every step, ramp
// steps included (LawModel, the oracle's SPEC §1), and on a tangential ramp the stick-slip
// closed form (oracles::stick_slip_force). Each force within the Tolerance, scaled by the
// path's force level (verify/tolerance.hpp: F for f_n, T for f_t). A failure names the force
// that is wrong: on a ramp step f_n is compared before f_t.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "verify/drive_path.hpp"
#include "verify/law_input.hpp"
#include "verify/model.hpp"
#include "verify/plugin.hpp"
#include "verify/tolerance.hpp"
#include "verify/trace.hpp"

namespace demkit::verify {

struct Mismatch {
  std::size_t step = 0;     // 0-based over normal steps then ramp steps
  bool tangential = false;  // the wrong force: f_t (true) or f_n (false)
  bool on_ramp = false;     // the step is one of the ramp's (a normal failure can be, too)
  double delta = 0, delta_dot = 0;
  double f_plugin = 0, f_oracle = 0, bound = 0;  // N (f_t along v_t for a tangential failure)
  ForceLevel level;                              // F and T of the path
  double limit_oracle = 0;                       // N, the oracle's Coulomb limit (tangential)
  StepResult oracle;                             // normal oracle at that step
  double delta_p_plugin = 0;
};

// Whether verify plugin drives the tangential ramps: the plug-in declares tangential_force and
// kt > 0. Otherwise the ramps are skipped (not driven, not counted).
bool drives_ramps(const Plugin& plugin, const LawInput& in);

// The first step where the plug-in leaves the tolerance, if any.
std::optional<Mismatch> check_path(const Plugin& plugin, const LawInput& in, const DrivePath& path,
                                   const Tolerance& tol);

// The plug-in's normal force along the normal steps as a trace (for the trace judge).
Trace plugin_trace(const Plugin& plugin, const DrivePath& path, const std::string& source);

}  // namespace demkit::verify
