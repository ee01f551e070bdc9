// demkit oracles — private: event-located adaptive integration of a smooth autonomous 2-D ODE
// (Boost.Odeint Runge–Kutta–Fehlberg 7(8) with step-size control).
#pragma once

#include <array>
#include <functional>
#include <vector>

namespace demkit::oracles::detail {

using State2 = std::array<double, 2>;
using Rhs2 = std::function<void(const State2&, State2&)>;

struct Event2 {
  std::function<double(const State2&)> g;
  int dir;  ///< -1: g falls through 0 (from > 0 to < 0); +1: rises (from < 0 to > 0)
  int id;
  bool terminal;  ///< stop the segment here (a branch switch); else only reported
};

struct Hit2 {
  int id;
  double t;
  State2 x;
};

struct StepRecord {
  double t;
  State2 x;
};

struct SegmentRun {
  bool hit = false;  ///< a terminal event ended the run (else t_max was reached)
  Hit2 terminal{};
  double t_end = 0;
  State2 x_end{};
  std::vector<StepRecord> steps;  ///< accepted step points (incl. start), when recorded
};

struct EventIntegrator {
  double abs_tol = 1e-13;
  double rel_tol = 1e-13;
  double dt_max = 0.1;
  double dt_init = 1e-3;
  bool record_steps = false;
  /// Optional state-dependent cap on the step size (e.g. geometric grading towards a singular
  /// point of the right-hand side); empty = none.
  std::function<double(const State2&)> dt_limit;

  /// Integrates x' = rhs(x) from (t0, x0) until the first terminal event (located by Brent on
  /// single RK78 steps from the last accepted point) or t_max. Non-terminal events are reported
  /// in time order through on_event. Throws std::runtime_error if the step size underflows.
  SegmentRun run(const Rhs2& rhs, double t0, const State2& x0, double t_max,
                 const std::vector<Event2>& events,
                 const std::function<void(const Hit2&)>& on_event) const;

  /// One explicit RK78 step of size h from x (used for event location and dense sampling).
  static State2 single_step(const Rhs2& rhs, const State2& x, double t, double h);
};

}  // namespace demkit::oracles::detail
