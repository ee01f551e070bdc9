#include "verify/law_input.hpp"

#include "input/input_error.hpp"

namespace demkit::verify {

oracles::Law to_oracle_law(const input::TwoBodyBlock& b) {
  oracles::Law l{};
  l.k1 = b.law.k1;
  l.k2 = b.law.k2;
  l.f0 = b.law.f0;
  l.kadh = b.law.kadh;
  l.n = b.law.n;
  l.chi = b.law.chi;
  l.e = b.law.e;
  l.limit_force = b.law.limit_force;
  l.mass_star = b.mass_star;
  return l;
}

LawInput load_law(const std::string& path) {
  LawInput in;
  in.block = input::load_two_body_file(path, /*mass_required=*/false);
  if (in.block.law.e < 1.0 && !(in.block.mass_star > 0))
    throw input::InputError(path + ".mass_star: missing (required when e < 1: the dashpot needs m*)");
  in.law = to_oracle_law(in.block);
  return in;
}

}  // namespace demkit::verify
