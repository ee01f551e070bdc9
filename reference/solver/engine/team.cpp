#include "reference/solver/engine/team.hpp"

#include <algorithm>

namespace demkit::ref {

void Team::reset(int threads) {
  const auto n = static_cast<std::size_t>(std::max(threads, 1));
  moved_by_thread_.assign(n, 0);
  barrier_.reset(n);
  relay_.reset(n);
  clock_.assign(n, Clock{});
}

BodyRange Team::bodies(std::size_t n, TeamSlot slot) const {
  if (cut_.size() == slot.size + 1) return {cut_[slot.me], cut_[slot.me + 1]};
  return ref::share(n, slot);
}

void Team::wait() {
  count_wait([this] { barrier_.wait(); });
}

bool Team::anyone_moved() const {
  int moved = 0;
  for (std::size_t t = 0; t < slot().size; ++t)
    moved |= moved_by_thread_[t];
  return moved != 0;
}

void Team::open_window() {
  Clock& c = clock_[slot().me];
  c.start = team_ticks();
  c.waited = 0;
}

void Team::close_window() {
  Clock& c = clock_[slot().me];
  c.busy = static_cast<double>(team_ticks() - c.start) - static_cast<double>(c.waited);
}

std::vector<double> Team::busy(std::size_t team) const {
  std::vector<double> b(team);
  for (std::size_t t = 0; t < team; ++t)
    b[t] = clock_[t].busy;
  return b;
}

}  // namespace demkit::ref
