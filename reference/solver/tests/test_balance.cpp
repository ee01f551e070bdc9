// recut() (balance.hpp): the cut of the bodies between threads by measured busy time.
#include <gtest/gtest.h>

#include <cstddef>
#include <limits>
#include <vector>

#include "reference/solver/engine/balance.hpp"

using demkit::ref::recut;
using Cut = std::vector<std::size_t>;

TEST(Recut, MovesHalfWayToEqualBusyTimes) {
  // Thread 0 took 3 units for its 50 bodies, thread 1 one unit for its 50: at those speeds the
  // times are equal with thread 0 holding 100 * (50/3) / (50/3 + 50) = 25 bodies; half-way from
  // 50 is 37.5, rounded to 38.
  EXPECT_EQ(recut({0, 50, 100}, {3.0, 1.0}, 0), (Cut{0, 38, 100}));
  // The other way round: 75 for thread 0, half-way 62.5 -> 63 (llround: away from zero).
  EXPECT_EQ(recut({0, 50, 100}, {1.0, 3.0}, 0), (Cut{0, 63, 100}));
  // Equal times at an uneven cut: already balanced, nothing moves.
  EXPECT_EQ(recut({0, 30, 100}, {2.0, 2.0}, 0), (Cut{0, 30, 100}));
}

TEST(Recut, ThreeThreadsEachBoundaryFromTheSpeedsBeforeIt) {
  // Speeds 10/1, 10/1, 10/2 bodies per unit (sum 25): equal-time boundaries at 30 * 10/25 = 12
  // and 24, half-way from 10 and 20: 11 and 22.
  EXPECT_EQ(recut({0, 10, 20, 30}, {1.0, 1.0, 2.0}, 0), (Cut{0, 11, 22, 30}));
}

TEST(Recut, DeadBandKeepsTheCutForSmallMoves) {
  // 37.5 -> 38 is a move of 12 bodies: kept at a dead band of 12, taken at 11.
  EXPECT_EQ(recut({0, 50, 100}, {3.0, 1.0}, 12), (Cut{0, 50, 100}));
  EXPECT_EQ(recut({0, 50, 100}, {3.0, 1.0}, 11), (Cut{0, 38, 100}));
}

TEST(Recut, EveryThreadKeepsABody) {
  // Thread 0 a million times slower: it would hold no body; it keeps one (half-way from 2 is 1).
  EXPECT_EQ(recut({0, 2, 100}, {1e6, 1.0}, 0), (Cut{0, 1, 100}));
  EXPECT_EQ(recut({0, 1, 100}, {1e6, 1.0}, 0), (Cut{0, 1, 100}));
  // ... and the last thread too.
  EXPECT_EQ(recut({0, 99, 100}, {1.0, 1e6}, 0), (Cut{0, 99, 100}));
}

TEST(Recut, WhatIsNotACutOrATimeLeavesTheCut) {
  const Cut c{0, 50, 100};
  EXPECT_EQ(recut(c, {0.0, 1.0}, 0), c);                                      // no time measured
  EXPECT_EQ(recut(c, {-1.0, 1.0}, 0), c);                                     // negative
  EXPECT_EQ(recut(c, {1.0, std::numeric_limits<double>::infinity()}, 0), c);  // infinite
  EXPECT_EQ(recut(c, {1.0, 2.0, 3.0}, 0), c);                                 // sizes differ
  EXPECT_EQ(recut({0, 50, 50}, {1.0, 3.0}, 0), (Cut{0, 50, 50}));             // an empty share
  EXPECT_EQ(recut({0, 1}, {1.0}, 0), (Cut{0, 1}));                            // one thread
}
