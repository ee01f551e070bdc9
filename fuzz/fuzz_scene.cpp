// Target: a scene JSON (the "scene" object of a scene case), loaded into the solver's system as
// demkit run does before the first step.
#include "fuzz/fuzz_common.hpp"
#include "reference/scene/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = demkit::fuzz::write_scratch(data, size, "scene.json");
  demkit::fuzz::guarded([&] { demkit::ref::scene::load_scene_file(file); });
  return 0;
}
