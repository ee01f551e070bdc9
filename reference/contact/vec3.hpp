// A plain three-component vector for the hot contact kernels: no expression templates, no packet
// split (Eigen's Vector3d runs x, y as one SSE2 packet and z apart, which costs shuffles and
// register moves per operation). Every reduction is written left to right, (x + y) + z, which is
// the order Eigen's vectorised squaredNorm()/dot() use on this build: a kernel written with Vec3
// gives the same bits as the same formula written with Eigen (BedChecksum holds it).
#pragma once

#include <Eigen/Core>
#include <cstddef>

namespace demkit::ref {

struct Vec3 {
  double x = 0, y = 0, z = 0;
  Vec3() = default;
  constexpr Vec3(double a, double b, double c) : x(a), y(b), z(c) {}
  explicit Vec3(const Eigen::Vector3d& v) : x(v.x()), y(v.y()), z(v.z()) {}
  Eigen::Vector3d eigen() const { return {x, y, z}; }
  static Vec3 Zero() { return {}; }  // as Eigen's, for code written for both types
};

[[gnu::always_inline]] inline Vec3 operator+(const Vec3& a, const Vec3& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
[[gnu::always_inline]] inline Vec3 operator-(const Vec3& a, const Vec3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
[[gnu::always_inline]] inline Vec3 operator-(const Vec3& a) {
  return {-a.x, -a.y, -a.z};
}
[[gnu::always_inline]] inline Vec3 operator*(double s, const Vec3& a) {
  return {s * a.x, s * a.y, s * a.z};
}
[[gnu::always_inline]] inline Vec3 operator*(const Vec3& a, double s) {
  return {a.x * s, a.y * s, a.z * s};
}
[[gnu::always_inline]] inline double dot(const Vec3& a, const Vec3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
[[gnu::always_inline]] inline double norm2(const Vec3& a) {
  return dot(a, a);
}
[[gnu::always_inline]] inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
// m ? a : b, component by component (a selection the vectoriser keeps branch-free).
[[gnu::always_inline]] inline Vec3 select(bool m, const Vec3& a, const Vec3& b) {
  return {m ? a.x : b.x, m ? a.y : b.y, m ? a.z : b.z};
}
// The same operations on Eigen vectors, for the law code written for both types. Eigen's
// vectorised squaredNorm()/dot() sum (x + y) + z, the order of Vec3's.
[[gnu::always_inline]] inline double dot(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return a.dot(b);
}
[[gnu::always_inline]] inline double norm2(const Eigen::Vector3d& a) {
  return a.squaredNorm();
}
[[gnu::always_inline]] inline Eigen::Vector3d select(bool m, const Eigen::Vector3d& a,
                                                     const Eigen::Vector3d& b) {
  return {m ? a.x() : b.x(), m ? a.y() : b.y(), m ? a.z() : b.z()};
}
// Element i of an array of xyz triples (a flat view of std::vector<Eigen::Vector3d> storage).
[[gnu::always_inline]] inline Vec3 at3(const double* p, std::size_t i) {
  return {p[3 * i], p[3 * i + 1], p[3 * i + 2]};
}
[[gnu::always_inline]] inline void put3(double* p, std::size_t i, const Vec3& a) {
  p[3 * i] = a.x;
  p[3 * i + 1] = a.y;
  p[3 * i + 2] = a.z;
}
// Read and add in place to an Eigen vector's storage.
// Rows of a structure-of-arrays block (the batched kernels): quantity f of lane t is
// p[f * cap + t], and a Vec3 takes rows f, f + 1 and f + 2.
[[gnu::always_inline]] inline Vec3 row3(const double* p, std::size_t cap, int f, std::size_t t) {
  return {p[f * cap + t], p[(f + 1) * cap + t], p[(f + 2) * cap + t]};
}
[[gnu::always_inline]] inline void put_row3(double* p, std::size_t cap, int f, std::size_t t,
                                            const Vec3& a) {
  p[f * cap + t] = a.x;
  p[(f + 1) * cap + t] = a.y;
  p[(f + 2) * cap + t] = a.z;
}

[[gnu::always_inline]] inline Vec3 load(const Eigen::Vector3d& v) {
  const double* p = v.data();
  return {p[0], p[1], p[2]};
}
[[gnu::always_inline]] inline void store(Eigen::Vector3d& v, const Vec3& a) {
  double* p = v.data();
  p[0] = a.x;
  p[1] = a.y;
  p[2] = a.z;
}
[[gnu::always_inline]] inline void add_to(Eigen::Vector3d& v, const Vec3& a) {
  double* p = v.data();
  p[0] += a.x;
  p[1] += a.y;
  p[2] += a.z;
}
[[gnu::always_inline]] inline void sub_from(Eigen::Vector3d& v, const Vec3& a) {
  double* p = v.data();
  p[0] -= a.x;
  p[1] -= a.y;
  p[2] -= a.z;
}

}  // namespace demkit::ref
