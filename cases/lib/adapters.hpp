// The only place where the neutral input blocks meet both derivations: one adapter to the
// reference solver's parameters, one to the oracles' law. Nothing else links both.
#pragma once

#include "demkit/oracles/law.hpp"
#include "reference/contact/params.hpp"
#include "input/law_block.hpp"

namespace demkit::cases {

ref::EepaParams to_reference(const input::LawBlock& b);
ref::HertzMindlinParams to_reference(const input::HertzMindlinBlock& b);
oracles::Law to_oracle(const input::LawBlock& b, double mass_star);

}  // namespace demkit::cases
