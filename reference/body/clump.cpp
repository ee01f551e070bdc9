// Clump assembly (body frame = principal frame of the union) and the SPEC §5 paired particle.
// The mass properties are in mass_properties.cpp; see clump.hpp for the overview.
//
// ---------------------------------------------------------------------------------------------
// Paired particle closed form (SPEC §5: two spheres of radius R, centres 2a apart, a <= R)
// ---------------------------------------------------------------------------------------------
// Centres at z = ±a. The radical plane of equal balls is z = 0 and the union is
// {z >= 0} ∩ B(+a) plus its mirror image. With ζ = z - a ∈ [-a, R] in the upper half:
//   V_half     = π ∫_{-a}^{R} (R² - ζ²) dζ                  = π (2R³/3 + R² a - a³/3)
//   ∫ x² dV    = (π/4) ∫_{-a}^{R} (R² - ζ²)² dζ             = (π/4)(8R⁵/15 + R⁴ a - 2R² a³/3 +
//   a⁵/5) ∫ z² dV    = π ∫_0^{L} z² (R² - a² + 2 a z - z²) dz,  L = R + a
//              = π ((R² - a²) L³/3 + a L⁴/2 - L⁵/5)
// Whole particle: V = 2 V_half, I_axial = ρ·2·(2 ∫x² dV_half), I_transverse = ρ·2·(∫x² + ∫z²)_half.
// SPEC particle (R = 0.5 mm, a = 0.25 mm = R/2):
//   V = 9πR³/4,  I_axial = ρ πR⁵ · 153/160,  I_transverse = ρ πR⁵ · 531/320
//   (ρ = 10⁴: m = 8.8357e-6 kg, I_axial = 9.3880e-13 kg m², I_transverse = 1.6291e-12 kg m²).
// The code below evaluates these polynomials directly; it shares nothing with the cap path.

#include "reference/body/clump.hpp"

#include <algorithm>
#include <array>
#include <numbers>
#include <stdexcept>

namespace demkit::ref {

namespace {

constexpr double pi = std::numbers::pi;

}  // namespace

double Clump::bounding_radius() const {
  double b = 0.0;
  for (std::size_t k = 0; k < radii.size(); ++k)
    b = std::max(b, offsets[k].norm() + radii[k]);
  return b;
}

Clump Clump::from_spheres(std::span<const Eigen::Vector3d> centres, std::span<const double> radii,
                          double density, MassMethod method) {
  const MassProperties mp = union_mass_properties(centres, radii, density, method);
  Clump c;
  c.radii.assign(radii.begin(), radii.end());
  c.density = density;
  c.volume = mp.volume;
  c.mass = mp.mass;
  c.principal_moments = mp.principal_moments;
  c.centre_in_input = mp.centre;
  c.body_to_input = Eigen::Quaterniond(mp.principal_axes).normalized();
  c.method = mp.method;
  c.offsets.reserve(centres.size());
  const Eigen::Matrix3d Qt = mp.principal_axes.transpose();
  for (const Eigen::Vector3d& x : centres)
    c.offsets.push_back(Qt * (x - mp.centre));
  return c;
}

Clump Clump::sphere(double radius, double density) {
  const Eigen::Vector3d c0 = Eigen::Vector3d::Zero();
  return from_spheres(std::span<const Eigen::Vector3d>(&c0, 1), std::span<const double>(&radius, 1),
                      density);
}

PairedParticleClosedForm paired_particle_closed_form(double diameter, double centre_distance,
                                                     double density) {
  if (!(diameter > 0.0) || centre_distance < 0.0 || centre_distance > diameter || !(density > 0.0))
    throw std::invalid_argument("paired_particle_closed_form: need d > 0, 0 <= distance <= d");
  const double R = 0.5 * diameter, a = 0.5 * centre_distance, L = R + a;
  const double R2 = R * R, R3 = R2 * R, R4 = R3 * R, R5 = R4 * R;
  const double a2 = a * a, a3 = a2 * a, a5 = a3 * a2;
  const double v_half = pi * (2.0 * R3 / 3.0 + R2 * a - a3 / 3.0);
  const double sxx_half = pi / 4.0 * (8.0 * R5 / 15.0 + R4 * a - 2.0 * R2 * a3 / 3.0 + a5 / 5.0);
  const double L3 = L * L * L, L4 = L3 * L, L5 = L4 * L;
  const double szz_half = pi * ((R2 - a2) * L3 / 3.0 + a * L4 / 2.0 - L5 / 5.0);
  PairedParticleClosedForm f;
  f.volume = 2.0 * v_half;
  f.mass = density * f.volume;
  f.axial_moment = density * 2.0 * (2.0 * sxx_half);
  f.transverse_moment = density * 2.0 * (sxx_half + szz_half);
  return f;
}

Clump paired_particle(double diameter, double centre_distance, double density) {
  const std::array<Eigen::Vector3d, 2> c = {Eigen::Vector3d(0, 0, -0.5 * centre_distance),
                                            Eigen::Vector3d(0, 0, 0.5 * centre_distance)};
  const std::array<double, 2> r = {0.5 * diameter, 0.5 * diameter};
  return Clump::from_spheres(c, r, density);
}

}  // namespace demkit::ref
