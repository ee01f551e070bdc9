// The uniaxial flow-function test (SPEC §6) as a stage program driving a reference Solver:
//
//   fill()        stage 1: the rained bodies fall and settle (KE/PE < settle_ke_pe at every check
//                 and Z changed by less than settle_z_change over the last settle_window; a failure
//                 after fill_max_time), then the top platen is placed platen_gap above the highest
//                 sphere
//   load_to(s1)   stage 2, loading: the platen moves down at consolidation_speed until
//                 sigma_a >= s1; a later call continues the same path to a higher s1, so one
//                 path to the highest level passes every lower one (save() at each crossing)
//   branch()      from the state at a crossing: stage 2 unloading (up at consolidation_speed
//                 until no sphere touches the platen), stage 3 (mould removed, relax_time with
//                 the platen held, then down at unconfined_speed until a stop rule of
//                 uniaxial_stop.hpp)
//
// save()/restore() hold the Solver checkpoint, the stage state and the force-balance window, so
// branch() or load_to() after restore() in another process gives the same bits as in the process
// that saved (tested).
//
// Observation. Every step: sigma_a = top platen load / A (A the mould's cross-section), the
// stop rules, the running peak, the inertial number I = (v/H) d / sqrt(sigma_a/rho) where
// sigma_a >= inertial_min_stress. Every sample_interval a CurveRow (Z, f_at, forces, energy).
// Z_peak and f_atp are those of the row nearest the step of the peak (at most half a
// sample_interval away).
//
// Self-check (fails the run with std::runtime_error): the vertical force balance on the
// particles, F_top + W = F_bottom + F_side (F_side the vertical force of the mould on the
// particles), averaged over every step of the last balance_window before each quasi-static
// moment (end of the fill, each sigma1 crossing, end of the relaxation, the unconfined peak),
// must hold to balance_rel_tol of the mean max(F_top + W, F_bottom) (the relaxation's end over
// its own relax_balance_window, longer than the relaxed sample's ringing period); and I must stay
// below inertial_limit. (The mean residual over a window T is the particles' momentum change / T:
// it is small only when the sample moves steadily, and it catches forces the accounting misses.)
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference/protocol/uniaxial_measure.hpp"
#include "reference/protocol/uniaxial_params.hpp"
#include "reference/protocol/uniaxial_setup.hpp"
#include "reference/protocol/uniaxial_stop.hpp"
#include "reference/solver/solver.hpp"

namespace demkit::ref::protocol {

// A run that failed a physical self-check (force balance, inertial number) or a stop rule (fill
// not settled, sigma1 not reached, platen never leaving or never touching): the run failed, not
// the code. The CLI exits 1 for it (like a diverged run), not 3 (internal error).
struct RunFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class Stage : int { fill = 0, loading = 1, unloading = 2, relax = 3, unconfined = 4 };
const char* to_string(Stage s);

struct CurveRow {
  Stage stage = Stage::fill;
  double t = 0;  // s
  std::uint64_t step = 0;
  double H = 0;        // z of the top platen (m); NaN during the fill
  double eps_a = 0;    // platen travel / H at the stage's first contact (NaN before it)
  double sigma_a = 0;  // Pa
  double eta = 0;      // 1 - V_solid / (A H)
  double Z = 0;        // 2 N_body_pairs / N
  double f_at = 0;     // mean tensile contact force magnitude, N
  double tensile = 0;  // number of tensile sphere contacts
  double F_top = 0, F_bottom = 0,
         F_side = 0;      // N: platen loads, mould's vertical force on the particles
  double ke = 0, pe = 0;  // J
  double inertial = 0;    // I (0 below inertial_min_stress)
};

struct BalanceCheck {
  std::string moment;  // "fill", "sigma1", "relax", "peak"
  double t = 0;
  double residual = 0;  // mean (F_top + W - F_bottom - F_side) / scale over the window
  double scale = 0;     // max(F_top + W, F_bottom), N
  bool pass = true;
  // relax only: a sample still moving at the end of the relaxation (KE/PE at or above the fill's
  // settle_ke_pe, e.g. a cohesionless sample slumping once the mould is gone) is not at a
  // quasi-static moment, so a residual there is its inertia, not a fault: recorded, not fatal.
  bool quasi_static = true;
  double ke_pe = 0;  // KE/PE when the check was made (relax), else 0
};

struct FillResult {
  double time = 0;  // s simulated to settle
  double Z = 0, ke_pe = 0, z_change = 0;
  double highest = 0;  // top of the highest sphere, m
  std::uint64_t steps = 0;
};

struct Hooks {
  std::function<void(const CurveRow&)> row;             // every sample
  std::function<void(Stage, const Solver&)> stage_end;  // after each stage (snapshots)
  // Progress: stage, simulated time in the stage, steps so far in the stage.
  std::function<void(Stage, double, std::uint64_t)> progress;
};

class UniaxialTest {
public:
  UniaxialTest(const UniaxialParams& p, std::uint64_t seed, Hooks hooks = {});
  ~UniaxialTest();

  FillResult fill();
  void load_to(double sigma1);
  BranchResult branch();

  void save(std::ostream& out) const;
  void restore(std::istream& in);

  Solver& solver() { return *solver_; }
  const UniaxialLayout& layout() const { return layout_; }
  const LoadingState& loading() const { return load_; }
  const std::vector<BalanceCheck>& balance_checks() const { return checks_; }
  std::uint64_t seed() const { return seed_; }

private:
  double sigma_a() const;
  double platen_z() const;
  double porosity(double H) const;
  double highest_sphere_top() const;  // z of the highest sphere's top, m
  CurveRow sample(Stage s, double eps_a, double inertial) const;
  void emit(const CurveRow& r);
  bool balance_holds() const;  // the ring's mean residual is within balance_rel_tol (ring full)
  void check_balance(const std::string& moment, double num_sum, double scale_sum, std::size_t n,
                     double t, bool moving_allowed = false);
  void check_balance(const std::string& moment, bool moving_allowed = false) {
    check_balance(moment, bal_num_, bal_scale_, bal_count_, solver_->time(), moving_allowed);
  }
  std::pair<double, double> balance_terms() const;  // (F_top + W - F_bottom - F_side, scale)
  void record_balance();
  void emit_stage_end(Stage s, double eps_a);
  void advance(Stage s, std::uint64_t& stage_steps, double t0);
  double inertial_number(double speed) const;

  UniaxialParams p_;
  std::uint64_t seed_;
  Hooks hooks_;
  UniaxialLayout layout_;
  std::unique_ptr<Solver> solver_;
  LoadingState load_;
  MeasureRules rules_;          // the measurement (uniaxial_measure.hpp)
  PeakTracker unconfined_;      // of the current branch
  std::uint64_t every_ = 1;     // steps per row
  std::vector<CurveRow> rows_;  // rows of the current branch / loading (for the checks)
  std::vector<BalanceCheck> checks_;
  // Per-step balance residuals over the last balance_window (ring) and their running sums.
  std::vector<std::pair<double, double>> bal_ring_;
  std::size_t bal_next_ = 0, bal_count_ = 0;
  double bal_num_ = 0, bal_scale_ = 0;
};

}  // namespace demkit::ref::protocol
