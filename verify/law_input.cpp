#include "verify/law_input.hpp"

#include "input/input_error.hpp"
#include "input/oracle_law.hpp"

namespace demkit::verify {

oracles::Law to_oracle_law(const input::TwoBodyBlock& b) {
  return input::to_oracle_law(b.law, b.mass_star);
}

LawInput load_law(const std::string& path) {
  LawInput in;
  in.block = input::load_two_body_file(path, /*mass_required=*/false);
  if (in.block.law.e < 1.0 && !(in.block.mass_star > 0))
    throw input::InputError(path +
                            ".mass_star: missing (required when e < 1: the dashpot needs m*)");
  in.law = to_oracle_law(in.block);
  return in;
}

}  // namespace demkit::verify
