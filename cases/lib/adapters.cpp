#include "cases/lib/adapters.hpp"

#include "reference/scene/scene.hpp"
#include "verify/law_input.hpp"

namespace demkit::cases {

ref::EepaParams to_reference(const input::LawBlock& b) { return ref::scene::eepa_params(b); }

ref::HertzMindlinParams to_reference(const input::HertzMindlinBlock& b) {
  ref::HertzMindlinParams p;
  p.G = b.G;
  p.nu = b.nu;
  p.G_wall = b.G_wall;
  p.nu_wall = b.nu_wall;
  p.mu_wall = b.mu_wall;
  p.e = b.e;
  return p;
}

oracles::Law to_oracle(const input::LawBlock& b, double mass_star) {
  input::TwoBodyBlock t;
  t.law = b;
  t.mass_star = mass_star;
  return verify::to_oracle_law(t);
}

}  // namespace demkit::cases
