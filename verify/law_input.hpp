// verify's own adapter from the strict SPEC §9 block to the oracle's law. (cases/lib/adapters
// links the reference solver; verify judges other codes against the oracle alone.)
#pragma once

#include <string>

#include "demkit/oracles/law.hpp"
#include "input/law_block.hpp"

namespace demkit::verify {

struct LawInput {
  input::TwoBodyBlock block;
  oracles::Law law;
};

oracles::Law to_oracle_law(const input::TwoBodyBlock& b);

// Reads P.json (one SPEC §9 block). mass_star (or m1, m2) is required only when e < 1, where the
// dashpot needs it; otherwise it may be left out. Errors are input::InputError.
LawInput load_law(const std::string& path);

}  // namespace demkit::verify
