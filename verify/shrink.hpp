// Shrinking a failing test path to a minimal counterexample: truncation after the failing
// step, delta-debugging removal of chunks of steps (halves, quarters, ... single steps), then
// simplification of values (delta_dot -> 0, delta and v_t rounded to few decimals of
// delta_c), repeated until nothing changes. Every candidate is kept only if it still fails.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>

#include "verify/drive_path.hpp"
#include "verify/plugin_check.hpp"

namespace demkit::verify {

using FailCheck = std::function<std::optional<Mismatch>(const DrivePath&)>;

struct ShrinkResult {
  DrivePath path;
  Mismatch mismatch;
  std::size_t evaluations = 0;
};

ShrinkResult shrink(const DrivePath& failing, const Mismatch& m, const FailCheck& fails,
                    double delta_c);

}  // namespace demkit::verify
