// Motion programs of WallSet: stop conditions, transitions, removal, records.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "reference/walls/wall_set.hpp"

using namespace demkit::ref;
using Eigen::Vector3d;

namespace {
WallLaw law() {
  return make_wall_law(HertzMindlinParams{});
}

// A fake sample under a top platen: a linear spring of stiffness k whose free top is at z_top.
// Feeds the platen's accumulator as one contact while the platen is below z_top.
void load_platen(WallSet& walls, std::size_t w, double k, double z_top) {
  walls.begin_step();
  const double pen = z_top - walls.position(w).z();
  if (pen > 0.0) walls.load[w].add(Vector3d(0, 0, k * pen), k * pen);  // pushes the platen up
}
}  // namespace

TEST(WallMotion, StressStopThenLeaveSample) {
  // Top platen (normal -z) 1 mm above a 'sample' top; down at 5 mm/s until 100 kPa, then up at
  // 5 mm/s until no particle touches it.
  const double R = 7.5e-3, A = M_PI * R * R, k = 1e6, z_top = 10e-3, dt = 1e-5, v = 5e-3;
  WallSet walls;
  const auto top =
      walls.add(WallGeometry::disk(Vector3d(0, 0, 11e-3), Vector3d(0, 0, -1), R), law(), "top");
  EXPECT_NEAR(walls.area[top], A, 1e-18);
  walls.set_program(top, {MotionSegment::until_stress(Vector3d(0, 0, -v), 1e5),
                          MotionSegment::until_free(Vector3d(0, 0, v))});
  EXPECT_EQ(walls.velocity[top].z(), -v);  // the first force computation sees the velocity
  EXPECT_EQ(walls.find("top"), top);
  EXPECT_EQ(walls.find("nope"), walls.size());

  const double pen_stop = 1e5 * A / k;  // penetration at which the stress reaches 100 kPa
  double max_stress = 0, z_min = 1;
  int steps = 0, transitions = 0, reversal_step = -1, free_step = -1;
  load_platen(walls, top, k, z_top);
  while (!walls.program_done(top) && steps < 100000) {
    const int t = walls.step_motion(dt);
    ++steps;
    if (t && reversal_step < 0)
      reversal_step = steps;
    else if (t)
      free_step = steps;
    transitions += t;
    load_platen(walls, top, k, z_top);
    max_stress = std::max(max_stress, walls.stress(top));
    z_min = std::min(z_min, walls.position(top).z());
  }
  EXPECT_EQ(transitions, 2);
  ASSERT_GT(reversal_step, 0);
  ASSERT_GT(free_step, reversal_step);
  // The reversal happens at the first step boundary where the stress is >= 100 kPa: the platen
  // travelled at most one step beyond the stop penetration.
  EXPECT_GE(max_stress, 1e5);
  EXPECT_LT(max_stress, 1e5 + k * v * dt / A + 1e-6);
  EXPECT_GE(z_top - z_min, pen_stop - 1e-15);
  EXPECT_LE(z_top - z_min, pen_stop + v * dt + 1e-15);
  // It then went up until it lost the sample, and stands still above it.
  EXPECT_GE(walls.position(top).z(), z_top);
  EXPECT_LE(walls.position(top).z(), z_top + v * dt + 1e-15);
  EXPECT_EQ(walls.velocity[top], Vector3d::Zero());
  EXPECT_EQ(walls.load[top].contacts, 0u);
  const Vector3d before = walls.position(top);
  walls.step_motion(dt);
  EXPECT_EQ(walls.position(top), before);  // after the last segment the wall stays still
  EXPECT_TRUE(walls.active[top]);
}

TEST(WallMotion, ForceFallsToNeedsArming) {
  WallSet walls;
  const auto w = walls.add(WallGeometry::plane(Vector3d(0, 0, 1), Vector3d(0, 0, -1)), law());
  walls.set_program(w, {MotionSegment::until_force_falls(Vector3d(0, 0, -1), 0.5),
                        MotionSegment::forever(Vector3d(0, 0, 2))});
  auto set_load = [&](double f) {
    walls.begin_step();
    if (f != 0) walls.load[w].add(Vector3d(0, 0, f), f);
  };
  set_load(0.0);  // below the threshold but never above it: not a stop
  EXPECT_EQ(walls.step_motion(1e-3), 0);
  set_load(0.2);
  EXPECT_EQ(walls.step_motion(1e-3), 0);
  set_load(0.8);  // arms
  EXPECT_EQ(walls.step_motion(1e-3), 0);
  EXPECT_EQ(walls.segment[w], 0u);
  set_load(0.5);  // falls to <= 0.5: stop
  EXPECT_EQ(walls.step_motion(1e-3), 1);
  EXPECT_EQ(walls.segment[w], 1u);
  EXPECT_EQ(walls.velocity[w], Vector3d(0, 0, 2));
  EXPECT_NEAR(walls.position(w).z(), 1 - 3e-3 + 2e-3, 1e-15);
}

TEST(WallMotion, TimeAndTravelStopsAreExactInSteps) {
  WallSet walls;
  const auto w = walls.add(WallGeometry::plane(Vector3d::Zero(), Vector3d(0, 0, 1)), law());
  walls.set_area(w, 2.0);
  // dt = 1e-4 does not sum to 0.1 exactly in floating point; the stop must still take 1000 steps.
  walls.set_program(w, {MotionSegment::hold_for(0.1),
                        MotionSegment::move_by(Vector3d(0, 3e-3, 4e-3), 1e-5),
                        MotionSegment::move_for(Vector3d(1, 0, 0), 0.0)});  // zero-length
  int steps_hold = 0, steps_move = 0;
  while (!walls.program_done(w)) {
    walls.begin_step();
    const auto seg = walls.segment[w];
    walls.step_motion(1e-4);
    if (walls.program_done(w)) break;
    (seg == 0 && walls.segment[w] == 0 ? steps_hold : steps_move) += 1;
    ASSERT_LT(steps_hold + steps_move, 5000);
  }
  EXPECT_EQ(steps_hold, 1000);
  EXPECT_EQ(steps_move, 20);  // 1e-5 m at 5e-3 m/s = 2e-3 s = 20 steps
  EXPECT_NEAR((walls.position(w) - Vector3d(0, 6e-6, 8e-6)).norm(), 0.0, 1e-18);
  EXPECT_NEAR(walls.time, 1021 * 1e-4, 1e-12);
  EXPECT_EQ(walls.stress(w), 0.0);  // no contacts, area set
}

TEST(WallMotion, RemoveDeactivates) {
  WallSet walls;
  const auto side = walls.add(
      WallGeometry::cylinder_inside(Vector3d::Zero(), Vector3d(0, 0, 1), 7.5e-3, 0.0, 0.02), law(),
      "side");
  EXPECT_NEAR(walls.area[side], 2 * M_PI * 7.5e-3 * 0.02, 1e-18);
  const Vector3d x(7.2e-3, 0, 5e-3);
  EXPECT_TRUE(walls.contact(side, x, 5e-4).touching);
  walls.set_program(side, {MotionSegment::hold_for(1e-3), MotionSegment::remove(),
                           MotionSegment::forever(Vector3d(1, 0, 0))});
  int steps = 0;
  while (walls.active[side] && steps < 100) {
    walls.begin_step();
    walls.step_motion(1e-4);
    ++steps;
  }
  EXPECT_EQ(steps, 11);  // 10 steps of hold, removed at the next step boundary
  EXPECT_FALSE(walls.contact(side, x, 5e-4).touching);
  EXPECT_TRUE(walls.program_done(side));
  for (int i = 0; i < 5; ++i)
    walls.step_motion(1e-4);  // the segment after `remove` never runs
  EXPECT_EQ(walls.position(side), Vector3d::Zero());
  EXPECT_EQ(walls.velocity[side], Vector3d::Zero());

  // Direct removal.
  const auto p = walls.add(WallGeometry::plane(Vector3d::Zero(), Vector3d(0, 0, 1)), law());
  EXPECT_TRUE(walls.contact(p, Vector3d(0, 0, 1e-4), 5e-4).touching);
  walls.remove(p);
  EXPECT_FALSE(walls.contact(p, Vector3d(0, 0, 1e-4), 5e-4).touching);
}

TEST(WallMotion, CylinderLoadIsSumOfNormalForces) {
  WallSet walls;
  const auto side =
      walls.add(WallGeometry::cylinder_inside(Vector3d::Zero(), Vector3d(0, 0, 1), 1.0), law());
  walls.begin_step();
  walls.load[side].add(Vector3d(2, 0, 0), 2.0);  // two opposite contacts: resultant 0
  walls.load[side].add(Vector3d(-2, 0, 0), 2.0);
  EXPECT_EQ(walls.normal_load(side), 4.0);
  EXPECT_TRUE(std::isnan(walls.stress(side)));  // infinite cylinder: no default area
  EXPECT_THROW(walls.set_program(side, {MotionSegment::until_stress(Vector3d::Zero(), 1)}),
               std::invalid_argument);
  walls.set_area(side, 2.0);
  EXPECT_EQ(walls.stress(side), 2.0);
  EXPECT_NO_THROW(walls.set_program(side, {MotionSegment::until_stress(Vector3d::Zero(), 1)}));
  EXPECT_EQ(walls.step_motion(1e-3), 1);
}

TEST(WallMotion, ThreadBuffersMergeAndTrace) {
  WallSet walls;
  const auto a = walls.add(WallGeometry::plane(Vector3d::Zero(), Vector3d(0, 0, 1)), law(), "a");
  const auto b = walls.add(WallGeometry::disk(Vector3d(0, 0, 1), Vector3d(0, 0, -1), 0.5), law());
  walls.set_program(b, {MotionSegment::forever(Vector3d(0, 0, -0.1))});
  std::vector<WallLoad> t0(walls.size()), t1(walls.size());
  t0[a].add(Vector3d(0, 0, -1), 1);
  t1[a].add(Vector3d(0, 0, -2), 2);
  t1[b].add(Vector3d(0, 0, 3), 3);
  walls.begin_step();
  walls.merge(t0);
  walls.merge(t1);
  EXPECT_EQ(walls.normal_load(a), 3.0);
  EXPECT_EQ(walls.load[a].contacts, 2u);
  EXPECT_EQ(walls.normal_load(b), 3.0);
  WallTrace trace;
  trace.reserve(2, walls.size());
  walls.step_motion(0.5);
  trace.record(walls);
  ASSERT_EQ(trace.rows.size(), 2u);
  EXPECT_EQ(trace.rows[1].wall, 1u);
  EXPECT_EQ(trace.rows[1].t, 0.5);
  EXPECT_NEAR(trace.rows[1].position.z(), 0.95, 1e-15);
  EXPECT_EQ(trace.rows[1].velocity.z(), -0.1);
  EXPECT_NEAR(trace.rows[1].stress, 3.0 / (M_PI * 0.25), 1e-12);
  EXPECT_EQ(trace.rows[0].force.z(), -3.0);
}
