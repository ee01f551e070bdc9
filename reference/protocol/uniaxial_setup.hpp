// The uniaxial test's starting system (SPEC §6 stage 1 before the fall): paired particles rained
// by random sequential addition into the rain region of the mould, three walls, the time step.
//
// Rain region [choice]: the body's centre of mass is uniform in the cylinder
// r <= R_mould - rain_margin, rain_margin <= z <= z_rain, where z_rain makes the bodies' solid
// fraction in that cylinder rain_solid_fraction (N V / (pi (R - margin)^2 (z_rain - margin))).
// Every sphere of a placed body is checked exactly: clear of every sphere placed before
// (distance >= r_i + r_j), inside the mould (rho + r <= R), above the bottom (z - r >= 0) and
// below the mould top (z + r <= z_top); a candidate that fails is drawn again. Orientations are
// uniform random rotations (Shoemake), velocities zero. The random stream is a 64-bit Mersenne
// twister seeded with the seed; uniform numbers come from its top 53 bits, so a seed places the
// same bodies on every platform.
//
// Walls (indices in UniaxialLayout): bottom plane z = 0 (normal +z), mould = inside of the
// cylinder of radius R from z = 0 to z_top = z_rain + mould_above_rain, top platen = disk of
// radius platen_radius, normal -z, parked above the mould (z_top + 5 mm: no contact during the
// fill) until UniaxialTest places it. Every wall is Hertz–Mindlin with its own block.
//
// Time step (SPEC §5) [choice: the stiffest branch]: dt = dt_factor sqrt(m/k_pair), m the body
// mass and k_pair = max(k2, kadh) the stiffest branch of the pair law (n = chi = 1; the given dt
// otherwise). SPEC §5 names k2 only, which is the same for kadh <= k2 (every set of the paper but
// its kadh > 10 kN/m fill points); with kadh > k2 the adhesive branch is the stiffest and the pair
// limit sqrt(2 m*/k) = sqrt(m/k) (m* = m/2) is sqrt(m/kadh). The warning (dt > 0.3
// sqrt(m/k_pair)) and the refusal (dt > sqrt(m/k_pair)) look at the same branch. The
// Hertz–Mindlin walls have a larger effective stiffness at the impact speed of the rain
// (k_wall = 2 E* sqrt(r d), d the Hertz peak overlap at v = sqrt(2 g z_top)); the rule does NOT
// shrink dt for them (the scene loader's rule would): dt_report says what dt is in units of
// sqrt(m/k_wall), a warning is issued above 0.3 sqrt(m/k_wall) and dt is refused above
// sqrt(2 m / k_wall).
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "reference/protocol/uniaxial_params.hpp"
#include "reference/solver/system.hpp"

namespace demkit::ref::protocol {

struct DtReport {
  double dt = 0;            // s
  double pair_scale = 0;    // sqrt(m/k2)
  double k_pair = 0;        // N/m: max(k2, kadh), the pair law's stiffest branch
  double stiff_scale = 0;   // sqrt(m/k_pair): the unit of dt_factor
  double wall_scale = 0;    // sqrt(m/k_wall)
  double k_wall = 0;        // N/m, at the rain's impact speed
  double v_impact = 0;      // m/s
  double wall_rule_dt = 0;  // dt_factor sqrt(m/max(k_pair, k_wall)): a max-stiffness rule's dt
  std::vector<std::string> warnings;
};

struct UniaxialLayout {
  std::size_t bottom = 0, mould = 1, top = 2;  // wall indices
  double rain_top = 0;                         // z of the rain region's top (centres), m
  double mould_top = 0;                        // m
  double park_height = 0;                      // z of the top platen during the fill
  double area = 0;                             // pi R_mould^2: every stress divides by it
  double body_volume = 0;                      // exact union volume of one particle, m^3
  double solid_volume = 0;                     // N body_volume
  double body_mass = 0;                        // kg
  double weight = 0;                           // N m g
  std::size_t spheres = 0;
  DtReport dt;
};

// The layout of a case's system, known without building it (no rain): the same for every seed.
// Throws std::invalid_argument naming the parameter for an impossible set (rain region outside
// the mould, a dt above the stability limit).
UniaxialLayout uniaxial_layout(const UniaxialParams& p);

// The starting system of a seed, and its layout (uniaxial_layout(p) with the wall indices).
// Throws as uniaxial_layout, and for a placement that does not converge.
DemSystem build_uniaxial_system(const UniaxialParams& p, std::uint64_t seed,
                                UniaxialLayout& layout);

// Random sequential addition of n paired particles into the rain region (centres of mass and
// orientations, in placement order): exposed for tests of the generator.
struct Placement {
  std::vector<Eigen::Vector3d> centre;
  std::vector<Eigen::Quaterniond> orientation;
};
Placement rain_placement(const UniaxialParams& p, std::uint64_t seed, double rain_top,
                         double mould_top);

}  // namespace demkit::ref::protocol
