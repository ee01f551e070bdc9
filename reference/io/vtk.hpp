// VTK legacy (.vtk, ASCII) POLYDATA snapshots of the spheres of a DemSystem, which ParaView and
// VisIt open directly (File > Open; show them with the Glyph filter, Glyph Type "Sphere",
// Scale Array "radius", scale factor 2 since the glyph source has radius 0.5).
//
// Layout: POINTS = sphere centres (world, m); one VERTICES cell per point (so the points render
// without a filter); dataset FIELD data TIME (s) and STEP; POINT_DATA: SCALARS radius (m),
// SCALARS body_id (int), SCALARS type (int), VECTORS velocity (m/s, the velocity of the material
// point at the sphere centre: v_body + omega x (x_sphere - x_body)). Numbers use 17 significant
// digits, so a round trip (read_vtk_spheres) is exact.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "reference/solver/system.hpp"

namespace demkit::ref::io {

struct VtkSpheres {
  double time = 0;
  std::uint64_t step = 0;
  std::vector<Eigen::Vector3d> position, velocity;
  std::vector<double> radius;
  std::vector<std::int64_t> body, type;
};

// Sphere world positions are taken from sys.spheres.position (refreshed by the solver every
// step). Written through an AtomicFile.
void write_vtk_spheres(const std::string& path, const DemSystem& sys, double time,
                       std::uint64_t step);
VtkSpheres vtk_snapshot(const DemSystem& sys, double time, std::uint64_t step);
void write_vtk_spheres(const std::string& path, const VtkSpheres& snap);

// Reads what write_vtk_spheres writes (not a general VTK reader); throws std::runtime_error.
VtkSpheres read_vtk_spheres(const std::string& path);

}  // namespace demkit::ref::io
