#include "input/law_block.hpp"

#include <cmath>
#include <sstream>
#include <utility>

namespace demkit::input {
namespace {
constexpr double kMaxExponent = 10;
std::string num(double x) {
  std::ostringstream o;
  o.precision(10);
  o << x;
  return o.str();
}
}  // namespace

LawBlock read_law(ObjectReader& r) {
  LawBlock b;
  b.k1 = r.number("k1");
  if (!(b.k1 > 0)) r.fail("k1", "must be > 0 (got " + num(b.k1) + ")");
  b.k2 = r.number("k2");
  if (!(b.k2 >= b.k1))
    r.fail("k2", "must be >= k1 (got k2 = " + num(b.k2) + ", k1 = " + num(b.k1) + ")");
  b.f0 = r.number("f0");
  if (!(b.f0 <= 0)) r.fail("f0", "must be <= 0, negative = attractive (got " + num(b.f0) + ")");
  b.kadh = r.number("kadh");
  if (!(b.kadh >= 0)) r.fail("kadh", "must be >= 0 (got " + num(b.kadh) + ")");
  // exponents above kMaxExponent are no DEM law: overlaps ~1e-6 m to such powers leave the
  // double range, and the oracles' root finders then never converge
  b.n = r.number_or("n", 1.0);
  if (!(b.n > 0 && b.n <= kMaxExponent)) r.fail("n", "must be in (0, 10] (got " + num(b.n) + ")");
  b.chi = r.number_or("chi", b.n);
  if (!(b.chi > 0 && b.chi <= kMaxExponent))
    r.fail("chi", "must be in (0, 10] (got " + num(b.chi) + ")");
  b.e = r.number("e");
  if (!(b.e > 0 && b.e <= 1)) r.fail("e", "must be in (0, 1] (got " + num(b.e) + ")");
  b.kt = r.number_or("kt", 2.0 / 7.0 * b.k1);
  if (!(b.kt >= 0)) r.fail("kt", "must be >= 0 (got " + num(b.kt) + ")");
  b.mu = r.number_or("mu", 0.0);
  if (!(b.mu >= 0)) r.fail("mu", "must be >= 0 (got " + num(b.mu) + ")");
  b.mu_r = r.number_or("mu_r", 0.0);
  if (!(b.mu_r >= 0)) r.fail("mu_r", "must be >= 0 (got " + num(b.mu_r) + ")");
  const std::string fl = r.string_or("friction_limit", "eq13");
  if (fl != "eq13" && fl != "total-normal" && fl != "positive-normal")
    r.fail("friction_limit",
           "must be \"eq13\", \"total-normal\" or \"positive-normal\" (got \"" + fl + "\")");
  b.friction_limit = fl;
  b.limit_force = r.boolean_or("limit_force", false);
  return b;
}

TwoBodyBlock read_two_body(ObjectReader& r, bool mass_required) {
  TwoBodyBlock t;
  t.law = read_law(r);
  const bool has_ms = r.has("mass_star"), has_m1 = r.has("m1"), has_m2 = r.has("m2");
  if (has_ms && (has_m1 || has_m2))
    r.fail("mass_star", "give either mass_star or m1 and m2, not both");
  if (has_ms) {
    t.mass_star = r.number("mass_star");
    if (!(t.mass_star > 0)) r.fail("mass_star", "must be > 0 (got " + num(t.mass_star) + ")");
  } else if (has_m1 || has_m2) {
    t.m1 = r.number("m1");
    t.m2 = r.number("m2");
    if (!(*t.m1 > 0)) r.fail("m1", "must be > 0 (got " + num(*t.m1) + ")");
    if (!(*t.m2 > 0)) r.fail("m2", "must be > 0 (got " + num(*t.m2) + ")");
    t.mass_star = 1 / (1 / *t.m1 + 1 / *t.m2);  // m1 m2 / (m1 + m2) without overflowing m1 m2
    if (!(t.mass_star > 0 && std::isfinite(t.mass_star)))
      r.fail("m1", "m1 m2 / (m1 + m2) must be a finite number > 0 (got " + num(t.mass_star) + ")");
  } else if (mass_required) {
    r.fail("mass_star", "missing (required: mass_star, or m1 and m2)");
  }
  // the contact's time scale sqrt(m*/k) must be a finite number > 0 for every stiffness (the
  // oracles and the dt rules divide by it)
  if (t.mass_star > 0)
    for (const auto& [key, k] : {std::pair{"k1", t.law.k1}, {"k2", t.law.k2}, {"kt", t.law.kt}}) {
      const double w2 = k / t.mass_star;
      if (k > 0 && !(std::isfinite(w2) && w2 > 0 && std::isfinite(std::sqrt(t.mass_star / k))))
        r.fail(key, "with mass_star = " + num(t.mass_star) + " kg gives a time scale sqrt(m*/" +
                        key + ") outside the double range");
    }
  if (r.has("radius")) {
    t.radius = r.number("radius");
    if (!(*t.radius > 0)) r.fail("radius", "must be > 0 (got " + num(*t.radius) + ")");
  }
  return t;
}

HertzMindlinBlock read_hertz_mindlin(ObjectReader& r) {
  HertzMindlinBlock h;
  h.G = r.number_or("G", h.G);
  if (!(h.G > 0)) r.fail("G", "must be > 0 (got " + num(h.G) + ")");
  h.nu = r.number_or("nu", h.nu);
  if (!(h.nu > -1 && h.nu < 0.5)) r.fail("nu", "must be in (-1, 0.5) (got " + num(h.nu) + ")");
  h.G_wall = r.number_or("G_wall", h.G_wall);
  if (!(h.G_wall > 0)) r.fail("G_wall", "must be > 0 (got " + num(h.G_wall) + ")");
  h.nu_wall = r.number_or("nu_wall", h.nu_wall);
  if (!(h.nu_wall > -1 && h.nu_wall < 0.5))
    r.fail("nu_wall", "must be in (-1, 0.5) (got " + num(h.nu_wall) + ")");
  h.mu_wall = r.number_or("mu_wall", h.mu_wall);
  if (!(h.mu_wall >= 0)) r.fail("mu_wall", "must be >= 0 (got " + num(h.mu_wall) + ")");
  h.e = r.number("e");
  if (!(h.e > 0 && h.e <= 1)) r.fail("e", "must be in (0, 1] (got " + num(h.e) + ")");
  return h;
}

HertzMindlinPairBlock read_hertz_mindlin_pair(ObjectReader& r) {
  HertzMindlinPairBlock h;
  h.G = r.number("G");
  if (!(h.G > 0)) r.fail("G", "must be > 0 (got " + num(h.G) + ")");
  h.nu = r.number("nu");
  if (!(h.nu > -1 && h.nu < 0.5)) r.fail("nu", "must be in (-1, 0.5) (got " + num(h.nu) + ")");
  h.mu = r.number_or("mu", h.mu);
  if (!(h.mu >= 0)) r.fail("mu", "must be >= 0 (got " + num(h.mu) + ")");
  h.e = r.number("e");
  if (!(h.e > 0 && h.e <= 1)) r.fail("e", "must be in (0, 1] (got " + num(h.e) + ")");
  return h;
}

TwoBodyBlock load_two_body_file(const std::string& path, bool mass_required) {
  const auto j = load_json_file(path);
  ObjectReader r(j, path);
  auto t = read_two_body(r, mass_required);
  r.finish();
  return t;
}

}  // namespace demkit::input
