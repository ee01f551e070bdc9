#include "reference/solver/builder.hpp"

#include <numbers>
#include <stdexcept>

namespace demkit::ref {

void set_uniform_law(DemSystem& s, const EepaParams& p, int types) {
  s.types = types;
  s.pair_law.assign(static_cast<std::size_t>(types * types), make_pair_law(p));
}

void set_pair_law(DemSystem& s, int a, int b, const PairLaw& law) {
  const std::size_t T = static_cast<std::size_t>(s.types);
  if (a < 0 || b < 0 || a >= s.types || b >= s.types || s.pair_law.size() != T * T)
    throw std::invalid_argument("set_pair_law: type outside the pair-law table");
  s.pair_law[static_cast<std::size_t>(a) * T + static_cast<std::size_t>(b)] = law;
  s.pair_law[static_cast<std::size_t>(b) * T + static_cast<std::size_t>(a)] = law;
}

void set_hertz_mindlin_pair(DemSystem& s, int a, int b, double G, double nu, double mu, double e) {
  set_pair_law(s, a, b, make_hertz_mindlin_pair_law(G, nu, mu, e));
}

std::uint32_t add_sphere_body(DemSystem& s, const Eigen::Vector3d& x, double r, double rho,
                              std::uint8_t type, const Eigen::Vector3d& v,
                              const Eigen::Vector3d& omega) {
  const double m = 4.0 / 3.0 * std::numbers::pi * r * r * r * rho;
  const double I = 0.4 * m * r * r;
  const std::uint32_t b =
      s.bodies.add(m, Eigen::Vector3d::Constant(I), x, Eigen::Quaterniond::Identity(), v, omega);
  s.spheres.add(b, Eigen::Vector3d::Zero(), r, type);
  return b;
}

std::uint32_t add_clump_body(DemSystem& s, const Clump& c, const Eigen::Vector3d& x,
                             const Eigen::Quaterniond& q, std::uint8_t type,
                             const Eigen::Vector3d& v, const Eigen::Vector3d& omega) {
  const std::uint32_t b = add_body(s.bodies, c, x, q, v, omega);
  for (std::size_t i = 0; i < c.size(); ++i)
    s.spheres.add(b, c.offsets[i], c.radii[i], type);
  s.rotation = RotationMode::rigid;
  return b;
}

std::size_t add_wall(DemSystem& s, const WallGeometry& g, const WallLaw& law, std::string name) {
  return s.walls.add(g, law, std::move(name));
}

std::size_t add_wall(DemSystem& s, const WallGeometry& g, const HertzMindlinParams& hm,
                     std::string name) {
  return add_wall(s, g, make_wall_law(hm), std::move(name));
}

std::size_t add_linear_wall(DemSystem& s, const WallGeometry& g, const EepaParams& lin,
                            std::string name) {
  return add_wall(s, g, make_linear_wall_law(lin), std::move(name));
}

}  // namespace demkit::ref
