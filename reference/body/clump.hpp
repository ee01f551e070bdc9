// Exact mass properties of rigid unions of spheres ("clumps") and the Clump body description.
//
// SPEC §5: the mass, centre and inertia tensor of a clump are those of the *union* of its
// spheres (overlap lenses counted once), never the sum over spheres.
//
// Two computation paths, both returning volume, first and second moments of the union:
//
//  * pairwise_exact — inclusion–exclusion truncated after the pair terms: sum over spheres minus
//    one lens per overlapping pair, each lens split by the radical plane into two spherical caps
//    (cap formulas derived in mass_pairwise.cpp). This is exact when no point lies in the interior
//    of three or more spheres (all triple intersections have zero volume).
//
//  * surface_quadrature — valid for any union. Divergence theorem over the exposed part of every
//    sphere surface, e.g. V = (1/3) ∮ x·n dS; on sphere i the exposed set is the sphere minus the
//    spherical caps cut out by the other spheres. The azimuthal integral at fixed polar
//    coordinate u = cos θ is done in closed form (trigonometric antiderivatives over the exposed
//    arcs); the remaining 1-D integral over u is GSL Gauss–Legendre on pieces between all
//    break points (tangent latitudes, crossings of cap circles), with a cosine substitution that
//    makes the square-root end-point behaviour smooth, and adaptive bisection until the 32- and
//    64-point rules agree to ~1e-14. Typical relative error: 1e-15 … 1e-13.
//
//  * automatic (default) — pairwise_exact unless some three spheres share interior points
//    (tested exactly, see has_triple_overlap), then surface_quadrature.
//
// Spheres entirely inside another sphere (including duplicates) are dropped from the mass
// computation first; they remain in the Clump's sphere list (contact geometry is the caller's).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <span>
#include <vector>

namespace demkit::ref {

enum class MassMethod { automatic, pairwise_exact, surface_quadrature };

const char* to_string(MassMethod m);

struct MassProperties {
  double volume = 0.0;                                          // m^3
  double mass = 0.0;                                            // kg
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();             // centre of mass, input frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();            // about centre, input axes
  Eigen::Vector3d principal_moments = Eigen::Vector3d::Zero();  // ascending I1 <= I2 <= I3
  // Columns: unit principal axes (input-frame components), right-handed, det = +1.
  // Degenerate moments: all equal -> identity; two equal -> the distinct axis plus the input axes
  // projected on the degenerate plane (deterministic).
  Eigen::Matrix3d principal_axes = Eigen::Matrix3d::Identity();
  MassMethod method = MassMethod::pairwise_exact;  // the path actually used
  double relative_error_estimate = 0.0;            // |ΔV|/V estimate (0 for pairwise_exact)
  int spheres_used = 0;                            // after dropping contained spheres
};

// Mass properties of the union of balls (centres[k], radii[k]) of uniform density.
// Throws std::invalid_argument on empty input, size mismatch, radius <= 0, density <= 0, or
// method == pairwise_exact when a triple overlap exists.
MassProperties union_mass_properties(std::span<const Eigen::Vector3d> centres,
                                     std::span<const double> radii, double density,
                                     MassMethod method = MassMethod::automatic);

// True if some three of the balls have an intersection of positive volume (exact test: the
// minimum over x of max_i(|x-c_i|^2 - r_i^2), found from its concave dual over the simplex,
// is negative). Touching at a point or along a curve does not count.
bool has_triple_overlap(std::span<const Eigen::Vector3d> centres, std::span<const double> radii);

// Moments of a spherical cap of a ball of radius R cut at height `height` t ∈ [0, 2R] from the
// pole, about the ball centre, in the cap's axis frame (axis from the centre through the pole):
// volume, first moment ∫ z dV, ∫ z^2 dV and ∫ x^2 dV (= ∫ y^2 dV).
struct CapMoments {
  double volume, first, second_axial, second_transverse;
};
CapMoments cap_moments(double radius, double height);

// A rigid clump: spheres in the body frame, which is the principal frame of the union with its
// origin at the centre of mass. Input-frame centres map to the body frame by
//     offset_k = body_to_input.conjugate() * (centre_k - centre_in_input),
// i.e. x_input = centre_in_input + body_to_input * offset. Place the clump in the world with the
// orientation q_world_of_input of its input frame: body orientation q = q_world_of_input *
// body_to_input (see integrate/rigid_body.hpp add_body).
struct Clump {
  std::vector<Eigen::Vector3d> offsets;                         // sphere centres, body frame (m)
  std::vector<double> radii;                                    // m
  double density = 0.0;                                         // kg/m^3
  double volume = 0.0;                                          // union volume (m^3)
  double mass = 0.0;                                            // kg
  Eigen::Vector3d principal_moments = Eigen::Vector3d::Zero();  // I1 <= I2 <= I3 (kg m^2)
  Eigen::Vector3d centre_in_input = Eigen::Vector3d::Zero();
  Eigen::Quaterniond body_to_input = Eigen::Quaterniond::Identity();
  MassMethod method = MassMethod::pairwise_exact;

  // Rotation from the input frame to the principal (body) frame.
  Eigen::Quaterniond input_to_body() const { return body_to_input.conjugate(); }
  std::size_t size() const { return radii.size(); }
  // max_k |offset_k| + r_k: radius of the bounding sphere about the centre of mass.
  double bounding_radius() const;

  static Clump from_spheres(std::span<const Eigen::Vector3d> centres, std::span<const double> radii,
                            double density, MassMethod method = MassMethod::automatic);
  static Clump sphere(double radius, double density);
};

// SPEC §5 paired particle: two equal spheres of diameter d, centres a distance `centre_distance`
// (0 <= centre_distance <= d) apart. Closed form (derivation in clump.cpp), independent of the
// cap and quadrature code. axial = moment about the line of centres, transverse = about any
// perpendicular axis through the centre of mass.
struct PairedParticleClosedForm {
  double volume, mass, axial_moment, transverse_moment;
};
PairedParticleClosedForm paired_particle_closed_form(double diameter, double centre_distance,
                                                     double density);

// The paired particle as a Clump; input frame has the centres at (0, 0, ±centre_distance/2).
// Defaults: the paper's particle (d = 1 mm, 0.5 mm apart, ρ = 10 000 kg/m^3).
Clump paired_particle(double diameter = 1e-3, double centre_distance = 0.5e-3,
                      double density = 1e4);

}  // namespace demkit::ref
