// Random sequential addition of bodies (the scene's "generate" objects; internal to
// reference/scene). Uniform centres whose bounding sphere lies inside the region, keeps "gap"
// from every body placed before (explicit ones included) and is clear of every wall: planes and
// the inside of cylinders are solid (a sphere behind them touches them), a disk is a thin plate
// and is kept clear on both sides, so no sphere of a generated body straddles a platen. Uniform
// random orientations (Shoemake). The random stream is a 64-bit Mersenne twister seeded with
// seed * 1000003 + (index of the generator among the generators), and uniform numbers are built
// from its bits directly, so a scene places the same bodies on every platform.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "reference/scene/read_bodies.hpp"
#include "reference/walls/wall_set.hpp"

namespace demkit::ref::scene::detail {

// The deterministic random stream of the generators: uniform doubles in [0, 1) from the top 53
// bits. (std::mt19937_64 is specified exactly by the standard; its distributions are not, so
// none is used.)
class SceneRandom {
public:
  explicit SceneRandom(std::uint64_t seed) : mt_(seed) {}
  double uniform() { return static_cast<double>(mt_() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }

private:
  std::mt19937_64 mt_;
};

// A sphere that generated bodies keep clear of.
struct Bound {
  V3 centre;
  double radius;
};

// Whether a sphere (centre x, radius r) is clear of every wall of `walls`, both sides of disks.
bool clear_of_walls(const WallSet& walls, const V3& x, double r);

struct GeneratorContext {
  Scene& scene;
  BodyFactory& factory;
  BodyNames& names;
  const Templates& templates;
  std::vector<Bound>& bounds;  // grows with every body placed
  int& max_type;
};

// Reads one "generate" object (the index-th generator of the scene) and adds its bodies.
void generate_bodies(const nlohmann::json& j, const std::string& where, std::size_t index,
                     GeneratorContext& c);

}  // namespace demkit::ref::scene::detail
