// Carrying per-pair contact history across neighbour-list rebuilds by a sorted-key merge
// (no hash map): both key lists are ascending (NeighborList guarantees it), so one linear pass
// finds, for every pair of the new list, its index in the old list.
//
// Use after every NeighborList::build() (the solver builds when needs_rebuild() says so;
// update() does both):
//
//     HistoryMap map;                       // member of the solver, reused (no allocation)
//     std::vector<double> dp, dp_scratch;   // one flat array per history field
//     ...
//     if (list.needs_rebuild(x)) {
//       list.build(x, r, body);
//       map.match(list.previous_keys(), list.keys());
//       map.apply(dp, dp_scratch, 0.0);     // same for every field (any copyable type)
//     }
//
// A pair that is not in the old list starts with `fresh`; pairs that left the list are dropped
// (they were at least r_i + r_j + skin apart, i.e. not in contact, and SPEC §1 drops history at
// separation anyway).
#pragma once

#include <cassert>
#include <cstdint>
#include <limits>
#include <span>
#include <utility>
#include <vector>

namespace demkit::ref {

inline constexpr std::uint32_t no_old_pair = std::numeric_limits<std::uint32_t>::max();

// old_index[k] = position of new_keys[k] in old_keys, or no_old_pair. Both inputs ascending and
// unique; O(old + new). Returns the number of pairs found in the old list.
inline std::size_t match_sorted_keys(std::span<const std::uint64_t> old_keys,
                                     std::span<const std::uint64_t> new_keys,
                                     std::span<std::uint32_t> old_index) {
  assert(old_index.size() >= new_keys.size());
  std::size_t a = 0, found = 0;
  const std::size_t na = old_keys.size();
  for (std::size_t k = 0; k < new_keys.size(); ++k) {
    const std::uint64_t key = new_keys[k];
    while (a < na && old_keys[a] < key)
      ++a;
    if (a < na && old_keys[a] == key) {
      old_index[k] = static_cast<std::uint32_t>(a++);
      ++found;
    } else {
      old_index[k] = no_old_pair;
    }
  }
  return found;
}

// new_values[k] = old_values[old_index[k]], or `fresh` where old_index[k] == no_old_pair.
template <class T>
void gather_history(std::span<const T> old_values, std::span<const std::uint32_t> old_index,
                    std::span<T> new_values, const T& fresh) {
  assert(new_values.size() == old_index.size());
  for (std::size_t k = 0; k < old_index.size(); ++k) {
    const std::uint32_t j = old_index[k];
    new_values[k] = j == no_old_pair ? fresh : old_values[j];
  }
}

// Holds the old-index map of the last match and applies it to history arrays in place (any
// copyable element type except bool: std::vector<bool> has no contiguous storage)
// (`values` aligned with the old list on entry, with the new list on return; `scratch` is swapped
// in, so keep one scratch vector per field type and reuse it).
class HistoryMap {
public:
  std::size_t match(std::span<const std::uint64_t> old_keys,
                    std::span<const std::uint64_t> new_keys) {
    index_.resize(new_keys.size());
    carried_ = match_sorted_keys(old_keys, new_keys, index_);
    return carried_;
  }
  template <class T>
  void apply(std::vector<T>& values, std::vector<T>& scratch, const T& fresh) const {
    scratch.resize(index_.size());
    gather_history<T>(values, index_, scratch, fresh);
    std::swap(values, scratch);
  }
  std::span<const std::uint32_t> index() const { return index_; }
  std::size_t carried() const { return carried_; }  // pairs present in both lists
  void reserve(std::size_t pairs) { index_.reserve(pairs); }

private:
  std::vector<std::uint32_t> index_;
  std::size_t carried_ = 0;
};

}  // namespace demkit::ref
