// The state of a DEM system the solver advances: bodies (rigid clumps or spheres), their spheres,
// walls, materials and the time step. Plain structure-of-arrays data; the Solver owns the
// per-contact history and the scratch buffers.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "reference/contact/law.hpp"
#include "reference/integrate/rigid_body.hpp"
#include "reference/walls/wall_set.hpp"

namespace demkit::ref {

struct SphereArrays {
  std::vector<std::uint32_t> body;        // owning body
  std::vector<Eigen::Vector3d> offset;    // centre in the body (principal) frame, m
  std::vector<double> radius;             // m
  std::vector<std::uint8_t> type;         // material type
  std::vector<Eigen::Vector3d> position;  // world centre, refreshed every step
  std::size_t size() const { return radius.size(); }
  std::uint32_t add(std::uint32_t b, const Eigen::Vector3d& off, double r, std::uint8_t t) {
    body.push_back(b);
    offset.push_back(off);
    radius.push_back(r);
    type.push_back(t);
    position.push_back(Eigen::Vector3d::Zero());
    return static_cast<std::uint32_t>(radius.size() - 1);
  }
};

struct DemSystem {
  BodyArrays bodies;
  SphereArrays spheres;
  WallSet walls;  // each wall holds its WallLaw (walls.law)
  int types = 1;
  // The law of every pair of particle types, types x types, symmetric (reference/contact/law.hpp:
  // EEPA, SPEC §1–3, or Hertz–Mindlin between two particles, SPEC §4 with R* and m* of the pair).
  std::vector<PairLaw> pair_law;
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
  double dt = 0;
  RotationMode rotation = RotationMode::isotropic;  // rigid when any body is a clump
  const PairLaw& law(std::uint8_t a, std::uint8_t b) const { return pair_law[a * types + b]; }
  bool pair_is_hertz_mindlin(std::uint8_t a, std::uint8_t b) const {
    return law(a, b).kind == LawKind::hertz_mindlin;
  }
};

}  // namespace demkit::ref
