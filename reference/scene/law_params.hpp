// SPEC §9 law blocks (read by input/) -> the reference solver's parameters: the one conversion,
// used by the scene readers, the case runner and the CLI.
#pragma once

#include "input/law_block.hpp"
#include "reference/contact/params.hpp"

namespace demkit::ref::scene {

EepaParams eepa_params(const input::LawBlock& b);
HertzMindlinParams hertz_mindlin_params(const input::HertzMindlinBlock& b);

}  // namespace demkit::ref::scene
