// The paths `verify plugin` drives a contact along: normal steps (delta, delta_dot), then
// optionally a tangential ramp at the last overlap (delta_dot = 0, a constant tangential
// velocity v_t along x from a relaxed spring: the stick-slip closed form is the oracle there).
// As CSV: t,delta,delta_dot,v_t with the ramp as trailing rows of equal delta and v_t != 0.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "demkit/oracles/law.hpp"

namespace demkit::verify {

struct PathStep {
  double delta = 0;      // m
  double delta_dot = 0;  // m/s, > 0 approaching
};

struct DrivePath {
  double dt = 0;  // s, every step
  std::vector<PathStep> steps;
  std::size_t ramp_steps = 0;  // tangential ramp after the normal steps (0: none)
  double ramp_v = 0;           // m/s
  // Only for paths read from a file (replay): each step's t and source line.
  std::vector<double> t;
  std::vector<int> line;
  std::size_t size() const { return steps.size() + ramp_steps; }
};

// Length and time scales of the random paths: delta_c (m) and dt (s).
struct PathScale {
  double delta_c = 0;
  double dt = 0;
};
// delta_c = `given` when set; else (10 |f0| / k1)^(1/n) when f0 < 0, else 10 um. dt such that
// a step of 0.05 delta_c at the natural rate sqrt(k1 n delta_c^(n-1)/m*) takes one step
// (1e-6 s without a mass).
PathScale path_scale(const oracles::Law& law, std::optional<double> given);

// A random path: 2-7 segments (virgin load, partial or deep unload, reload past or short of the
// old maximum, separation to delta <= 0 or exactly 0, a tiny touch), 1-6 steps each, delta_dot
// the backward difference (or 0 on a fifth of the paths); a ramp on `ramp_probability` of them.
DrivePath random_path(std::mt19937_64& g, const PathScale& scale, double ramp_probability);

// The standard path in units of delta_c: -0.05 -> 1 (virgin) -> 0.8 (unload) -> 1.2 (reload
// past the old maximum) -> 0.25 (deep unload through the adhesive branch) -> 1.5 (reload from
// it past every maximum) -> -0.1 (separation) -> 0.5 (a fresh contact) -> -0.05; steps of
// 0.01 delta_c, delta_dot the step difference over dt (the LIGGGHTS peer's path, scaled).
DrivePath standard_path(const PathScale& scale);

std::string path_csv(const DrivePath& p);  // t,delta,delta_dot,v_t

// Reads a path CSV (t,delta[,delta_dot][,v_t]; other columns ignored, so a trace replays too).
// dt = the mean step of t. Rows with v_t != 0 must be the trailing rows, at the last normal
// row's delta > 0, with delta_dot = 0 and one common v_t. Errors are input::InputError.
DrivePath read_path_file(const std::string& path);

}  // namespace demkit::verify
