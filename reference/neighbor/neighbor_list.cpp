// Cell-grid construction of the half Verlet list; see neighbor_list.hpp.
#include "reference/neighbor/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace demkit::ref {

namespace {

// Counting sort helper: counts[c] (c < m) become the *begin* offsets after the placement loop.
// Turns counts into running end offsets; the caller then places items in reverse order with
// --offset[c], which leaves offset[c] at the begin of bucket c and keeps the order stable.
inline void counts_to_ends(std::vector<std::uint32_t>& counts, std::size_t m) {
  std::uint32_t acc = 0;
  for (std::size_t c = 0; c < m; ++c) {
    acc += counts[c];
    counts[c] = acc;
  }
}

inline void sort_row(std::uint32_t* b, std::uint32_t* e) {
  if (e - b > 24) {
    std::sort(b, e);
    return;
  }
  for (std::uint32_t* p = b + 1; p < e; ++p) {  // insertion sort: rows are short
    const std::uint32_t v = *p;
    std::uint32_t* q = p;
    while (q > b && *(q - 1) > v) {
      *q = *(q - 1);
      --q;
    }
    *q = v;
  }
}

}  // namespace

void NeighborList::set_skin(double skin) {
  if (!(skin >= 0.0) || !std::isfinite(skin))
    throw std::invalid_argument("NeighborList: skin must be finite and >= 0");
  skin_ = skin;
}

void NeighborList::reserve(std::size_t spheres, std::size_t pairs) {
  reference_.reserve(spheres);
  cell_of_.reserve(spheres);
  cell_start_.reserve(2 * spheres + 65);
  sorted_id_.reserve(spheres);
  sx_.reserve(spheres);
  sy_.reserve(spheres);
  sz_.reserve(spheres);
  sr_.reserve(spheres);
  sb_.reserve(spheres);
  row_start_.reserve(spheres + 1);
  raw_.reserve(pairs);
  keys_.reserve(pairs);
  previous_keys_.reserve(pairs);
  first_.reserve(pairs);
  second_.reserve(pairs);
}

bool NeighborList::needs_rebuild(std::span<const Eigen::Vector3d> position, std::size_t begin,
                                 std::size_t end) const {
  if (!built_ || position.size() != reference_.size()) return true;
  const Eigen::Vector3d* ref = reference_.data();
  for (std::size_t s = begin; s < end; ++s) {
    if ((position[s] - ref[s]).squaredNorm() > limit2_) return true;
  }
  return false;
}

void NeighborList::build(std::span<const Eigen::Vector3d> position, std::span<const double> radius,
                         std::span<const std::uint32_t> body) {
  const std::size_t n = position.size();
  if (radius.size() != n || body.size() != n)
    throw std::invalid_argument("NeighborList::build: position/radius/body size mismatch");
  if (n >= std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("NeighborList::build: too many spheres");
  start_build(position);
  if (n < 2) {
    dims_ = {1, 1, 1};
    cell_ = 0.0;
    return;
  }
  const Eigen::Vector3d lo = size_grid(position, radius);
  bin_spheres(position, radius, body, lo);
  sort_pairs(scan_candidates(), n);
}

void NeighborList::start_build(std::span<const Eigen::Vector3d> position) {
  // The current list becomes the previous one (for the history merge); the displacement
  // reference is reset to the positions of this build.
  std::swap(keys_, previous_keys_);
  keys_.clear();
  first_.clear();
  second_.clear();
  reference_.assign(position.begin(), position.end());
  limit2_ = 0.25 * skin_ * skin_;
  built_ = true;
  ++builds_;
}

Eigen::Vector3d NeighborList::size_grid(std::span<const Eigen::Vector3d> position,
                                        std::span<const double> radius) {
  // Grid over the bounding box of the positions; returns its lower corner.
  const std::size_t n = position.size();
  Eigen::Vector3d lo = position[0], hi = position[0];
  double rmax = 0.0;
  for (std::size_t s = 0; s < n; ++s) {
    if (!position[s].allFinite() || !(radius[s] > 0.0) || !std::isfinite(radius[s]))
      throw std::invalid_argument("NeighborList::build: non-finite position or radius <= 0");
    lo = lo.cwiseMin(position[s]);
    hi = hi.cwiseMax(position[s]);
    rmax = std::max(rmax, radius[s]);
  }
  const Eigen::Vector3d ext = hi - lo;
  // Cells no smaller than the largest cut-off (+ a margin for the rounding of the cell index).
  double h = (2.0 * rmax + skin_) * (1.0 + 1e-12);
  const double cap = std::max(64.0, 2.0 * static_cast<double>(n));
  for (;;) {
    double total = 1.0;
    for (int k = 0; k < 3; ++k)
      total *= std::floor(std::min(ext[k] / h, 1e7)) + 1.0;
    if (total <= cap) break;
    h *= std::max(1.05, std::cbrt(total / cap));
  }
  cell_ = h;
  for (int k = 0; k < 3; ++k)
    dims_[k] = static_cast<int>(std::floor(ext[k] / h)) + 1;
  return lo;
}

void NeighborList::bin_spheres(std::span<const Eigen::Vector3d> position,
                               std::span<const double> radius, std::span<const std::uint32_t> body,
                               const Eigen::Vector3d& lo) {
  // Counting sort of the spheres into cells (stable: ascending id within a cell), then
  // cell-ordered copies of position, radius and body.
  const std::size_t n = position.size();
  const int nx = dims_[0], ny = dims_[1], nz = dims_[2];
  const std::size_t ncell = static_cast<std::size_t>(nx) * ny * nz;
  const double inv = 1.0 / cell_;
  cell_of_.resize(n);
  for (std::size_t s = 0; s < n; ++s) {
    const Eigen::Vector3d rel = (position[s] - lo) * inv;
    const int cx = std::min(static_cast<int>(rel.x()), nx - 1);
    const int cy = std::min(static_cast<int>(rel.y()), ny - 1);
    const int cz = std::min(static_cast<int>(rel.z()), nz - 1);
    cell_of_[s] = static_cast<std::uint32_t>(cx + nx * (cy + ny * cz));
  }
  cell_start_.assign(ncell + 1, 0);
  for (std::size_t s = 0; s < n; ++s)
    ++cell_start_[cell_of_[s]];
  counts_to_ends(cell_start_, ncell);
  cell_start_[ncell] = static_cast<std::uint32_t>(n);
  sorted_id_.resize(n);
  for (std::size_t s = n; s-- > 0;)
    sorted_id_[--cell_start_[cell_of_[s]]] = static_cast<std::uint32_t>(s);

  sx_.resize(n);
  sy_.resize(n);
  sz_.resize(n);
  sr_.resize(n);
  sb_.resize(n);
  for (std::size_t p = 0; p < n; ++p) {
    const std::uint32_t s = sorted_id_[p];
    sx_[p] = position[s].x();
    sy_[p] = position[s].y();
    sz_[p] = position[s].z();
    sr_[p] = radius[s];
    sb_[p] = body[s];
  }
}

std::size_t NeighborList::scan_candidates() {
  // For each sphere the forward half of the 27-cell stencil is five contiguous runs of the
  // cell-sorted arrays: the rest of its own cell plus cell x+1; row y+1 (cells x-1..x+1); rows
  // y-1..y+1 of layer z+1 (x-1..x+1 each). raw_ is kept at least `count + candidates of the
  // sphere` long, so hits are stored without a capacity check. Returns the number of pairs.
  // (Measured: gathering the runs into one buffer per cell, or a separate vectorisable distance
  // pass, gains nothing here; the cost is ~3 ns per candidate, ~29 candidates per sphere.)
  const std::size_t n = sx_.size();
  const int nx = dims_[0], ny = dims_[1], nz = dims_[2];
  const double* X = sx_.data();
  const double* Y = sy_.data();
  const double* Z = sz_.data();
  const double* Rs = sr_.data();
  const std::uint32_t* B = sb_.data();
  const std::uint32_t* ID = sorted_id_.data();
  const std::uint32_t* CS = cell_start_.data();
  std::size_t count = 0;
  if (raw_.size() < 4 * n) raw_.resize(4 * n);
  const double skin = skin_;
  auto row = [nx, ny](int cy, int cz) { return nx * (cy + ny * cz); };
  for (int cz = 0; cz < nz; ++cz) {
    for (int cy = 0; cy < ny; ++cy) {
      for (int cx = 0; cx < nx; ++cx) {
        const int c = cx + row(cy, cz);
        if (CS[c] == CS[c + 1]) continue;
        const int xa = std::max(cx - 1, 0), xb = std::min(cx + 2, nx);
        std::array<std::uint32_t, 10> run{};
        int nrun = 2;  // run[0] = p + 1 is set per sphere
        run[1] = CS[row(cy, cz) + xb];
        if (cy + 1 < ny) {
          run[nrun++] = CS[row(cy + 1, cz) + xa];
          run[nrun++] = CS[row(cy + 1, cz) + xb];
        }
        if (cz + 1 < nz) {
          for (int yy = std::max(cy - 1, 0); yy <= std::min(cy + 1, ny - 1); ++yy) {
            run[nrun++] = CS[row(yy, cz + 1) + xa];
            run[nrun++] = CS[row(yy, cz + 1) + xb];
          }
        }
        std::size_t other = 0;
        for (int k = 2; k < nrun; k += 2)
          other += run[k + 1] - run[k];
        for (std::uint32_t p = CS[c]; p < CS[c + 1]; ++p) {
          const double xi = X[p], yi = Y[p], zi = Z[p], ri = Rs[p];
          const std::uint32_t bi = B[p], idp = ID[p];
          const std::uint64_t hi_key = std::uint64_t{idp} << 32;
          run[0] = p + 1;
          const std::size_t need = count + other + (run[1] - run[0]);
          if (raw_.size() < need) raw_.resize(2 * need);
          std::uint64_t* const out = raw_.data();
          for (int k = 0; k < nrun; k += 2) {
            for (std::uint32_t q = run[k]; q < run[k + 1]; ++q) {
              const double dx = X[q] - xi, dy = Y[q] - yi, dz = Z[q] - zi;
              const double cut = (ri + Rs[q]) + skin;  // same rounding for either order
              if (dx * dx + dy * dy + dz * dz < cut * cut) [[unlikely]] {
                const std::uint32_t idq = ID[q];
                out[count] = idq > idp ? hi_key | idq : (std::uint64_t{idq} << 32) | idp;
                count += static_cast<std::size_t>(B[q] != bi);
              }
            }
          }
        }
      }
    }
  }
  return count;
}

void NeighborList::sort_pairs(std::size_t np, std::size_t n) {
  // Sort raw_[0, np) by key: counting sort on the first id, then each (short) row by the second.
  row_start_.assign(n + 1, 0);
  for (std::size_t k = 0; k < np; ++k)
    ++row_start_[key_first(raw_[k])];
  counts_to_ends(row_start_, n);
  row_start_[n] = static_cast<std::uint32_t>(np);
  second_.resize(np);
  for (std::size_t k = np; k-- > 0;)
    second_[--row_start_[key_first(raw_[k])]] = key_second(raw_[k]);
  first_.resize(np);
  keys_.resize(np);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t b = row_start_[i], e = row_start_[i + 1];
    sort_row(second_.data() + b, second_.data() + e);
    for (std::uint32_t k = b; k < e; ++k) {
      first_[k] = static_cast<std::uint32_t>(i);
      keys_[k] = (std::uint64_t{static_cast<std::uint32_t>(i)} << 32) | second_[k];
    }
  }
}

}  // namespace demkit::ref
