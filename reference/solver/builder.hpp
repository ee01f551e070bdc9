// Small helpers to assemble a DemSystem (used by the scene loader, tests and benches).
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "reference/body/clump.hpp"
#include "reference/solver/system.hpp"

namespace demkit::ref {

// One law for every pair of types.
void set_uniform_law(DemSystem& s, const EepaParams& p, int types = 1);

// The law of the type pair (a, b) and (b, a); call after set_uniform_law sized the table.
void set_pair_law(DemSystem& s, int a, int b, const PairLaw& law);

// The Hertz–Mindlin law (SPEC §4 between two particles) for the type pair (a, b) and (b, a): both
// particles with shear modulus G and Poisson ratio nu (E* = E/(2 (1 - nu^2)), G* = G/(2 (2 - nu))),
// friction mu, restitution e (make_hertz_mindlin_pair_law).
void set_hertz_mindlin_pair(DemSystem& s, int a, int b, double G, double nu, double mu, double e);

// A sphere body of radius r and density rho.
std::uint32_t add_sphere_body(DemSystem& s, const Eigen::Vector3d& x, double r, double rho,
                              std::uint8_t type = 0,
                              const Eigen::Vector3d& v = Eigen::Vector3d::Zero(),
                              const Eigen::Vector3d& omega = Eigen::Vector3d::Zero());

// A rigid clump with its centre of mass at x; q rotates the clump's input frame into the world.
std::uint32_t add_clump_body(DemSystem& s, const Clump& c, const Eigen::Vector3d& x,
                             const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity(),
                             std::uint8_t type = 0,
                             const Eigen::Vector3d& v = Eigen::Vector3d::Zero(),
                             const Eigen::Vector3d& omega = Eigen::Vector3d::Zero());

// A wall with its law; with the Hertz–Mindlin law (make_wall_law), or with a linear
// spring–dashpot (EEPA coefficients, k1 = k2, f0 = kadh = 0 required).
std::size_t add_wall(DemSystem& s, const WallGeometry& g, const WallLaw& law,
                     std::string name = {});
std::size_t add_wall(DemSystem& s, const WallGeometry& g, const HertzMindlinParams& hm,
                     std::string name = {});
std::size_t add_linear_wall(DemSystem& s, const WallGeometry& g, const EepaParams& lin,
                            std::string name = {});

}  // namespace demkit::ref
