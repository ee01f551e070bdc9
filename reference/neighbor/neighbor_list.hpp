// Half Verlet list of sphere pairs built on a cell grid (DESIGN: the hot loop).
//
// A pair (i, j), i < j, of spheres of *different* bodies is listed when
//     |x_i - x_j| < r_i + r_j + skin
// at build time. The list stays valid (every pair that can be in contact is listed) as long as
// no sphere has moved more than skin/2 since the build: two unlisted spheres started at least
// r_i + r_j + skin apart and each moved at most skin/2. needs_rebuild() tests exactly that.
// Radii are taken as fixed between builds: rebuild if they change.
//
// The list is sorted by the 64-bit key (i << 32) | j with i < j (stable across rebuilds), so
// contact history can be carried over by a sorted-key merge (history.hpp); the keys of the
// list before the last build stay available as previous_keys().
//
// Build: O(N + pairs), in named steps (start_build, size_grid, bin_spheres, scan_candidates,
// sort_pairs). Spheres are counting-sorted into cells of edge >= 2 r_max + skin
// covering the bounding box of the current positions (no periodicity; the number of cells is
// capped at ~2N by enlarging the cells when spheres are spread out); for each sphere the forward
// half of the 3×3×3 stencil is scanned as five contiguous runs of the cell-sorted arrays; the
// pairs found are counting-sorted by first id and each row sorted by second id. All storage is
// kept between builds (no allocation once capacities have grown); needs_rebuild() is one pass
// over the positions and never allocates.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace demkit::ref {

// Key of the unordered pair {i, j}, i != j: (min << 32) | max.
inline std::uint64_t pair_key(std::uint32_t i, std::uint32_t j) {
  return i < j ? (std::uint64_t{i} << 32) | j : (std::uint64_t{j} << 32) | i;
}
inline std::uint32_t key_first(std::uint64_t k) {
  return static_cast<std::uint32_t>(k >> 32);
}
inline std::uint32_t key_second(std::uint64_t k) {
  return static_cast<std::uint32_t>(k);
}

class NeighborList {
public:
  explicit NeighborList(double skin = 0.0) { set_skin(skin); }

  // skin >= 0 (throws std::invalid_argument otherwise); takes effect at the next build.
  void set_skin(double skin);
  double skin() const { return skin_; }

  // Optional: pre-size all buffers (otherwise they grow during the first builds).
  void reserve(std::size_t spheres, std::size_t pairs);

  // Rebuilds the list. position, radius (> 0) and body are indexed by sphere id (< 2^32 - 1);
  // spheres with equal body ids are never paired. The previous list moves to previous_keys().
  void build(std::span<const Eigen::Vector3d> position, std::span<const double> radius,
             std::span<const std::uint32_t> body);

  // True if some sphere moved more than skin/2 since the last build (or the sphere count
  // changed, or there was no build yet).
  bool needs_rebuild(std::span<const Eigen::Vector3d> position) const {
    return needs_rebuild(position, 0, position.size());
  }
  // The same test on the spheres [begin, end) only (one thread's share; the solver ORs them).
  bool needs_rebuild(std::span<const Eigen::Vector3d> position, std::size_t begin,
                     std::size_t end) const;

  // build() if needs_rebuild(); returns whether it rebuilt (then merge the contact history from
  // previous_keys() to keys()).
  bool update(std::span<const Eigen::Vector3d> position, std::span<const double> radius,
              std::span<const std::uint32_t> body) {
    if (!needs_rebuild(position)) return false;
    build(position, radius, body);
    return true;
  }

  std::size_t size() const { return keys_.size(); }
  std::span<const std::uint64_t> keys() const { return keys_; }    // ascending, unique
  std::span<const std::uint32_t> first() const { return first_; }  // first[k] < second[k]
  std::span<const std::uint32_t> second() const { return second_; }
  std::span<const std::uint64_t> previous_keys() const { return previous_keys_; }

  std::size_t build_count() const { return builds_; }
  // Sphere positions of the last build (what needs_rebuild() measures displacements from).
  std::span<const Eigen::Vector3d> reference_positions() const { return reference_; }
  // (skin/2)^2: a sphere farther than this from its reference position needs a rebuild; a list
  // never built (or built for another sphere count) has none, and needs one for every position.
  double move_limit2() const { return limit2_; }
  bool built_for(std::size_t spheres) const { return built_ && reference_.size() == spheres; }
  double cell_size() const { return cell_; }
  std::array<int, 3> grid() const { return dims_; }

private:
  // The steps of build(), in order.
  void start_build(std::span<const Eigen::Vector3d> position);
  Eigen::Vector3d size_grid(std::span<const Eigen::Vector3d> position,
                            std::span<const double> radius);
  void bin_spheres(std::span<const Eigen::Vector3d> position, std::span<const double> radius,
                   std::span<const std::uint32_t> body, const Eigen::Vector3d& lo);
  std::size_t scan_candidates();
  void sort_pairs(std::size_t np, std::size_t n);

  double skin_ = 0.0;
  double limit2_ = 0.0;  // (skin/2)² of the last build
  std::size_t builds_ = 0;
  bool built_ = false;
  double cell_ = 0.0;
  std::array<int, 3> dims_ = {0, 0, 0};

  std::vector<Eigen::Vector3d> reference_;  // positions at the last build
  // Cell-sorted copies (structure of arrays).
  std::vector<std::uint32_t> cell_of_, cell_start_, sorted_id_;  // cell_start_: CSR over cells
  std::vector<double> sx_, sy_, sz_, sr_;
  std::vector<std::uint32_t> sb_;
  std::vector<std::uint64_t> raw_;  // pairs in discovery order
  std::vector<std::uint32_t> row_start_;
  std::vector<std::uint64_t> keys_, previous_keys_;
  std::vector<std::uint32_t> first_, second_;
};

}  // namespace demkit::ref
