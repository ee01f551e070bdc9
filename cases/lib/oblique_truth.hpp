// Truth "oblique_impact" of a scene case: a one-sphere body hitting a plane wall or a fixed
// sphere through a Hertz–Mindlin law, answered by oracles::oblique_impact (stick–slip events,
// spin) in the plane of the initial normal and the initial contact-point slip.
#pragma once

#include <Eigen/Core>
#include <string>

namespace demkit::cases {

struct ObliqueSetupIn {
  // the moving sphere at the start of the scene
  double radius = 0, mass = 0, inertia = 0;
  Eigen::Vector3d position, velocity, omega;
  // the target: a plane wall (normal from the wall into the particle) or a fixed sphere
  bool wall = true;
  Eigen::Vector3d wall_normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d target_position = Eigen::Vector3d::Zero();
  double target_radius = 0;
  // Hertz–Mindlin law of the contact (SPEC §4): E*, G*, R* follow from these
  double E_star = 0, G_star = 0, e = 1, mu = 0;
};

struct ObliqueQuery {
  std::string of;  // velocity | omega | tangential_restitution | rebound_angle | slip_beta
  Eigen::Vector3d along = Eigen::Vector3d::UnitX();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(), tangent = Eigen::Vector3d::UnitX();
};

struct ObliqueAnswer {
  double value = 0;
  std::string why;
};

/// Throws InputError (naming `where`) when the motion is not planar or has no tangential part.
ObliqueAnswer oblique_truth(const ObliqueSetupIn& in, const ObliqueQuery& q,
                            const std::string& where);

}  // namespace demkit::cases
