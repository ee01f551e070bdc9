// The error the solver throws when its state stops being finite (issue 10 item 4): a NaN or an
// infinity in a body's position, velocity or spin, found by a check every
// SolverOptions::finite_check_every steps (one pass over the bodies; nothing in the hot loop).
// The message names the step, the body and, when it has one, a contact of that body.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace demkit::ref {

struct NumericalError : std::runtime_error {
  NumericalError(const std::string& what, std::uint64_t step, std::size_t body)
      : std::runtime_error(what), step(step), body(body) {}
  std::uint64_t step;  // the step after which the check found it
  std::size_t body;    // the first body with a non-finite state
};

}  // namespace demkit::ref
