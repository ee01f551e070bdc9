// The one error type of user input: its message names the field (or file:line) and the rule.
// Commands turn it into one line on stderr and exit code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace demkit::input {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace demkit::input
