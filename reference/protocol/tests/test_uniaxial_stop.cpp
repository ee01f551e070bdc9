// The unconfined stop rules on synthetic stress-strain sequences (uniaxial_stop.hpp): a weak
// sample whose peak stays below the old 0.5 kPa arming stress stops after its peak, a
// first-contact crush does not end the stage, and a sample the old absolute rule handled stops
// at the same step as under that rule.
#include <gtest/gtest.h>

#include <cstddef>
#include <functional>
#include <string>

#include "reference/protocol/uniaxial_stop.hpp"

using namespace demkit::ref::protocol;

namespace {

constexpr double kDeps = 1e-5;         // strain per step of the synthetic sequences
constexpr std::size_t kSteps = 30000;  // eps_a up to 0.3, past max_strain = 0.25

struct Stop {
  std::size_t step = 0;
  std::string reason;
  double peak = 0, eps_peak = 0;
};

// Feeds sigma(eps_k), eps_k = k kDeps, k = 0, 1, ... until a rule stops.
// The platen in contact from eps = 0, the peak kept by the measurement's PeakTracker as in
// UniaxialTest::branch().
PeakTracker in_contact() {
  PeakTracker u;
  u.contact = true;
  return u;
}

std::string step(UnconfinedStop& rules, PeakTracker& u, double s, double eps) {
  u.observe_strain(eps, eps, s);
  return rules.step(u, s);
}

Stop run(const std::function<double(double)>& sigma, UnconfinedStop rules) {
  PeakTracker u = in_contact();
  for (std::size_t k = 0; k < kSteps; ++k) {
    const double eps = static_cast<double>(k) * kDeps;
    std::string r = step(rules, u, sigma(eps), eps);
    if (!r.empty()) return {k, r, u.peak, u.eps_peak};
  }
  return {kSteps, "none", u.peak, u.eps_peak};
}

// The rule before issue 22, as it was in UniaxialTest::branch(): both peak rules armed once the
// running peak reached peak_arm_stress = 500 Pa.
Stop run_absolute(const std::function<double(double)>& sigma) {
  const double drop = 0.5, post = 0.05, max_strain = 0.25, arm = 500;
  double peak = 0, eps_peak = 0;
  for (std::size_t k = 0; k < kSteps; ++k) {
    const double eps = static_cast<double>(k) * kDeps, s = sigma(eps);
    if (s > peak) {
      peak = s;
      eps_peak = eps;
    }
    const bool armed = peak >= arm;
    if (armed && s < drop * peak) return {k, "drop", peak, eps_peak};
    if (armed && eps >= eps_peak + post) return {k, "post_peak_strain", peak, eps_peak};
    if (eps >= max_strain) return {k, "max_strain", peak, eps_peak};
  }
  return {kSteps, "none", peak, eps_peak};
}

// Piecewise linear through (eps, sigma) points, constant past the last.
std::function<double(double)> polyline(std::vector<std::pair<double, double>> pts) {
  return [pts](double e) {
    if (e <= pts.front().first) return pts.front().second;
    for (std::size_t i = 1; i < pts.size(); ++i)
      if (e <= pts[i].first) {
        const auto [e0, s0] = pts[i - 1];
        const auto [e1, s1] = pts[i];
        return s0 + (s1 - s0) * (e - e0) / (e1 - e0);
      }
    return pts.back().second;
  };
}

}  // namespace

// A weak sample (lambda_p = 0, low adhesion): up to 300 Pa at eps_a = 0.015, then a linear fall
// through 150 Pa at eps_a = 0.025155 (between the grid's 0.02515 and 0.02516, so the first step
// below half the peak is k = 2516 whatever the rounding). The old rule never arms (peak < 500 Pa)
// and runs to max_strain.
TEST(UnconfinedStop, WeakSampleBelowTheOldArmingStressStopsAfterItsPeak) {
  const auto sigma = polyline({{0, 0}, {0.015, 300}, {0.015 + 2 * 0.010155, 0}});
  const Stop s = run(sigma, UnconfinedStop(StopRules{}));
  EXPECT_EQ(s.reason, "drop");
  EXPECT_EQ(s.step, 2516u);
  EXPECT_NEAR(s.peak, 300, 1e-9);         // the polyline's vertex, to rounding
  EXPECT_NEAR(s.eps_peak, 0.015, 1e-12);  // k = 1500
  const Stop old = run_absolute(sigma);
  EXPECT_EQ(old.reason, "max_strain");  // what the old rule did with it
}

// Below half its peak before arm_strain and never back above it: the post-peak-strain rule
// (which needs no stress) ends it 0.05 of strain after the peak, not max_strain.
TEST(UnconfinedStop, WeakSampleThatCrumblesEarlyStopsByPostPeakStrain) {
  const auto sigma = polyline({{0, 0}, {0.002, 80}, {0.004, 10}});
  const Stop s = run(sigma, UnconfinedStop(StopRules{}));
  EXPECT_EQ(s.reason, "post_peak_strain");
  EXPECT_NEAR(s.eps_peak, 0.002, 1e-12);
  EXPECT_NEAR(static_cast<double>(s.step) * kDeps, 0.052, 1.5 * kDeps);  // one grid step
}

// A first-contact crush (reports/flow-function.md, dt-0.3 seed 1 at 16 kPa: 523 Pa within
// eps_a = 0.0015, then a fall), then the sample's own rise to 2 kPa at eps_a = 0.02 and a fall
// through 1 kPa at eps_a = 0.030005 (k = 3001). The old rule stopped on the crush's fall.
TEST(UnconfinedStop, FirstContactCrushDoesNotStopTheRun) {
  const auto sigma = polyline(
      {{0, 0}, {0.0015, 523}, {0.003, 100}, {0.006, 100}, {0.02, 2000}, {0.02 + 2 * 0.010005, 0}});
  UnconfinedStop rules{StopRules{}};
  PeakTracker u = in_contact();
  for (std::size_t k = 0; k <= 650; ++k) {  // eps_a 0.0065: 100 ... 150 Pa, below 523 / 2
    const double eps = static_cast<double>(k) * kDeps;
    EXPECT_EQ(step(rules, u, sigma(eps), eps), "");
  }
  EXPECT_FALSE(rules.armed());
  const Stop s = run(sigma, UnconfinedStop(StopRules{}));
  EXPECT_EQ(s.reason, "drop");
  EXPECT_EQ(s.step, 3001u);
  EXPECT_NEAR(s.peak, 2000, 1e-9);
  const Stop old = run_absolute(sigma);
  EXPECT_EQ(old.reason, "drop");
  EXPECT_LT(static_cast<double>(old.step) * kDeps, 0.003);  // on the crush
}

// Where the absolute rule worked (the calibrated paper-size run's shapes: past 500 Pa at
// eps_a ~ 0.0025, a steady rise to the peak at eps_a >= 0.009, never below half of it until the
// stop), both rules stop at the same step, for either stop reason.
TEST(UnconfinedStop, SamplesTheAbsoluteRuleArmedStopAtTheSameStep) {
  // post_peak_strain: eskal-flow-function 16 kPa (2 210 Pa at 0.0137, 1 755 Pa at 0.0637)
  const auto slow = polyline({{0, 0}, {0.0025, 520}, {0.0137, 2210}, {0.07, 1700}});
  // drop: a reduced sample (peak at 0.0094, the earliest committed, then a fall)
  const auto fall = polyline({{0, 0}, {0.002, 600}, {0.0094, 1500}, {0.03, 200}});
  for (const auto& sigma : {slow, fall}) {
    const Stop s = run(sigma, UnconfinedStop(StopRules{})), old = run_absolute(sigma);
    EXPECT_EQ(s.reason, old.reason);
    EXPECT_EQ(s.step, old.step);
    EXPECT_EQ(s.peak, old.peak);
  }
  EXPECT_EQ(run(slow, UnconfinedStop(StopRules{})).reason, "post_peak_strain");
  EXPECT_EQ(run(fall, UnconfinedStop(StopRules{})).reason, "drop");
}

// max_strain stays the last resort: a sample still hardening at eps_a = 0.25.
TEST(UnconfinedStop, StillRisingAtMaxStrainIsNotAPeak) {
  const Stop s = run([](double e) { return 1e4 * e; }, UnconfinedStop(StopRules{}));
  EXPECT_EQ(s.reason, "max_strain");
  EXPECT_NEAR(static_cast<double>(s.step), 25000, 1);  // eps_a = 0.25, to one step of rounding
}
