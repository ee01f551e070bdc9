#include "reference/contact/law.hpp"

#include <stdexcept>

namespace demkit::ref {

namespace {

// The EEPA law of p, for a pair or a wall (the same coefficients either way).
ContactLaw eepa_law(const EepaParams& p) {
  ContactLaw l;
  l.kind = LawKind::eepa;
  l.eepa = make_eepa_coeffs(p);
  l.tangential = p.mu > 0 && p.kt > 0;
  l.clamp_tension = l.eepa.clamp_tension;
  l.mu_r = p.mu_r;
  return l;
}

}  // namespace

PairLaw make_pair_law(const EepaParams& p) {
  return {eepa_law(p)};
}

PairLaw make_hertz_mindlin_pair_law(double G, double nu, double mu, double e) {
  HertzMindlinParams p;
  p.G = p.G_wall = G;
  p.nu = p.nu_wall = nu;
  p.mu_wall = mu;
  p.e = e;
  PairLaw l;
  l.kind = LawKind::hertz_mindlin;
  l.hm = make_hertz_mindlin_coeffs(p);
  l.tangential = mu > 0;
  return l;
}

WallLaw make_wall_law(const HertzMindlinParams& p, bool clamp_tension, double mu_r) {
  if (!(mu_r >= 0)) throw std::invalid_argument("make_wall_law: mu_r must be >= 0");
  WallLaw l;
  l.kind = LawKind::hertz_mindlin;
  l.hm = make_hertz_mindlin_coeffs(p);
  l.tangential = p.mu_wall > 0;
  l.clamp_tension = clamp_tension;
  l.mu_r = mu_r;
  return l;
}

WallLaw make_linear_wall_law(const EepaParams& p) {
  if (p.k1 != p.k2 || p.f0 != 0 || p.kadh != 0)
    throw std::invalid_argument(
        "make_linear_wall_law: a wall law is elastic without adhesion (k1 = k2, f0 = kadh = 0)");
  return {eepa_law(p)};
}

}  // namespace demkit::ref
