#include "cases/bulk/welch.hpp"

#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>

namespace demkit::cases::bulk {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double quantile(double p, double df) {
  return boost::math::quantile(boost::math::students_t_distribution<double>(df), p);
}

// Welch–Satterthwaite degrees of freedom of a = s1^2/n1, b = s2^2/n2.
double welch_df(double a, std::size_t n1, double b, std::size_t n2) {
  const double den = a * a / static_cast<double>(n1 - 1) + b * b / static_cast<double>(n2 - 1);
  return den > 0 ? (a + b) * (a + b) / den : kNaN;
}

double detectable(double se, double df, double alpha, double power) {
  return (quantile(1 - alpha / 2, df) + quantile(power, df)) * se;
}

}  // namespace

Sample summarize(const std::vector<double>& v) {
  Sample s;
  double sum = 0;
  for (double x : v)
    if (std::isfinite(x)) {
      sum += x;
      ++s.n;
    }
  s.mean = s.n ? sum / static_cast<double>(s.n) : kNaN;
  s.sd = kNaN;
  if (s.n > 1) {
    double q = 0;
    for (double x : v)
      if (std::isfinite(x)) q += (x - s.mean) * (x - s.mean);
    s.sd = std::sqrt(q / static_cast<double>(s.n - 1));
  }
  return s;
}

Comparison welch(const Sample& run, const Sample& ref, double alpha, double power) {
  Comparison c;
  c.run = run;
  c.ref = ref;
  c.alpha = alpha;
  c.power = power;
  c.diff = run.mean - ref.mean;
  if (run.n < 2 || ref.n < 2 || !std::isfinite(run.sd) || !std::isfinite(ref.sd)) {
    c.verdict = "undecided";
    c.se = c.t = c.df = c.p = c.detectable = kNaN;
    return c;
  }
  const double a = run.sd * run.sd / static_cast<double>(run.n);
  const double b = ref.sd * ref.sd / static_cast<double>(ref.n);
  c.se = std::sqrt(a + b);
  if (c.se == 0) {  // no scatter on either side: equal or not, nothing in between
    c.t = c.diff == 0 ? 0 : std::copysign(INFINITY, c.diff);
    c.df = kNaN;
    c.p = c.diff == 0 ? 1 : 0;
    c.detectable = 0;
  } else {
    c.t = c.diff / c.se;
    c.df = welch_df(a, run.n, b, ref.n);
    const boost::math::students_t_distribution<double> T(c.df);
    c.p = 2 * boost::math::cdf(boost::math::complement(T, std::abs(c.t)));
    c.detectable = detectable(c.se, c.df, alpha, power);
  }
  c.verdict = c.p < alpha ? "deviate" : "agree";
  return c;
}

int seeds_to_detect(const Comparison& c, double difference) {
  const double s2 = c.ref.sd;
  const double s1 = std::isfinite(c.run.sd) ? c.run.sd : s2;
  if (!std::isfinite(s1) || !std::isfinite(s2) || !(difference > 0)) return 0;
  for (std::size_t n = 2; n <= 1000; ++n) {
    const double a = s1 * s1 / static_cast<double>(n), b = s2 * s2 / static_cast<double>(n);
    const double se = std::sqrt(a + b);
    if (se == 0) return static_cast<int>(n);
    if (detectable(se, welch_df(a, n, b, n), c.alpha, c.power) <= difference)
      return static_cast<int>(n);
  }
  return 0;
}

}  // namespace demkit::cases::bulk
