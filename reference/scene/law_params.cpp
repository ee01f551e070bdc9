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
  p.friction_limit = b.total_normal_limit ? FrictionLimit::total_normal : FrictionLimit::eq13;
  p.limit_force = b.limit_force;
  return p;
}

HertzMindlinParams hertz_mindlin_params(const input::HertzMindlinBlock& b) {
  HertzMindlinParams p;
  p.G = b.G;
  p.nu = b.nu;
  p.G_wall = b.G_wall;
  p.nu_wall = b.nu_wall;
  p.mu_wall = b.mu_wall;
  p.e = b.e;
  return p;
}

}  // namespace demkit::ref::scene
