// The force tolerance of every force verdict (trace, plug-in, replay), scaled to the force level
// of the contact:
//
//   normal      |f_n - f_oracle| <= rtol |f_oracle| + atol_rel F
//   tangential  |f_t - f_oracle| <= rtol |f_oracle| + atol_rel T
//
//   F = max over the path of |f_n|, |f_hys|, |f_nd| and |f0|            (ForceLevel::normal)
//   T = max(mu max(F, kadh delta^chi), max |f_t|) on the ramp, F if 0   (ForceLevel::tangential)
//
// Why these scales. A correct code and the oracle compute each force from the same terms
// (f0, k1 delta^n or k2 delta^n - k2 delta_p^n, kadh delta^chi, beta delta_dot, and for f_t the
// spring kt s, beta_t v_t and the Coulomb limit), in a different order: their difference is a
// few ulp of the largest term, not of the result. The result can be 0 (or nearly) where the terms
// are not: the eq13 limit mu |f_hys + kadh delta^chi - f0| is exactly 0 on the adhesive branch
// in exact arithmetic, but 1e-19 N of round-off of terms of 1e-3 N in any real code; f_n crosses
// 0 where f_hys and f_nd cancel. So the atol term is scaled by the size of the terms, never by
// the result: F bounds every normal term (on the k2 line the terms k2 delta^n and k2 delta_p^n
// are each <= (k2/k1) k1 delta_max^n <= 2 (k2/k1) F, so their round-off is <= 4 eps k2/k1 F
// ~ 1e-13 F for k2/k1 = 100),
// and mu max(F, kadh delta^chi) bounds the limit's terms times mu (on the adhesive branch
// kadh delta^chi = f0 - f_hys <= 2F, off it the term is counted as it is). F = 0 only on a path
// never in contact with f0 = 0, where SPEC's force is exactly 0; T falls back to F when
// mu max(...) and every f_t are 0 (mu = 0, where the limit and f_t are exactly 0). The old
// tangential scale, max |f_t| of the oracle on the ramp, was 0 exactly where the limit is 0, so
// correct plug-ins failed on 1e-19 N (issue 21).
//
// Defaults rtol = atol_rel = 1e-6 (docs/validating-your-code.md, "Tolerances"): a correct
// double-precision code agrees to ~1e-11 of F even when its overlap rate is a backward
// difference of positions (LIGGGHTS, measured), the false-alarm catalogue
// (plugins/variants/, verify/tests/test_variants.cpp) to round-off, and a trace printed with
// 9 significant digits to ~1e-8 (measured by test_tolerance), while the smallest fault of the
// catalogue moves the force by >= 4e-4 of F on the standard path (measured by test_tolerance):
// 100x margin on both sides. Single-precision codes need --atol ~ 1e-7 n k2/k1 (float rounding
// of delta - delta_p).
#pragma once

namespace demkit::verify {

struct Tolerance {
  double rtol = 1e-6;
  double atol_rel = 1e-6;
  double bound(double f_oracle, double scale) const;
  bool within(double err, double f_oracle, double scale) const;
};

// The force levels F and T above, accumulated along one path from the oracle's forces.
struct ForceLevel {
  double normal = 0;      // F (N)
  double tangential = 0;  // T (N)
  explicit ForceLevel(double f0 = 0);
  void add_normal(double f_n, double f_hys, double f_nd);
  // After the ramp: mu, kadh delta^chi at the ramp's overlap, the largest |f_t| of the oracle.
  void set_tangential(double mu, double kadh_term, double max_f_t);
};

}  // namespace demkit::verify
