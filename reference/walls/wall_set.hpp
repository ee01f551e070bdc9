// The walls of a scene and their motion programs (SPEC §6: platens driven at a speed until a
// stress is reached or the platen leaves the sample; a removable side wall).
//
// A wall translates by a program: a sequence of MotionSegments, each a constant velocity and a
// stop condition evaluated BETWEEN steps on the loads of the latest force computation:
//   never | time elapsed in the segment >= T | travel (|displacement| since the segment began)
//   >= D | normal load >= F | stress = load / area >= S | load falls to <= F (or stress to <= S)
//   after having been above it during the segment | no particle touches the wall.
// A `remove` segment deactivates the wall at once (no contacts from then on; segments after it
// are ignored). After the last segment the wall stays still (velocity 0, program_done).
// When a segment stops, the next one starts at the same instant and its own condition is checked
// at once on the same loads (so zero-length segments, e.g. `remove` or a hold of T = 0, chain).
// Stops are quantised to the time step: a time or travel stop fires at the first step boundary at
// or after T (resp. D, with a 1e-3 dt slack against round-off of the accumulated time), a load
// stop at the first step boundary where the load satisfies it (overshoot <= |v| dt of travel).
//
// Normal load of a wall (what force/stress conditions and `stress` use, compressive > 0):
//   plane, disk: -F·n, F the total force of the particles on the wall, n the wall normal (the
//                load-cell reading of a platen; equals the sum of the contacts' f_n for face
//                contacts, and includes the axial part of rim contacts);
//   cylinder:    the sum of the contacts' normal forces f_n (the resultant F of a side wall is ~0
//                by symmetry); stress = average wall pressure when area = lateral area.
// Area defaults: disk pi R^2; finite cylinder 2 pi R (zmax - zmin); otherwise 0 (stress = NaN
// until set_area). For the uniaxial test set the platens' area to the mould area.
// [choice] Load conditions use the signed load: the viscous tension of unloading contacts can
// make it negative while particles still touch, so "leaves the sample" is best written as
// `until_free` (no contacts) rather than "load falls to <= 0", which would fire earlier.
//
// Step loop of a solver (velocity Verlet as in reference/integrate/rigid_body.hpp):
//
//     walls.begin_step(); compute_forces();          // t0: contacts via walls.contact(w, x, r),
//                                                    // wall_contact_force, walls.add_contact
//     for (...) {
//       verlet_first_half(...);                      // particles to t + dt
//       walls.step_motion(dt);                       // stop conditions on the loads at t, then
//                                                    // walls to t + dt with the segment velocity
//       walls.begin_step(); compute_forces();        // zero accumulators; contacts at t + dt
//       verlet_second_half(...);
//       trace.record(walls);                         // optional: positions, loads at t + dt
//     }
//
// Threads: give each thread its own std::vector<WallLoad>(walls.size()), accumulate into it with
// WallLoad::add, then walls.merge(buffer) for each thread in a fixed order (deterministic sums).
// Nothing in begin_step / add_contact / merge / step_motion / contact allocates or throws;
// the set-up functions (add, set_program, set_area) may throw std::invalid_argument.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "reference/contact/law.hpp"
#include "reference/walls/wall_force.hpp"
#include "reference/walls/wall_geometry.hpp"

namespace demkit::ref {

enum class SegmentKind : std::uint8_t { move, remove };

enum class StopKind : std::uint8_t {
  never,            // runs forever (until the program is replaced)
  time,             // elapsed >= value (s)
  travel,           // |displacement| >= value (m)
  force_at_least,   // normal load >= value (N)
  stress_at_least,  // normal load / area >= value (Pa)
  force_falls_to,   // normal load <= value (N), after it was > value within the segment
  stress_falls_to,  // normal load / area <= value (Pa), after it was > value within the segment
  no_contacts,      // no particle touches the wall
};

struct MotionSegment {
  SegmentKind kind = SegmentKind::move;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // m/s
  StopKind stop = StopKind::never;
  double value = 0.0;

  bool operator==(const MotionSegment& o) const {
    return kind == o.kind && velocity == o.velocity && stop == o.stop && value == o.value;
  }

  static MotionSegment move_for(const Eigen::Vector3d& v, double T) {
    return {SegmentKind::move, v, StopKind::time, T};
  }
  static MotionSegment hold_for(double T) { return move_for(Eigen::Vector3d::Zero(), T); }
  static MotionSegment move_by(const Eigen::Vector3d& v, double D) {
    return {SegmentKind::move, v, StopKind::travel, D};
  }
  static MotionSegment until_force(const Eigen::Vector3d& v, double F) {
    return {SegmentKind::move, v, StopKind::force_at_least, F};
  }
  static MotionSegment until_stress(const Eigen::Vector3d& v, double S) {
    return {SegmentKind::move, v, StopKind::stress_at_least, S};
  }
  static MotionSegment until_force_falls(const Eigen::Vector3d& v, double F) {
    return {SegmentKind::move, v, StopKind::force_falls_to, F};
  }
  static MotionSegment until_stress_falls(const Eigen::Vector3d& v, double S) {
    return {SegmentKind::move, v, StopKind::stress_falls_to, S};
  }
  static MotionSegment until_free(const Eigen::Vector3d& v) {
    return {SegmentKind::move, v, StopKind::no_contacts, 0.0};
  }
  static MotionSegment forever(const Eigen::Vector3d& v) {
    return {SegmentKind::move, v, StopKind::never, 0.0};
  }
  static MotionSegment remove() {
    return {SegmentKind::remove, Eigen::Vector3d::Zero(), StopKind::never, 0.0};
  }
};

// Per-wall accumulator of the particles' action on the wall during one force computation.
struct WallLoad {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // total force on the wall, N
  double normal_sum = 0.0;                          // sum of the contacts' f_n, N
  std::uint32_t contacts = 0;                       // touching sphere contacts

  void clear() {
    force.setZero();
    normal_sum = 0.0;
    contacts = 0;
  }
  // One contact: f_on_wall = -WallForce::force, f_n = WallForce::f_n.
  void add(const Eigen::Vector3d& f_on_wall, double f_n) {
    force += f_on_wall;
    normal_sum += f_n;
    ++contacts;
  }
  void add(const WallForce& f) { add(-f.force, f.f_n); }
  void merge(const WallLoad& o) {
    force += o.force;
    normal_sum += o.normal_sum;
    contacts += o.contacts;
  }
};

// One recorded row: the state of a wall after a step (position = the geometry's reference point).
struct WallSample {
  double t = 0.0;
  std::uint32_t wall = 0;
  bool active = true;
  std::uint32_t segment = 0;  // index of the running segment (== program length: done)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // total force of the particles on the wall
  double load = 0.0;                                // normal load (see top of file), N
  double stress = 0.0;                              // load / area, Pa (NaN if no area)
  std::uint32_t contacts = 0;
};

// Plain arrays indexed by wall. Read them freely; change them through the member functions.
struct WallSet {
  // configuration
  std::vector<std::string> name;
  std::vector<WallGeometry> geometry;  // geometry[w].point moves with the wall
  std::vector<WallLaw> law;            // per wall (the paper: side wall mu 0, platens 0.1)
  std::vector<double> area;            // m^2, for stress
  // state
  std::vector<Eigen::Vector3d> velocity;  // current velocity (used for the contacts), m/s
  std::vector<std::uint8_t> active;       // 0 once removed
  std::vector<WallLoad> load;             // accumulators of the latest force computation
  // programs
  std::vector<std::vector<MotionSegment>> program;
  std::vector<std::uint32_t> segment;          // running segment; == program[w].size(): done
  std::vector<double> segment_elapsed;         // s since the running segment began
  std::vector<Eigen::Vector3d> segment_start;  // position when it began
  std::vector<std::uint8_t> segment_armed;     // *_falls_to: the load has been above the value
  std::vector<double> segment_start_time;
  double time = 0.0;  // advanced by step_motion
  double last_dt = 0.0;

  std::size_t size() const { return geometry.size(); }

  // Set-up (may allocate / throw). Returns the wall index. Validates unit normal, radius > 0,
  // zmin < zmax. A new wall is active, still and has an empty program.
  std::size_t add(const WallGeometry& g, const WallLaw& wall_law, std::string wall_name = {});
  // Index of the wall called `wall_name`; size() if none.
  std::size_t find(std::string_view wall_name) const;
  void set_area(std::size_t w, double a);
  // Replaces the program and restarts it at segment 0 now; velocity becomes that of segment 0
  // (so the next force computation already sees it). Throws on a stress condition without an
  // area, a negative value for time/travel, non-finite numbers.
  void set_program(std::size_t w, std::vector<MotionSegment> segments);
  // Deactivates now: velocity 0, no contacts, the program ends.
  void remove(std::size_t w);

  // ---- per step (no allocation, no exception) ----
  void begin_step() {
    for (auto& l : load)
      l.clear();
  }
  void add_contact(std::size_t w, const WallForce& f) { load[w].add(f); }
  void merge(std::span<const WallLoad> thread_loads) {
    for (std::size_t w = 0; w < load.size() && w < thread_loads.size(); ++w)
      load[w].merge(thread_loads[w]);
  }
  // Contact of wall w with a sphere; none for a removed wall.
  WallContact contact(std::size_t w, const Eigen::Vector3d& x, double r) const {
    if (!active[w]) return {};
    return wall_contact(geometry[w], velocity[w], x, r);
  }
  // Evaluates the stop conditions on the current loads, advances the programs, then moves every
  // active wall by velocity * dt and advances time. Returns the number of segment transitions.
  int step_motion(double dt);

  // ---- queries ----
  const Eigen::Vector3d& position(std::size_t w) const { return geometry[w].point; }
  double normal_load(std::size_t w) const {
    if (geometry[w].kind == WallKind::cylinder_inside) return load[w].normal_sum;
    return -load[w].force.dot(geometry[w].normal);
  }
  double stress(std::size_t w) const {
    return area[w] > 0.0 ? normal_load(w) / area[w] : std::numeric_limits<double>::quiet_NaN();
  }
  bool program_done(std::size_t w) const { return segment[w] >= program[w].size(); }
  WallSample sample(std::size_t w) const;

private:
  bool stop_reached(std::size_t w, const MotionSegment& s);
  void start_segment(std::size_t w, std::uint32_t index);
  void deactivate(std::size_t w);
};

// Optional recorder of WallSamples (between steps; reserve() to keep it allocation-free).
struct WallTrace {
  std::vector<WallSample> rows;
  void reserve(std::size_t steps, std::size_t walls) { rows.reserve(steps * walls); }
  void record(const WallSet& walls) {
    for (std::size_t w = 0; w < walls.size(); ++w)
      rows.push_back(walls.sample(w));
  }
};

}  // namespace demkit::ref
