#include "verify/precision.hpp"

#include <algorithm>
#include <cmath>

#include "verify/model.hpp"

namespace demkit::verify {

std::vector<double> force_resolution(const oracles::Law& law, const Trace& tr) {
  std::vector<double> r(tr.rows(), 0.0);
  if (!tr.printed()) return r;
  LawModel m(law);
  for (std::size_t i = 0; i < tr.rows(); ++i) {
    const LawModel before = m;
    const double d = tr.delta[i], dd = tr.delta_dot[i];
    const double f = m.step(d, dd).f_n;
    const auto moved = [&](double di, double ddi) {
      LawModel c = before;
      return std::abs(c.step(di, ddi).f_n - f);
    };
    const double ud = tr.half_unit_delta[i], udd = tr.half_unit_delta_dot[i];
    const double s_d = ud > 0 ? std::max(moved(d + ud, dd), moved(d - ud, dd)) : 0.0;
    const double s_dd = udd > 0 ? std::max(moved(d, dd + udd), moved(d, dd - udd)) : 0.0;
    r[i] = tr.half_unit_f_n[i] + 2 * s_d + s_dd;
    if (!std::isfinite(r[i])) r[i] = INFINITY;
  }
  return r;
}

double round_up_1(double x) {
  if (!(x > 0) || !std::isfinite(x)) return x;
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  double m = std::ceil(x / p * (1 - 1e-12));
  return m * p;
}

}  // namespace demkit::verify
