// cases/bulk: Welch's test against GSL's t distribution (an implementation apart from Boost's),
// the power against a simulation, and the measurement of interchange curves against closed forms
// and against the kit's own step-by-step values for the same runs.
#include <gsl/gsl_cdf.h>
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <random>

#include "cases/bulk/bulk_judge.hpp"
#include "cases/bulk/bulk_measure.hpp"
#include "cases/bulk/bulk_run.hpp"
#include "cases/bulk/welch.hpp"
#include "input/json_reader.hpp"

namespace demkit::cases::bulk {
namespace {

TEST(BulkWelch, PValueIsGslsTwoSidedTailAtWelchsDegreesOfFreedom) {
  const Sample samples[][2] = {{{3, 1962, 284.8}, {12, 2170, 308.8}},
                               {{3, 0.4739, 0.0031}, {12, 0.4964, 0.0047}},
                               {{5, 10, 1}, {7, 12, 3}}};
  for (const auto& s : samples) {
    const Comparison c = welch(s[0], s[1], 0.05, 0.8);
    const double a = s[0].sd * s[0].sd / s[0].n, b = s[1].sd * s[1].sd / s[1].n;
    const double df = (a + b) * (a + b) / (a * a / (s[0].n - 1) + b * b / (s[1].n - 1));
    const double t = (s[0].mean - s[1].mean) / std::sqrt(a + b);
    EXPECT_NEAR(c.df, df, 1e-12 * df);
    EXPECT_NEAR(c.t, t, 1e-12 * std::abs(t));
    // Boost's and GSL's incomplete beta functions agree to ~1e-14; 1e-9 relative is room for
    // both, far below any p that changes a verdict
    EXPECT_NEAR(c.p, 2 * gsl_cdf_tdist_Q(std::abs(t), df), 1e-9 * c.p);
    // detectable = (t_{1-alpha/2} + t_power) se, the quantiles from GSL
    const double d = (gsl_cdf_tdist_Pinv(0.975, df) + gsl_cdf_tdist_Pinv(0.8, df)) * c.se;
    EXPECT_NEAR(c.detectable, d, 1e-9 * d);
  }
}

TEST(BulkWelch, DetectableDifferenceIsDetectedWithItsPower) {
  // Simulated: two normal samples of 30 seeds (sd 1 and 2) whose means differ by the detectable
  // difference are called "deviate" in 80 % of 4000 draws. Tolerance 0.03: the approximation
  // (t quantiles at the planned df; 1 % at these df) plus 3 binomial sd (3 x 0.0063).
  std::mt19937_64 rng(7);
  std::normal_distribution<double> z(0, 1);
  const Comparison plan = welch({30, 0, 1}, {30, 0, 2}, 0.05, 0.8);
  int hits = 0;
  const int draws = 4000;
  for (int k = 0; k < draws; ++k) {
    std::vector<double> x, y;
    for (int i = 0; i < 30; ++i) {
      x.push_back(plan.detectable + z(rng));
      y.push_back(2 * z(rng));
    }
    hits += welch(summarize(x), summarize(y), 0.05, 0.8).verdict == "deviate";
  }
  EXPECT_NEAR(hits / static_cast<double>(draws), 0.8, 0.03);
}

TEST(BulkWelch, OneSeedIsUndecidedNeverAgree) {
  const Comparison c = welch(summarize({1.0}), summarize({1.0, 1.1, 0.9}), 0.05, 0.8);
  EXPECT_EQ(c.verdict, "undecided");
  EXPECT_TRUE(std::isnan(c.p));
  EXPECT_EQ(welch(summarize({1.0, 1.0}), summarize({1.0, 1.0}), 0.05, 0.8).verdict, "agree");
  EXPECT_EQ(welch(summarize({1.0, 1.0}), summarize({2.0, 2.0}), 0.05, 0.8).verdict, "deviate");
}

TEST(BulkWelch, SeedsToDetectMakesTheDetectableDifferenceTheTarget) {
  const Comparison c = welch({3, 0, 1}, {3, 0, 1}, 0.05, 0.8);
  const int n = seeds_to_detect(c, 1.0);
  ASSERT_GT(n, 2);
  const auto at = [](std::size_t k) { return welch({k, 0, 1}, {k, 0, 1}, 0.05, 0.8).detectable; };
  EXPECT_LE(at(n), 1.0);
  EXPECT_GT(at(n - 1), 1.0);
}

// A level with closed-form curves: loading at 5 mm/s with sigma_a = k (H1 - H) after the touch at
// H1, unloading to free, unconfined sigma_a rising linearly in eps then falling.
LevelCurves closed_form(BulkRun& run) {
  run.solid_volume = 2e-7;
  run.mould_radius = 3e-3;
  run.area = M_PI * 9e-6;
  LevelCurves L;
  L.sigma1 = 16000;
  const double v = 5e-3, H0 = 0.02, H1 = 0.0199, k = 16000 / 2e-4;  // 16 kPa at 0.2 mm past H1
  for (int i = 0;; ++i) {
    const double t = i * 1e-4, H = H0 - v * t, s = H < H1 ? k * (H1 - H) : 0;
    L.confined.t.push_back(t);
    L.confined.H.push_back(H);
    L.confined.sigma_a.push_back(s);
    if (s >= L.sigma1) break;
  }
  const double Hs = L.confined.H.back(), ts = L.confined.t.back();
  for (int i = 1; i <= 10; ++i) {
    L.unloading.t.push_back(ts + i * 1e-4);
    L.unloading.H.push_back(Hs + v * i * 1e-4);
    L.unloading.sigma_a.push_back(i == 10 ? 0 : 1000);
  }
  const double Hc = L.unloading.H.back();
  for (int i = 0; i < 400; ++i) {
    const double H = Hc - 2e-3 * i * 1e-4, eps = (Hc - H) / Hc;
    L.unconfined.t.push_back(0.2 + i * 1e-4);
    L.unconfined.H.push_back(H);
    L.unconfined.sigma_a.push_back(i == 0 ? 0 : i <= 100 ? 2e5 * eps : 2e5 * L.unconfined.H[0]);
    L.unconfined.Z.push_back(i);
    L.unconfined.f_at.push_back(1e-3 * i);
  }
  // the peak: the first maximum, row 100 (rows after it hold a lower constant)
  for (int i = 101; i < 400; ++i)
    L.unconfined.sigma_a[static_cast<std::size_t>(i)] = 0.4 * L.unconfined.sigma_a[100];
  return L;
}

TEST(BulkMeasure, ClosedFormCurvesGiveTheirValues) {
  BulkRun run;
  const LevelCurves L = closed_form(run);
  const auto b = measure_level(L, run, MeasureSettings{});
  const auto& c = L.confined;
  std::size_t i500 = 0;
  while (c.sigma_a[i500] < 500)
    ++i500;
  const auto eta = [&](double H) { return 1 - run.solid_volume / (run.area * H); };
  EXPECT_EQ(b.eta_f, eta(c.H[i500]));
  EXPECT_EQ(b.H_sigma1, c.H.back());
  EXPECT_EQ(b.H_c, L.unloading.H.back());
  EXPECT_EQ(b.porosity_c, eta(L.unloading.H.back()));
  const auto& u = L.unconfined;
  EXPECT_EQ(b.sigma_u, u.sigma_a[100]);
  // eps from the first row with sigma_a > 0 (row 1)
  EXPECT_EQ(b.strain_at_peak, (u.H[1] - u.H[100]) / u.H[1]);
  EXPECT_EQ(b.Z_peak, 100);
  EXPECT_EQ(b.f_atp, 1e-3 * 100);
  EXPECT_TRUE(b.peak_reached);  // fell to 0.4 x the peak (< drop_fraction 0.5)
  const double Hf = c.H[i500];
  EXPECT_NEAR(b.bulk_plasticity, (Hf - b.H_c) / (Hf - b.H_sigma1), 1e-15);
  const Rates r = measure_rates(L);
  EXPECT_NEAR(r.consolidation, 5e-3, 1e-12);
  EXPECT_NEAR(r.unloading, 5e-3, 1e-12);
  EXPECT_NEAR(r.unconfined, 2e-3, 1e-12);
}

TEST(BulkMeasure, KitCurvesGiveTheKitsOwnValues) {
  // The kit's curves of seeds 13-15 (printed to 9 digits, every 20th step) measured here against
  // what the kit measured at every step of the same runs.
  const BulkRun run = read_bulk_run(DEMKIT_BULK_DIR "/kit-seeds-13-15");
  const auto kit = input::load_json_file(DEMKIT_BULK_DIR "/kit-seeds-13-15-result.json");
  const auto& ff = kit["flow_function"][0];
  ASSERT_EQ(ff["sigma1"].get<double>(), 16000);
  for (std::size_t i = 0; i < run.seeds.size(); ++i) {
    const auto b = measure_level(run.curves[i][0], run, settings_from_result(kit));
    // eta_c: the same row (the platen free), H printed to 9 digits: |d eta| <= (1 - eta) 5e-9
    const double eta_c = ff["porosity_c"]["per_seed"][i].get<double>();
    EXPECT_NEAR(b.porosity_c, eta_c, (1 - eta_c) * 5e-9) << "seed " << run.seeds[i];
    // sigma_u: the rows are a subset of the steps, so their peak is not above the kit's (to the
    // 9 printed digits) and, measured, within 0.01 % of it; asserted within 1 %, a third of the
    // paper's repeatability COV (3.4 %)
    const double su = ff["sigma_u"]["per_seed"][i].get<double>();
    EXPECT_LE(b.sigma_u, su * (1 + 5e-9));
    EXPECT_GE(b.sigma_u, su * 0.99);
    // H at sigma1: the crossing row is the kit's crossing step
    EXPECT_NEAR(b.H_sigma1, kit["flow_function"][0]["H_sigma1"]["per_seed"][i].get<double>(),
                5e-9 * b.H_sigma1);
  }
}

}  // namespace
}  // namespace demkit::cases::bulk
