// Shared set-up of the hard-case tests (test_hard*.cpp): the paper's sphere, its scene JSON
// building blocks and the SPEC §6 Hertz–Mindlin wall, so that every test states only what is
// particular to it.
#pragma once

#include <cmath>
#include <numbers>
#include <string>

#include "input/input_error.hpp"
#include "reference/scene/scene.hpp"

namespace demkit::hard_test {

using nlohmann::json;
using V3 = Eigen::Vector3d;

// The paper's sphere: R = 0.5 mm, rho = 1e4 kg/m^3; gravity 9.81 m/s^2.
inline constexpr double kR = 5e-4, kRho = 1e4, kG = 9.81;
inline const double kMass = 4.0 / 3.0 * std::numbers::pi * kR * kR * kR * kRho;
inline const double kInertia = 0.4 * kMass * kR * kR;

inline json sphere(const std::string& name, V3 x, V3 v = V3::Zero(), V3 w = V3::Zero(),
                   double r = kR, double rho = kRho) {
  return {{"name", name},
          {"sphere", {{"radius", r}}},
          {"density", rho},
          {"position", {x.x(), x.y(), x.z()}},
          {"velocity", {v.x(), v.y(), v.z()}},
          {"omega", {w.x(), w.y(), w.z()}}};
}

// A linear EEPA block (k1 = k2 = k, kadh = 0).
inline json linear_law(double k, double e, double f0 = 0) {
  return {{"k1", k}, {"k2", k}, {"f0", f0}, {"kadh", 0}, {"e", e}};
}

// SPEC §6 wall values (G_p = 10 MPa, nu_p = 0.3, G_w = 10 GPa, nu_w = 0.25).
inline json paper_wall(double e, double mu_wall) {
  return {{"G", 1e7},        {"nu", 0.3},          {"G_wall", 1e10},
          {"nu_wall", 0.25}, {"mu_wall", mu_wall}, {"e", e}};
}
inline double paper_wall_E_star() {
  const double Ep = 2 * 1e7 * 1.3, Ew = 2 * 1e10 * 1.25;
  return 1 / ((1 - 0.09) / Ep + (1 - 0.0625) / Ew);
}
// Static Hertz overlap of the paper's sphere, weight m g, on the paper wall.
inline double hertz_static_overlap() {
  return std::pow(3 * kMass * kG / (4 * paper_wall_E_star() * std::sqrt(kR)), 2.0 / 3.0);
}

// The plane z = 0, normal +z, with the given wall law (and rolling friction if mu_r > 0).
inline json platen(const json& law, double mu_r = 0) {
  json w = {
      {"name", "platen"}, {"plane", {{"point", {0, 0, 0}}, {"normal", {0, 0, 1}}}}, {"law", law}};
  if (mu_r > 0) w["mu_r"] = mu_r;
  return w;
}

inline ref::scene::Scene load(const json& j) {
  return ref::scene::load_scene(j, "hard.json: scene");
}

// The loader's refusal message for j, "" if it loads.
inline std::string refusal(const json& j) {
  try {
    load(j);
  } catch (const input::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace demkit::hard_test
