// The law file of `demkit verify` (P.json) and its oracle law (through input/oracle_law, the one
// LawBlock -> oracles::Law conversion, shared with cases/lib).
#pragma once

#include <string>

#include "demkit/oracles/law.hpp"
#include "input/law_block.hpp"

namespace demkit::verify {

struct LawInput {
  input::TwoBodyBlock block;
  oracles::Law law;
};

// input::to_oracle_law(b.law, b.mass_star).
oracles::Law to_oracle_law(const input::TwoBodyBlock& b);

// Reads P.json (one SPEC §9 block). mass_star (or m1, m2) is required only when e < 1, where the
// dashpot needs it; otherwise it may be left out. Errors are input::InputError.
LawInput load_law(const std::string& path);

}  // namespace demkit::verify
