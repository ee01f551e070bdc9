// demkit oracles — bracketed root finding (GSL Brent + bisection polish).
//
// The event times of the collision oracles are roots of smooth scalar functions on an
// interval where the function is known to change sign (the callers bracket them on intervals
// of monotonicity). GSL's Brent–Dekker solver converges superlinearly; it is stopped when the
// bracket is within 2 ulp, then plain bisection shrinks it until the midpoint coincides with an
// end ("polish to machine precision"). GSL's error handler is never triggered: the bracket is
// checked before gsl_root_fsolver_set and non-finite values are intercepted in the wrapper
// (mapped to 0 and reported as an exception after the solver returns).
#include "detail/roots.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <cfloat>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace demkit::oracles::detail {
namespace {

struct Ctx {
  const std::function<double(double)>* f;
  bool bad = false;
};

double trampoline(double x, void* p) {
  auto* c = static_cast<Ctx*>(p);
  const double v = (*c->f)(x);
  if (std::isnan(v)) {
    c->bad = true;
    return 0.0;
  }
  if (std::isinf(v)) return v > 0 ? DBL_MAX : -DBL_MAX;
  return v;
}

bool opposite(double a, double b) {
  return (a < 0 && b > 0) || (a > 0 && b < 0);
}

}  // namespace

double brent_root(const std::function<double(double)>& f, double lo, double hi, double flo,
                  double fhi) {
  if (!(lo <= hi)) throw std::runtime_error("brent_root: lo > hi");
  // Re-evaluate the ends exactly as GSL will (its set() would call the error handler, i.e.
  // abort, on a bracket that does not straddle 0).
  flo = f(lo);
  fhi = f(hi);
  if (std::isnan(flo) || std::isnan(fhi)) throw std::runtime_error("brent_root: NaN at bracket");
  if (fhi == 0) return hi;
  if (flo == 0) return lo;
  if (!opposite(flo, fhi)) throw std::runtime_error("brent_root: root not bracketed");
  const double sign_hi = fhi > 0 ? 1.0 : -1.0;

  Ctx ctx{&f};
  gsl_function F;
  F.function = &trampoline;
  F.params = &ctx;
  std::unique_ptr<gsl_root_fsolver, decltype(&gsl_root_fsolver_free)> s(
      gsl_root_fsolver_alloc(gsl_root_fsolver_brent), &gsl_root_fsolver_free);
  if (!s) throw std::runtime_error("brent_root: allocation failed");
  double a = lo, b = hi;
  if (hi > lo) {
    gsl_root_fsolver_set(s.get(), &F, lo, hi);
    for (int it = 0; it < 200; ++it) {
      if (gsl_root_fsolver_iterate(s.get()) != GSL_SUCCESS) break;
      if (ctx.bad) throw std::runtime_error("brent_root: non-finite function value");
      a = gsl_root_fsolver_x_lower(s.get());
      b = gsl_root_fsolver_x_upper(s.get());
      if (gsl_root_test_interval(a, b, 0.0, 2 * DBL_EPSILON) == GSL_SUCCESS) break;
    }
  }
  // Polish: bisection on [a, b] keeping fb on the side of sign_hi.
  double fa = (*ctx.f)(a), fb = (*ctx.f)(b);
  if (std::isnan(fa) || std::isnan(fb)) throw std::runtime_error("brent_root: NaN");
  // Re-orient: the end whose sign equals sign(fhi) (or zero) is "b".
  auto side_hi = [&](double v) { return v == 0 || (v > 0) == (sign_hi > 0); };
  if (!side_hi(fb)) {
    if (side_hi(fa)) {
      std::swap(a, b);
      std::swap(fa, fb);
    } else {
      // Brent returned a bracket that lost the sign change (cannot happen for a continuous f):
      // fall back to the original bracket.
      a = lo;
      b = hi;
      fa = flo;
      fb = fhi;
    }
  }
  for (int it = 0; it < 200 && fb != 0; ++it) {
    const double m = 0.5 * (a + b);
    if (m == a || m == b) break;
    const double fm = (*ctx.f)(m);
    if (std::isnan(fm)) throw std::runtime_error("brent_root: NaN");
    if (side_hi(fm)) {
      b = m;
      fb = fm;
    } else {
      a = m;
      fa = fm;
    }
  }
  return b;
}

}  // namespace demkit::oracles::detail
