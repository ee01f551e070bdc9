// The truths of a scene case (where a quantity's expected value comes from; the list is in
// scene_case.hpp): one small type per kind, made by name from a registry. A truth is evaluated
// on the loaded scene at t = 0, from the scene's own law blocks (Scene::pair_blocks,
// wall_blocks), never from the solver's derived coefficients or its run.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "reference/scene/scene.hpp"

namespace demkit::cases {

struct TruthValue {
  double value = std::numeric_limits<double>::quiet_NaN();
  bool live = true;  // false: ensemble (a regression value, not recomputed by check)
  std::string why;
};

class Truth {
public:
  virtual ~Truth() = default;
  virtual TruthValue evaluate(const ref::scene::Scene& s) const = 0;
  // The seeds of an ensemble truth; nullptr for every other kind.
  virtual const std::vector<std::uint64_t>* ensemble_seeds() const { return nullptr; }
};

// `j` is {"<kind>": {...}}; throws input::InputError naming `where` and the field.
std::unique_ptr<Truth> make_truth(const nlohmann::json& j, const ref::scene::Scene& s,
                                  const std::string& where);

}  // namespace demkit::cases
