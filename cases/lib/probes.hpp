// The probes of a scene case (what the run reports; the list is in scene_case.hpp): one small
// type per kind, made by name from a registry. A probe is started on the run before its first
// step (start, then observe at t = 0), observes after every step and gives its value at the end.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "reference/scene/scene.hpp"
#include "reference/scene/scene_run.hpp"

namespace demkit::cases {

class Probe {
public:
  virtual ~Probe() = default;
  virtual void start(const ref::scene::SceneRun&) {}
  virtual void observe(const ref::scene::SceneRun&) {}
  virtual double value(const ref::scene::SceneRun& run) const = 0;
  // Checks against the loaded scene after the probe's object is read completely.
  virtual void validate(const ref::scene::Scene&, const std::string& /*where*/) const {}
};

// `j` is {"<kind>": {...}}; throws input::InputError naming `where` and the field.
std::unique_ptr<Probe> make_probe(const nlohmann::json& j, const ref::scene::Scene& s,
                                  const std::string& where);

// The kinds the registry knows, in the order of scene_case.hpp.
std::vector<std::string> probe_kinds();

}  // namespace demkit::cases
