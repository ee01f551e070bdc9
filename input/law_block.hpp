// The contact-law blocks of SPEC §9, read strictly and validated against the ranges of SPEC §1–4.
// This layer is neutral: reference/ and oracles/ each get their own parameter struct from it
// (the conversions: reference/scene/law_params for the solver, input/oracle_law for the oracles),
// so the two derivations share no code.
#pragma once

#include <optional>
#include <string>

#include "input/json_reader.hpp"

namespace demkit::input {

struct LawBlock {
  double k1 = 0, k2 = 0, f0 = 0, kadh = 0, n = 1, chi = 1, e = 1;
  double kt = 0, mu = 0, mu_r = 0;
  // friction_limit: "eq13" | "total-normal" (SPEC §2) | "positive-normal" (mu max(f_n, 0), the
  // paper's Fig. 22 "fct <= mu Fn" read literally; a kit variant beyond SPEC)
  std::string friction_limit = "eq13";
  bool limit_force = false;
};

// A two-body block: the law plus the bodies' masses and radius.
struct TwoBodyBlock {
  LawBlock law;
  double mass_star = 0;          // kg: given, or m1 m2/(m1 + m2)
  std::optional<double> m1, m2;  // kg, when given
  std::optional<double> radius;  // m, for rolling and Hertz
};

struct HertzMindlinBlock {
  double G = 1e7, nu = 0.3, G_wall = 1e10, nu_wall = 0.25, mu_wall = 0, e = 1;
};

// SPEC §4 Hertz–Mindlin between two particles of one material (materials.pairs[].hertz_mindlin).
struct HertzMindlinPairBlock {
  double G = 0, nu = 0, mu = 0, e = 1;
};

// Reads the SPEC §9 law keys from `r` (does not call finish()). Required: k1, k2, f0, kadh, e.
LawBlock read_law(ObjectReader& r);
// Reads law + mass_star | (m1, m2) + optional radius (does not call finish()).
TwoBodyBlock read_two_body(ObjectReader& r, bool mass_required = true);
HertzMindlinBlock read_hertz_mindlin(ObjectReader& r);
// Required: G, nu, e; optional mu (default 0). Does not call finish().
HertzMindlinPairBlock read_hertz_mindlin_pair(ObjectReader& r);

// Whole-file forms used by the CLI: a file that is exactly one such block.
TwoBodyBlock load_two_body_file(const std::string& path, bool mass_required = true);

}  // namespace demkit::input
