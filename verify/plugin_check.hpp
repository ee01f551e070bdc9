// Driving a plug-in along test paths next to the oracle: the normal force at every step
// (LawModel, the oracle's SPEC §1), and on a tangential ramp the stick-slip closed form
// (oracles::stick_slip_force). Both within the Tolerance, scaled per path.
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
  std::size_t step = 0;  // 0-based over normal steps then ramp steps
  bool tangential = false;
  double delta = 0, delta_dot = 0;
  double f_plugin = 0, f_oracle = 0, bound = 0;  // N (f_t along v_t for a ramp step)
  StepResult oracle;                             // normal oracle at that step
  double delta_p_plugin = 0;
};

// The first step where the plug-in leaves the tolerance, if any.
std::optional<Mismatch> check_path(const Plugin& plugin, const LawInput& in, const DrivePath& path,
                                   const Tolerance& tol);

// The plug-in's normal force along the normal steps as a trace (for the trace judge).
Trace plugin_trace(const Plugin& plugin, const DrivePath& path, const std::string& source);

}  // namespace demkit::verify
