// The cut of the bodies between the threads of a team by measured time (owner mode; engine-
// internal: PairPass::rebalance). Results do not depend on the cut: every body sums its contacts in
// pair order whichever thread sums them, and a pair of two threads' bodies is computed by both
// from the same inputs. Only the time does, and the time of a body is not the same on every
// thread (shared pairs, the wall loads' thread, and on a VM two vCPUs that are not equally fast),
// so the cut follows what the threads measured rather than what they were given.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace demkit::ref {

// The next cut: thread t holds bodies [cut[t], cut[t+1]) and was busy busy[t] (any unit) in the
// last window. Each thread's speed is taken as its bodies per unit of busy time, and the cut moves
// half of the way to the one at which every thread would be busy equally long (half: the times
// are noisy and the speed of a body depends on its neighbours). A move of no boundary by more than
// `deadband` bodies, a busy time that is not positive, or a cut that is not one: `cut` unchanged.
// Every thread keeps at least one body.
std::vector<std::size_t> recut(const std::vector<std::size_t>& cut, const std::vector<double>& busy,
                               std::size_t deadband);

// A clock for busy times: the time-stamp counter where there is one (a few nanoseconds to read),
// else steady_clock's nanoseconds. Only differences on one thread are taken.
std::uint64_t team_ticks();

}  // namespace demkit::ref
