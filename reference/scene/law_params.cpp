#include "reference/scene/law_params.hpp"

namespace demkit::ref::scene {

EepaParams eepa_params(const input::LawBlock& b) {
  EepaParams p;
  p.k1 = b.k1;
  p.k2 = b.k2;
  p.f0 = b.f0;
  p.kadh = b.kadh;
  p.n = b.n;
  p.chi = b.chi;
  p.e = b.e;
  p.kt = b.kt;
  p.mu = b.mu;
  p.mu_r = b.mu_r;
  p.friction_limit = b.friction_limit == "total-normal"      ? FrictionLimit::total_normal
                     : b.friction_limit == "positive-normal" ? FrictionLimit::positive_normal
                                                             : FrictionLimit::eq13;
  p.limit_force = b.limit_force;
  return p;
}

HertzMindlinParams hertz_mindlin_params(const input::HertzMindlinBlock& b) {
  return {.G = b.G,
          .nu = b.nu,
          .G_wall = b.G_wall,
          .nu_wall = b.nu_wall,
          .mu_wall = b.mu_wall,
          .e = b.e};
}

}  // namespace demkit::ref::scene
