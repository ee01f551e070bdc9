// The readers of a scene object's parts (internal to reference/scene; load_scene in scene.cpp
// calls them in order): walls, materials (the pair-law table), outputs. Bodies and generators:
// read_bodies.hpp, generator.hpp.
#pragma once

#include <string>
#include <vector>

#include "input/json_reader.hpp"
#include "reference/scene/scene.hpp"

namespace demkit::ref::scene::detail {

// "walls": adds every wall to s.system and its law block to s.wall_blocks; returns each wall's
// name in the time step messages.
std::vector<std::string> read_walls(input::ObjectReader& top, Scene& s);

// "materials" (or, without it, an inert placeholder law and s.has_pair_law = false): the pair
// laws of types 0 ... max(max_type, materials.types - 1) and s.pair_blocks; returns each type
// pair's name (types x types) in the time step messages.
std::vector<std::string> read_materials(input::ObjectReader& top, Scene& s, int max_type);

// "outputs" (needs the bodies and walls, which columns name).
void read_outputs(input::ObjectReader& top, Scene& s);

}  // namespace demkit::ref::scene::detail
