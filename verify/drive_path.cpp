#include "verify/drive_path.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "input/csv.hpp"

namespace demkit::verify {

PathScale path_scale(const oracles::Law& law, std::optional<double> given) {
  PathScale s;
  s.delta_c =
      given ? *given : (law.f0 < 0 ? std::pow(10 * std::abs(law.f0) / law.k1, 1.0 / law.n) : 1e-5);
  if (law.mass_star > 0) {
    const double k = law.k1 * law.n * std::pow(s.delta_c, law.n - 1);
    s.dt = 0.05 / std::sqrt(k / law.mass_star);
  } else {
    s.dt = 1e-6;
  }
  return s;
}

DrivePath random_path(std::mt19937_64& g, const PathScale& sc, double ramp_probability) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto uni = [&](double a, double b) { return a + (b - a) * u(g); };
  auto pick = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(g); };
  const double dc = sc.delta_c;
  DrivePath p;
  p.dt = sc.dt;
  const bool quasi_static = u(g) < 0.2;
  double cur = u(g) < 0.5 ? 0.0 : -uni(0.0, 0.2) * dc, top = 0;
  const int segments = pick(2, 7);
  for (int k = 0; k < segments; ++k) {
    double target;
    const int kind = cur <= 0 ? (u(g) < 0.85 ? 0 : 5) : pick(0, 5);
    switch (kind) {
    case 0:  // virgin load (a fresh contact after a separation: to above or below the old top)
      target = cur > 0 ? std::max(top, cur) * uni(1.05, 2.0)
                       : (top > 0 ? top * uni(0.3, 2.0) : uni(0.2, 1.0) * dc);
      break;
    case 1:
      target = cur * uni(0.5, 0.99);
      break;  // partial unload
    case 2:
      target = cur * uni(0.01, 0.5);
      break;  // deep unload (adhesive)
    case 3:
      target = cur + uni(0.1, 1.5) * (std::max(top, cur) - cur + 0.1 * dc);
      break;  // reload
    case 4:
      target = u(g) < 0.3 ? 0.0 : -uni(0.0, 0.2) * dc;
      break;  // separation
    default:
      target = uni(1e-6, 1e-3) * dc;
      break;  // a tiny touch
    }
    const int n = pick(1, 6);
    for (int i = 1; i <= n; ++i) {
      const double d = i == n ? target : cur + (target - cur) * i / n;
      const double prev = p.steps.empty() ? cur : p.steps.back().delta;
      p.steps.push_back({d, quasi_static ? 0.0 : (d - prev) / p.dt});
    }
    cur = target;
    top = std::max(top, cur);
  }
  if (u(g) < ramp_probability) {
    p.ramp_steps = static_cast<std::size_t>(pick(2, 20));
    p.ramp_v =
        uni(0.05, 4.0) * dc / (static_cast<double>(p.ramp_steps) * p.dt) * (u(g) < 0.5 ? 1 : -1);
  }
  return p;
}

DrivePath standard_path(const PathScale& sc) {
  const double w[] = {-0.05, 1.0, 0.8, 1.2, 0.25, 1.5, -0.1, 0.5, -0.05};
  DrivePath p;
  p.dt = sc.dt;
  p.steps.push_back({w[0] * sc.delta_c, 0.0});
  for (std::size_t k = 1; k < std::size(w); ++k) {
    const int n = static_cast<int>(std::lround(std::abs(w[k] - w[k - 1]) / 0.01));
    for (int i = 1; i <= n; ++i) {
      const double d = (w[k - 1] + (w[k] - w[k - 1]) * i / n) * sc.delta_c;
      p.steps.push_back({d, (d - p.steps.back().delta) / p.dt});
    }
  }
  return p;
}

namespace {
// Shortest text that reads back to the same double.
std::string num(double x) {
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, x);
  return std::string(b, r.ptr);
}
}  // namespace

std::string path_csv(const DrivePath& p) {
  std::string out = "t,delta,delta_dot,v_t\n";
  std::size_t k = 0;
  for (const auto& s : p.steps)
    out +=
        num(static_cast<double>(++k) * p.dt) + "," + num(s.delta) + "," + num(s.delta_dot) + ",0\n";
  const double d = p.steps.empty() ? 0.0 : p.steps.back().delta;
  for (std::size_t i = 0; i < p.ramp_steps; ++i)
    out += num(static_cast<double>(++k) * p.dt) + "," + num(d) + ",0," + num(p.ramp_v) + "\n";
  return out;
}

}  // namespace demkit::verify

namespace demkit::verify {

DrivePath read_path_file(const std::string& file) {
  const auto csv =
      input::read_csv(file, {"t", "delta"}, {"delta_dot", "v_t"}, /*allow_extra=*/true);
  const auto& t = csv.columns[csv.column("t")];
  const auto& d = csv.columns[csv.column("delta")];
  const int cdd = csv.column("delta_dot"), cvt = csv.column("v_t");
  auto where = [&](std::size_t i, const char* col) {
    return file + ":" + std::to_string(csv.line[i]) + ": column '" + col + "': ";
  };
  DrivePath p;
  const std::size_t n = csv.rows();
  std::size_t normal = n;
  if (cvt >= 0)
    while (normal > 0 && csv.columns[cvt][normal - 1] != 0.0)
      --normal;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0 && t[i] < t[i - 1]) throw input::InputError(where(i, "t") + "must not decrease");
    const double dd = cdd >= 0 ? csv.columns[cdd][i] : 0.0;
    if (i < normal) {
      if (cvt >= 0 && csv.columns[cvt][i] != 0.0)
        throw input::InputError(where(i, "v_t") +
                                "a tangential ramp (v_t != 0) must be the trailing rows");
      p.steps.push_back({d[i], dd});
      p.t.push_back(t[i]);
      p.line.push_back(csv.line[i]);
      continue;
    }
    if (normal == 0 || !(d[normal - 1] > 0) || d[i] != d[normal - 1])
      throw input::InputError(where(i, "delta") +
                              "a tangential ramp must stay at the last normal row's delta > 0");
    if (dd != 0.0)
      throw input::InputError(where(i, "delta_dot") + "must be 0 on a tangential ramp");
    if (csv.columns[cvt][i] != csv.columns[cvt][normal])
      throw input::InputError(where(i, "v_t") + "must be constant on a tangential ramp");
  }
  p.ramp_steps = n - normal;
  p.ramp_v = p.ramp_steps ? csv.columns[cvt][normal] : 0.0;
  p.dt = n > 1 && t[n - 1] > t[0] ? (t[n - 1] - t[0]) / static_cast<double>(n - 1) : 1e-6;
  return p;
}

}  // namespace demkit::verify
