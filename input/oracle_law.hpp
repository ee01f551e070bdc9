// The one conversion from a SPEC §9 law block to the oracles' law (oracles::Law). It sits in its
// own target (demkit_input_oracles: input + oracles, never reference/) so that verify/ and
// cases/lib share it without either depending on the other.
#pragma once

#include "demkit/oracles/closed_forms.hpp"
#include "demkit/oracles/law.hpp"
#include "input/law_block.hpp"

namespace demkit::input {

oracles::Law to_oracle_law(const LawBlock& b, double mass_star);
// The block's friction_limit as the oracles name it.
oracles::FrictionLimit to_oracle_friction_limit(const LawBlock& b);

}  // namespace demkit::input
