// Newton–Euler time integration of rigid bodies (SPEC §5): velocity Verlet for translation and
// the NO_SQUISH splitting (Miller, Eleftheriou, Pattnaik, Ndirango, Newns & Martyna, J. Chem.
// Phys. 116, 8649 (2002)) for rotation, with the state kept in the principal body frame.
//
// Why NO_SQUISH rather than Johnson, Williams & Cleary (2008):
//  * it is symplectic and time-reversible, so the energy error of a free asymmetric body stays
//    bounded (O(Δt²), oscillating, no secular drift) over arbitrarily many rotations;
//  * each of its sub-steps is the exact flow of H_k = L_k²/(2 I_k), a rotation about body axis k
//    by the angle L_k Δt / I_k. Such a flow changes q by a unit quaternion factor, so |q| = 1 is
//    kept to round-off with no renormalisation, and it leaves the world-frame angular momentum
//    exactly invariant, so L_world of a free body is conserved to round-off;
//  * the torque enters as a plain kick of L (no implicit equation, no iteration), so the cost is
//    fixed: five sin/cos pairs and five quaternion products per body and step.
// The JWC 2008 schemes (predictor–corrector on the quaternion ODE of Euler's equations) are
// accurate but not symplectic; they need a normalisation of q and their energy error drifts.
//
// State per body (structure of arrays, BodyArrays): centre of mass x, velocity v, orientation
// q (body → world; body = principal frame, see body/clump.hpp), body-frame angular momentum
// L_b, and the derived world spin ω = q (I⁻¹ L_b) q⁻¹ that contact kernels read.
//
// Step loop (velocity Verlet, forces/torques in the world frame, torque about the body's centre
// of mass):
//
//     compute_forces(F, T);                                  // at t0
//     for (...) {
//       verlet_first_half(bodies, F, T, dt, mode);           // v,L += dt/2·(F,T); x,q advance dt
//       refresh sphere positions (sphere_world_positions), neighbour list, compute_forces(F, T);
//       verlet_second_half(bodies, F, T, dt, mode);          // v,L += dt/2·(F,T)
//       // velocities, spins and the state are now synchronous (sample outputs here)
//     }
//
// Forces computed between the halves see v(t + dt/2) and ω(t + dt/2) (as in LAMMPS). Gravity
// is part of F (initialise the force buffer to m g instead of zero). leapfrog_step fuses the
// second half of one step with the first half of the next (one pass over the bodies); then the
// stored v and ω are half-step values.
//
// RotationMode: `rigid` (clumps; any inertia), `isotropic` (spheres only: the orientation is
// not tracked, only ω, with ω += h τ / I; O(1) per body, no trigonometry), `none` (translation
// only). isotropic mode uses inertia.x() as the moment of every axis. A body added with mass
// +inf has zero inverse mass and inertia: it keeps its velocity, and in rigid mode its spin is 0.
//
// No function here allocates; all loops are over the body arrays only.
#pragma once

#include "reference/body/clump.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <span>
#include <vector>

namespace demkit::ref {

enum class RotationMode : std::uint8_t { none, isotropic, rigid };

struct BodyArrays {
  std::vector<Eigen::Vector3d> position;               // centre of mass, world (m)
  std::vector<Eigen::Vector3d> velocity;               // world (m/s)
  std::vector<Eigen::Quaterniond> orientation;         // body (principal) → world; rigid mode
  std::vector<Eigen::Vector3d> angular_momentum_body;  // L in the body frame; rigid mode
  std::vector<Eigen::Vector3d> omega;                  // world spin (rad/s); primary if isotropic
  std::vector<double> mass, inv_mass;                  // kg, 1/kg (0: immovable)
  std::vector<Eigen::Vector3d> inertia, inv_inertia;   // principal moments I1..I3 and inverses

  std::size_t size() const { return position.size(); }
  void reserve(std::size_t n);
  void clear();

  // Appends a body and returns its index. mass = +inf makes it immovable (inverses 0).
  // omega_world is converted to L_b = I (q⁻¹ ω).
  std::uint32_t add(double mass, const Eigen::Vector3d& principal_moments, const Eigen::Vector3d& x,
                    const Eigen::Quaterniond& q, const Eigen::Vector3d& v = Eigen::Vector3d::Zero(),
                    const Eigen::Vector3d& omega_world = Eigen::Vector3d::Zero());
};

// Appends a clump with its centre of mass at `centre_world`; its input frame (the frame its
// sphere centres were given in) has world orientation `q_world_of_input`, so the body orientation
// is q_world_of_input * clump.body_to_input.
std::uint32_t add_body(BodyArrays& bodies, const Clump& clump, const Eigen::Vector3d& centre_world,
                       const Eigen::Quaterniond& q_world_of_input = Eigen::Quaterniond::Identity(),
                       const Eigen::Vector3d& v = Eigen::Vector3d::Zero(),
                       const Eigen::Vector3d& omega_world = Eigen::Vector3d::Zero());

// A contiguous range of bodies [begin, end) (end clipped to the body count): the integrator works
// on one thread's share of the bodies inside the solver's parallel region.
struct BodyRange {
  std::size_t begin = 0;
  std::size_t end = static_cast<std::size_t>(-1);
};

// v += h F/m, L += h T (world torque), refresh ω. `torque` may be empty when mode == none.
void kick(BodyArrays& b, std::span<const Eigen::Vector3d> force,
          std::span<const Eigen::Vector3d> torque, double h, RotationMode mode,
          BodyRange range = {});

// x += dt v; rigid mode: q, L_b advanced by the free-rotor NO_SQUISH splitting
// R3(dt/2) R2(dt/2) R1(dt) R2(dt/2) R3(dt/2) (repeated `substeps` times with dt/substeps), ω
// refreshed.
void drift(BodyArrays& b, double dt, RotationMode mode, int substeps = 1);

// kick(h_kick) then drift(dt) in one pass over the bodies.
void kick_drift(BodyArrays& b, std::span<const Eigen::Vector3d> force,
                std::span<const Eigen::Vector3d> torque, double h_kick, double dt,
                RotationMode mode, int substeps = 1, BodyRange range = {});

inline void verlet_first_half(BodyArrays& b, std::span<const Eigen::Vector3d> force,
                              std::span<const Eigen::Vector3d> torque, double dt, RotationMode mode,
                              int substeps = 1, BodyRange range = {}) {
  kick_drift(b, force, torque, 0.5 * dt, dt, mode, substeps, range);
}
inline void verlet_second_half(BodyArrays& b, std::span<const Eigen::Vector3d> force,
                               std::span<const Eigen::Vector3d> torque, double dt,
                               RotationMode mode, BodyRange range = {}) {
  kick(b, force, torque, 0.5 * dt, mode, range);
}
// Leapfrog form: full kick with the forces of the current configuration, then drift.
inline void leapfrog_step(BodyArrays& b, std::span<const Eigen::Vector3d> force,
                          std::span<const Eigen::Vector3d> torque, double dt, RotationMode mode,
                          int substeps = 1) {
  kick_drift(b, force, torque, dt, dt, mode, substeps);
}

// x_s = x_body + q_body offset_s for every sphere s (offsets in the body frame). With mode !=
// rigid the orientation is ignored (x_s = x_body + offset_s).
void sphere_world_positions(const BodyArrays& b, std::span<const std::uint32_t> sphere_body,
                            std::span<const Eigen::Vector3d> sphere_offset,
                            std::span<Eigen::Vector3d> out, RotationMode mode);

// World-frame angular momentum of body i about its centre of mass.
Eigen::Vector3d angular_momentum_world(const BodyArrays& b, std::size_t i, RotationMode mode);
// Translational + rotational kinetic energy of all bodies with finite mass.
double kinetic_energy(const BodyArrays& b, RotationMode mode);

}  // namespace demkit::ref
