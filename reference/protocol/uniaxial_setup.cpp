#include "reference/protocol/uniaxial_setup.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include "reference/body/clump.hpp"
#include "reference/solver/builder.hpp"

namespace demkit::ref::protocol {
namespace {

using V3 = Eigen::Vector3d;

class Random {
public:
  explicit Random(std::uint64_t seed) : mt_(seed) {}
  double uniform() { return static_cast<double>(mt_() >> 11) * 0x1.0p-53; }

private:
  std::mt19937_64 mt_;
};

// Shoemake's uniform random rotation from three uniform numbers.
Eigen::Quaterniond random_rotation(Random& rng) {
  const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1), t2 = 2 * std::numbers::pi * u2,
               t3 = 2 * std::numbers::pi * u3;
  Eigen::Quaterniond q(b * std::cos(t3), a * std::sin(t2), a * std::cos(t2), b * std::sin(t3));
  q.normalize();
  return q;
}

// Sphere centres of a placed body: the pair's input frame has the centres at (0, 0, +-c/2) and
// its centre of mass at the origin.
std::array<V3, 2> sphere_centres(const V3& x, const Eigen::Quaterniond& q, double c) {
  const V3 half = q * V3(0, 0, 0.5 * c);
  return {x + half, x - half};
}

struct Grid {
  double cell;
  std::unordered_map<std::uint64_t, std::vector<V3>> cells;
  static std::uint64_t key(long i, long j, long k) {
    return (static_cast<std::uint64_t>(i + (1 << 20)) << 42) |
           (static_cast<std::uint64_t>(j + (1 << 20)) << 21) |
           static_cast<std::uint64_t>(k + (1 << 20));
  }
  long idx(double v) const { return static_cast<long>(std::floor(v / cell)); }
  bool clear(const V3& x, double dmin) const {
    const long i = idx(x.x()), j = idx(x.y()), k = idx(x.z());
    for (long a = i - 1; a <= i + 1; ++a)
      for (long b = j - 1; b <= j + 1; ++b)
        for (long c = k - 1; c <= k + 1; ++c) {
          const auto it = cells.find(key(a, b, c));
          if (it == cells.end()) continue;
          for (const V3& y : it->second)
            if ((x - y).squaredNorm() < dmin * dmin) return false;
        }
    return true;
  }
  void add(const V3& x) { cells[key(idx(x.x()), idx(x.y()), idx(x.z()))].push_back(x); }
};

double hertz_wall_stiffness(const HertzMindlinParams& w, double m, double r, double v) {
  const double E_star = make_hertz_mindlin_coeffs(w).E_star;
  const double d = std::pow(15 * m * v * v / (16 * E_star * std::sqrt(r)), 0.4);
  return 2 * E_star * std::sqrt(r * d);
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

Placement rain_placement(const UniaxialParams& p, std::uint64_t seed, double rain_top,
                         double mould_top) {
  const auto& g = p.geometry;
  const double r = 0.5 * p.particle_diameter, R = g.mould_radius, Rr = R - g.rain_margin;
  Random rng(seed);
  Grid grid{p.particle_diameter, {}};
  Placement out;
  const long max_attempts = 1000L * p.particles + 100000;
  long attempts = 0;
  while (static_cast<int>(out.centre.size()) < p.particles) {
    if (++attempts > max_attempts)
      throw std::invalid_argument("rain: random sequential addition placed only " +
                                  std::to_string(out.centre.size()) + " of " +
                                  std::to_string(p.particles) +
                                  " particles (rain_solid_fraction too high for the region)");
    const double rho = Rr * std::sqrt(rng.uniform()), th = 2 * std::numbers::pi * rng.uniform();
    const double z = g.rain_margin + (rain_top - g.rain_margin) * rng.uniform();
    const V3 x(rho * std::cos(th), rho * std::sin(th), z);
    const Eigen::Quaterniond q = random_rotation(rng);
    const auto c = sphere_centres(x, q, p.centre_distance);
    bool ok = true;
    for (const V3& s : c) {
      const double rs = std::hypot(s.x(), s.y());
      ok = ok && rs + r <= R && s.z() - r >= 0 && s.z() + r <= mould_top && grid.clear(s, 2 * r);
    }
    if (!ok) continue;
    for (const V3& s : c)
      grid.add(s);
    out.centre.push_back(x);
    out.orientation.push_back(q);
  }
  return out;
}

UniaxialLayout uniaxial_layout(const UniaxialParams& p) {
  const auto& g = p.geometry;
  require(p.particles > 0, "particles: must be > 0");
  require(p.particle_diameter > 0 && p.centre_distance >= 0 &&
              p.centre_distance < p.particle_diameter,
          "particle: need diameter > 0 and 0 <= centre_distance < diameter");
  require(g.rain_margin > 0 && g.rain_margin < g.mould_radius,
          "geometry.rain_margin: must be in (0, mould_radius)");
  require(g.rain_solid_fraction > 0 && g.rain_solid_fraction < 0.4,
          "geometry.rain_solid_fraction: must be in (0, 0.4)");
  require(g.platen_radius >= g.mould_radius, "geometry.platen_radius: must be >= mould_radius");
  UniaxialLayout L;
  const Clump pair = paired_particle(p.particle_diameter, p.centre_distance, p.density);
  const double Rr = g.mould_radius - g.rain_margin;
  L.body_volume = pair.volume;
  L.body_mass = pair.mass;
  L.solid_volume = p.particles * pair.volume;
  L.area = std::numbers::pi * g.mould_radius * g.mould_radius;
  L.rain_top =
      g.rain_margin + L.solid_volume / (g.rain_solid_fraction * std::numbers::pi * Rr * Rr);
  L.mould_top = L.rain_top + g.mould_above_rain;
  L.park_height = L.mould_top + 5e-3;
  L.weight = p.particles * pair.mass * p.gravity;
  L.spheres = static_cast<std::size_t>(p.particles) * pair.size();

  // Time step (SPEC §5) and what it is for the walls.
  auto& D = L.dt;
  const double m = pair.mass, r = 0.5 * p.particle_diameter;
  require(p.law.n == 1.0, "law.n: the uniaxial protocol's time-step rule needs n = 1 (the paper)");
  require(p.law.chi == 1.0,
          "law.chi: the uniaxial protocol's time-step rule needs chi = 1 (the paper): kadh is then "
          "the adhesive branch's stiffness");
  // [choice] the stiffest branch: SPEC §5 names k2 only, but with n = chi = 1 the law's branches
  // have the stiffnesses k1 (loading), k2 (unloading) and kadh (the adhesive branch, beyond the
  // pull-off), and a pair of bodies of mass m on a branch of stiffness k (reduced mass
  // m* = m/2) is stable for dt < sqrt(2 m*/k) = sqrt(m/k). So the rule takes
  // k_pair = max(k2, kadh) (k1 <= k2; kt = 2/7 k1 < k2): dt = dt_factor sqrt(m/k_pair), which is
  // SPEC's sqrt(m/k2) for every set with kadh <= k2 (the paper's calibrated set and scans).
  D.k_pair = std::max(p.law.k2, p.law.kadh);
  D.pair_scale = std::sqrt(m / p.law.k2);
  D.stiff_scale = std::sqrt(m / D.k_pair);
  D.v_impact = std::sqrt(2 * p.gravity * L.mould_top);
  for (const auto* w : {&p.bottom, &p.mould, &p.top})
    D.k_wall = std::max(D.k_wall, hertz_wall_stiffness(*w, m, r, std::max(D.v_impact, 1e-3)));
  D.wall_scale = std::sqrt(m / D.k_wall);
  D.dt = p.dt ? *p.dt : p.dt_factor * D.stiff_scale;
  D.wall_rule_dt = p.dt_factor * std::sqrt(m / std::max(D.k_pair, D.k_wall));
  const char* const branch = p.law.kadh > p.law.k2 ? "kadh" : "k2";
  std::ostringstream w;
  w.precision(3);
  require(D.dt > 0, "dt: must be > 0");
  if (D.dt > D.stiff_scale || D.dt > std::sqrt(2 * m / D.k_wall)) {
    w << (p.dt ? "dt" : "dt_factor") << ": dt = " << D.dt << " s is unstable (limit sqrt(m/"
      << branch << ") = " << D.stiff_scale << " s for the pairs"
      << (p.law.kadh > p.law.k2 ? "' adhesive branch, kadh > k2" : "")
      << ", sqrt(2 m/k_wall) = " << std::sqrt(2 * m / D.k_wall) << " s for the Hertz walls)";
    throw std::invalid_argument(w.str());
  }
  if (D.dt > 0.3 * D.stiff_scale) {
    w << "dt = " << D.dt << " s is " << D.dt / D.stiff_scale << " sqrt(m/" << branch << ") (> 0.3"
      << (p.law.kadh > p.law.k2 ? "; kadh > k2: the adhesive branch is the stiffest)" : ")");
    D.warnings.push_back(w.str());
    w.str("");
  }
  if (D.dt > D.wall_rule_dt * (1 + 1e-12)) {
    w << "dt = " << D.dt << " s is " << D.dt / D.wall_scale
      << " sqrt(m/k_wall) for the Hertz–Mindlin walls (k_wall = " << D.k_wall
      << " N/m at the rain's impact speed " << D.v_impact
      << " m/s); a largest-stiffness rule would take " << D.wall_rule_dt
      << " s. Kept: " << D.dt / D.stiff_scale << " sqrt(m/" << branch << ") from the pairs' "
      << branch << " alone"
      << (p.dt ? " (the case's dt)" : " (the case's dt_factor; SPEC §5's default is 0.1)")
      << (D.dt > 0.3 * D.wall_scale ? ", ABOVE 0.3 sqrt(m/k_wall)" : ", below 0.3 sqrt(m/k_wall)");
    D.warnings.push_back(w.str());
  }
  return L;
}

DemSystem build_uniaxial_system(const UniaxialParams& p, std::uint64_t seed, UniaxialLayout& L) {
  L = uniaxial_layout(p);
  const auto& g = p.geometry;
  const Clump pair = paired_particle(p.particle_diameter, p.centre_distance, p.density);
  DemSystem s;
  set_uniform_law(s, p.law);
  s.gravity = V3(0, 0, -p.gravity);
  s.dt = L.dt.dt;
  const Placement pl = rain_placement(p, seed, L.rain_top, L.mould_top);
  for (std::size_t i = 0; i < pl.centre.size(); ++i)
    add_clump_body(s, pair, pl.centre[i], pl.orientation[i]);
  if (s.spheres.size() != L.spheres) throw std::logic_error("uniaxial: sphere count");
  L.bottom = add_wall(s, WallGeometry::plane(V3::Zero(), V3::UnitZ()), p.bottom, "bottom");
  L.mould = add_wall(
      s, WallGeometry::cylinder_inside(V3::Zero(), V3::UnitZ(), g.mould_radius, 0.0, L.mould_top),
      p.mould, "mould");
  L.top = add_wall(s, WallGeometry::disk(V3(0, 0, L.park_height), -V3::UnitZ(), g.platen_radius),
                   p.top, "top");
  s.walls.set_area(L.top, L.area);
  s.walls.set_area(L.bottom, L.area);
  return s;
}

}  // namespace demkit::ref::protocol
