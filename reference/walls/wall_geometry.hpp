// Wall geometry of the reference solver (SPEC §4, §6): infinite planes, finite circular platens
// (disks) and the inside of a cylinder, all rigid and translating only. One function per wall
// kind turns a sphere (centre x, radius r) into a contact: overlap, normal, contact point and the
// wall velocity there. Everything is inline, branch-on-kind (no virtual call), allocation- and
// exception-free.
//
// Conventions (shared by all kinds):
//  * delta > 0 is the overlap; the contact exists iff delta > 0 (and the kind's own conditions).
//  * normal is the unit vector pointing from the wall into the sphere: the force of a repulsive
//    contact on the sphere is +f_n * normal.
//  * point is the point of the wall surface closest to the sphere centre (the foot of the
//    perpendicular, or the nearest point of an edge circle). The walls are far stiffer than the
//    particles (G_wall = 1e10 Pa against G_p = 1e7 Pa), so the contact plane sits on the wall
//    surface. Hence, for every kind, x - point = (r - delta) * normal: the lever arm from the
//    sphere centre to the contact point is -(r - delta) * normal.
//  * wall_velocity is the velocity of the wall material at the contact point; walls only
//    translate, so it is the wall's velocity.
//
// Kinds:
//  * plane: point p, unit normal n; a SOLID HALF-SPACE behind p. Signed distance d = (x-p)·n,
//    delta = r - d, normal = n. A centre that crossed the plane (d <= 0) still gets pushed back
//    along +n (no tunnelling through a bottom platen).
//  * disk: centre c, unit normal n, radius Rd; a THIN one-sided circular plate. Particles must
//    have their centre strictly on the +n side (d > 0); a centre at or behind the plate's plane
//    gives no contact (it would mean an overlap >= r, far beyond any valid Hertz overlap).
//    Let rho be the distance of x's projection from c.
//      - face (rho <= Rd): delta = r - d, normal = n, point = projection of x.
//      - rim (rho > Rd): the nearest point of the plate is on its edge circle,
//        q = c + Rd * u (u the radial unit vector of x's projection); delta = r - |x - q|,
//        normal = (x - q)/|x - q|. This is continuous with the face at rho = Rd and tilts
//        smoothly towards the radial direction as the sphere slides off the edge, so a sphere
//        hanging over the rim feels a force along the line from the edge to its centre.
//        [choice] The Hertz law is then applied with R* = sphere radius, as for the face (an
//        edge has no Hertzian closed form); WallFeature::rim lets a solver report such contacts.
//  * cylinder_inside: axis point a, unit axis k, radius Rc, optional finite range
//    [zmin, zmax] of the axial coordinate s = (x-a)·k (relative to a, so it moves with the wall;
//    default unbounded). Particles live inside; the solid is rho > Rc (rho = distance of x from
//    the axis), treated as a SOLID REGION like the plane: for zmin <= s <= zmax,
//    delta = r - (Rc - rho) (also for a centre that escaped, rho >= Rc), normal = -radial unit
//    vector (towards the axis), point = the wall point on the same radial line at height s.
//      - beyond the ends (s < zmin or s > zmax) and rho < Rc: contact with the end's edge circle,
//        q = a + s_end k + Rc * radial; delta = r - |x - q|, normal = (x - q)/|x - q| (continuous
//        with the wall contact at s = s_end). Beyond the ends with rho >= Rc: no contact (outside
//        the tube, past its end).
//      - rho == 0 (centre exactly on the axis): no contact. Every wall point is equidistant and
//        a touching sphere would need r >= Rc, which is not a valid scene.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <limits>

namespace demkit::ref {

enum class WallKind : std::uint8_t { plane, disk, cylinder_inside };

// Which part of the wall the contact is on (for reporting; the force law is the same).
enum class WallFeature : std::uint8_t { none, face, rim };

struct WallGeometry {
  WallKind kind = WallKind::plane;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    // plane point / disk centre / axis point
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // plane & disk normal / cylinder axis (unit)
  double radius = 0.0;                                // disk / cylinder radius, m
  double zmin = -std::numeric_limits<double>::infinity();  // cylinder axial range, relative to
  double zmax = std::numeric_limits<double>::infinity();   //   `point`, m

  static WallGeometry plane(const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
    return {WallKind::plane,
            p,
            n.normalized(),
            0.0,
            -std::numeric_limits<double>::infinity(),
            std::numeric_limits<double>::infinity()};
  }
  static WallGeometry disk(const Eigen::Vector3d& c, const Eigen::Vector3d& n, double R) {
    return {WallKind::disk,
            c,
            n.normalized(),
            R,
            -std::numeric_limits<double>::infinity(),
            std::numeric_limits<double>::infinity()};
  }
  static WallGeometry cylinder_inside(const Eigen::Vector3d& a, const Eigen::Vector3d& k, double R,
                                      double zmin = -std::numeric_limits<double>::infinity(),
                                      double zmax = std::numeric_limits<double>::infinity()) {
    return {WallKind::cylinder_inside, a, k.normalized(), R, zmin, zmax};
  }
};

// An aggregate: the contact functions below build it as {true, feature, delta, normal, point,
// wall_velocity}, and {} is "not touching".
struct WallContact {
  bool touching = false;
  WallFeature feature = WallFeature::none;
  double delta = 0.0;                                       // overlap > 0 when touching, m
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();         // unit, from the wall into the sphere
  Eigen::Vector3d point = Eigen::Vector3d::Zero();          // contact point on the wall surface
  Eigen::Vector3d wall_velocity = Eigen::Vector3d::Zero();  // wall velocity at `point`, m/s
};

namespace detail {
// Contact with a point q of a wall edge (disk rim, cylinder end circle).
inline WallContact edge_contact(const Eigen::Vector3d& x, double r, const Eigen::Vector3d& q,
                                const Eigen::Vector3d& vw) {
  const Eigen::Vector3d d = x - q;
  const double dist2 = d.squaredNorm();
  if (!(dist2 < r * r) || dist2 == 0.0) return {};
  const double dist = std::sqrt(dist2);
  return {true, WallFeature::rim, r - dist, d / dist, q, vw};
}
}  // namespace detail

inline WallContact plane_contact(const WallGeometry& g, const Eigen::Vector3d& vw,
                                 const Eigen::Vector3d& x, double r) {
  const double d = (x - g.point).dot(g.normal);
  if (!(d < r)) return {};
  return {true, WallFeature::face, r - d, g.normal, x - d * g.normal, vw};
}

inline WallContact disk_contact(const WallGeometry& g, const Eigen::Vector3d& vw,
                                const Eigen::Vector3d& x, double r) {
  const Eigen::Vector3d rel = x - g.point;
  const double d = rel.dot(g.normal);
  if (!(d > 0.0) || !(d < r)) return {};
  const Eigen::Vector3d radial = rel - d * g.normal;
  const double rho2 = radial.squaredNorm();
  if (rho2 <= g.radius * g.radius)
    return {true, WallFeature::face, r - d, g.normal, x - d * g.normal, vw};
  const Eigen::Vector3d q = g.point + (g.radius / std::sqrt(rho2)) * radial;
  return detail::edge_contact(x, r, q, vw);
}

inline WallContact cylinder_inside_contact(const WallGeometry& g, const Eigen::Vector3d& vw,
                                           const Eigen::Vector3d& x, double r) {
  const Eigen::Vector3d rel = x - g.point;
  const double s = rel.dot(g.normal);
  const Eigen::Vector3d radial = rel - s * g.normal;
  const double rho2 = radial.squaredNorm();
  if (rho2 == 0.0) return {};
  const double rho = std::sqrt(rho2);
  const Eigen::Vector3d u = radial / rho;  // outward radial unit vector
  if (s >= g.zmin && s <= g.zmax) {
    const double gap = g.radius - rho;  // centre-to-wall distance (negative if escaped)
    if (!(gap < r)) return {};
    return {true, WallFeature::face, r - gap, -u, g.point + s * g.normal + g.radius * u, vw};
  }
  if (!(rho < g.radius)) return {};
  const double s_end = s < g.zmin ? g.zmin : g.zmax;
  const Eigen::Vector3d q = g.point + s_end * g.normal + g.radius * u;
  return detail::edge_contact(x, r, q, vw);
}

// Dispatch on the kind: `vw` is the wall's (translational) velocity.
inline WallContact wall_contact(const WallGeometry& g, const Eigen::Vector3d& vw,
                                const Eigen::Vector3d& x, double r) {
  switch (g.kind) {
  case WallKind::plane:
    return plane_contact(g, vw, x, r);
  case WallKind::disk:
    return disk_contact(g, vw, x, r);
  case WallKind::cylinder_inside:
    return cylinder_inside_contact(g, vw, x, r);
  }
  return {};
}

}  // namespace demkit::ref
