// Law helpers and the path oracle (SPEC §1 table).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <span>
#include <stdexcept>
#include <vector>

#include "demkit/oracles/law.hpp"
#include "demkit/oracles/path.hpp"

using namespace demkit::oracles;

namespace {

Law make(double k1, double k2, double f0, double kadh, double n, double chi, double e = 1) {
  return {.k1 = k1,
          .k2 = k2,
          .f0 = f0,
          .kadh = kadh,
          .n = n,
          .chi = chi,
          .e = e,
          .mass_star = 2.618e-6};
}

// A hand-computed row of the path oracle.
struct Row {
  Branch b;
  double f, dp;
};

// The oracle's rows p equal ex: branch exactly, f_hys to tol_f, delta_p to tol_dp.
void expect_rows(const std::vector<PathPoint>& p, std::span<const Row> ex, double tol_f,
                 double tol_dp) {
  ASSERT_EQ(p.size(), ex.size());
  for (std::size_t i = 0; i < ex.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(p[i].branch, ex[i].b);
    EXPECT_NEAR(p[i].f_hys, ex[i].f, tol_f);
    EXPECT_NEAR(p[i].delta_p, ex[i].dp, tol_dp);
  }
}

}  // namespace

TEST(Law, BranchNames) {
  EXPECT_STREQ(branch_name(Branch::free), "free");
  EXPECT_STREQ(branch_name(Branch::load), "load");
  EXPECT_STREQ(branch_name(Branch::unload), "unload");
  EXPECT_STREQ(branch_name(Branch::adhesive), "adhesive");
}

TEST(Law, ChiDefaultsToN) {
  Law l;
  l.n = 1.5;
  EXPECT_EQ(chi_of(l), 1.5);
  l.chi = 1.2;
  EXPECT_EQ(chi_of(l), 1.2);
}

TEST(Law, DampingCoefficient) {
  Law l = make(1000, 1000, 0, 0, 1, 1, 1.0);
  EXPECT_EQ(damping_coefficient(l), 0.0);
  l.e = 0.4;
  // beta = 2 zeta sqrt(m k1), zeta = -ln e / sqrt(ln^2 e + pi^2)
  const double le = std::log(0.4);
  const double zeta = -le / std::sqrt(le * le + std::numbers::pi * std::numbers::pi);
  EXPECT_NEAR(damping_coefficient(l), 2 * zeta * std::sqrt(2.618e-6 * 1000), 1e-18);
}

TEST(Law, ValidateRejectsBadParameters) {
  EXPECT_NO_THROW(validate(make(1000, 3500, -0.003, 0, 1, 1, 0.4), true));
  EXPECT_THROW(validate(make(0, 3500, 0, 0, 1, 1)), std::invalid_argument);
  EXPECT_THROW(validate(make(1000, 900, 0, 0, 1, 1)), std::invalid_argument);     // k2 < k1
  EXPECT_THROW(validate(make(1000, 3500, 0.1, 0, 1, 1)), std::invalid_argument);  // f0 > 0
  EXPECT_THROW(validate(make(1000, 3500, 0, -1, 1, 1)), std::invalid_argument);
  EXPECT_THROW(validate(make(1000, 3500, 0, 0, 0, 1)), std::invalid_argument);
  EXPECT_THROW(validate(make(1000, 3500, 0, 0, 1, 1, 0.0)), std::invalid_argument);
  EXPECT_THROW(validate(make(1000, 3500, 0, 0, 1, 1, 1.1)), std::invalid_argument);
  Law l = make(1000, 3500, 0, 0, 1, 1);
  l.mass_star = 0;
  EXPECT_NO_THROW(validate(l));
  EXPECT_THROW(validate(l, true), std::invalid_argument);
}

TEST(Law, DeltaMin) {
  // chi = n: delta_min^n = dp^n k2/(k2 + kadh)
  const Law l = make(1000, 2000, 0, 500, 1, 1);
  EXPECT_NEAR(delta_min(l, 0.6e-3), 0.48e-3, 1e-18);
  const Law l15 = make(1, 4, 0, 0.3, 1.5, 1.5);
  EXPECT_NEAR(std::pow(delta_min(l15, 0.5), 1.5), std::pow(0.5, 1.5) * 4 / 4.3, 1e-15);
  // chi != n: root of k2 (d^n - dp^n) + kadh d^chi = 0
  const Law lc = make(1, 4, 0, 0.3, 1.5, 1.2);
  const double d = delta_min(lc, 0.5);
  EXPECT_GT(d, 0);
  EXPECT_LT(d, 0.5);
  EXPECT_NEAR(4 * (std::pow(d, 1.5) - std::pow(0.5, 1.5)) + 0.3 * std::pow(d, 1.2), 0.0, 1e-15);
  EXPECT_EQ(delta_min(lc, 0.0), 0.0);
  EXPECT_EQ(delta_min(make(1, 4, 0, 0, 1.5, 1.2), 0.5), 0.5);  // kadh = 0: the plateau starts at dp
}

// n = 1 hand-computed sequence: k1 = 1000, k2 = 2000 (lambda_p = 1/2), kadh = 500, f0 = -1 mN.
TEST(Path, HandComputedLinear) {
  const Law l = make(1000, 2000, -0.001, 500, 1, 1);
  const std::vector<double> d = {1.0e-3, 0.8e-3, 1.2e-3, 0.4e-3, 0.45e-3, 1.1e-3, 0.0, 0.2e-3};
  const auto p = path_oracle(l, d);
  ASSERT_EQ(p.size(), d.size());
  const Row ex[] = {
      // 1.0 mm: t = 2000*1e-3 = 2 >= k1 d = 1 -> load, f = -0.001 + 1, dp = 0.5 d
      {Branch::load, 0.999, 0.5e-3},
      // 0.8 mm: t = 2000*(0.8-0.5)e-3 = 0.6 < 0.8, > -0.4 -> unload, f = 0.599
      {Branch::unload, 0.599, 0.5e-3},
      // 1.2 mm: t = 2000*0.7e-3 = 1.4 >= 1.2 -> reload reaches k1: f = 1.199, dp = 0.6 mm
      {Branch::load, 1.199, 0.6e-3},
      // 0.4 mm: t = 2000*(0.4-0.6)e-3 = -0.4 <= -kadh d = -0.2 -> adhesive, f = -0.201,
      //         dp = d + (kadh/k2) d = 0.4 + 0.1 = 0.5 mm (delta_min of the old line was 0.48 mm)
      {Branch::adhesive, -0.201, 0.5e-3},
      // 0.45 mm: NEW line t = 2000*(0.45-0.5)e-3 = -0.1 > -0.225 -> unload, f = -0.101
      //          (the old line through dp = 0.6 mm would give t = -0.3 -> adhesive, f = -0.226)
      {Branch::unload, -0.101, 0.5e-3},
      // 1.1 mm: t = 2000*0.6e-3 = 1.2 >= 1.1 -> load, f = 1.099, dp = 0.55 mm
      //         (old line: t = 1.0 < 1.1 would still be unloading)
      {Branch::load, 1.099, 0.55e-3},
      // separation: history lost
      {Branch::free, 0.0, 0.0},
      // 0.2 mm after reset: virgin loading again, f = -0.001 + 0.2
      {Branch::load, 0.199, 0.1e-3},
  };
  expect_rows(p, ex, 1e-12, 1e-16);
}

// n = 1.5, chi = 1.2 (chi != n), k1 = 1, k2 = 4 (lambda_p = 3/4), kadh = 0.3, f0 = -0.002.
// Expected values computed step by step from the table (independent Python transcription).
TEST(Path, HandComputedNonlinearChiNotN) {
  const Law l = make(1, 4, -0.002, 0.3, 1.5, 1.2);
  const std::vector<double> d = {0.5, 0.4, 0.6, 0.2, 0.21, 0.3, 0.0, 0.1};
  const auto p = path_oracle(l, d);
  const Row ex[] = {
      // 0.5: t = 4*0.5^1.5 = 1.41421 >= 0.353553 -> load; dp^1.5 = 0.75*0.5^1.5
      {Branch::load, 0.35155339059327378, 0.4127409061118284},
      // 0.4: t = -0.0487313 in (-0.3*0.4^1.2 = -0.0999064, 0.252982) -> unload below dp (tensile)
      {Branch::unload, -0.050731320525939871, 0.4127409061118284},
      // 0.6: t = 0.798372 >= 0.464758 -> load
      {Branch::load, 0.46275800154489, 0.49528908733419402},
      // 0.2: t = -1.0365 <= -0.0434868 -> adhesive; dp^1.5 = 0.2^1.5 + (0.3/4) 0.2^1.2
      {Branch::adhesive, -0.045486779820661745, 0.21589482238799665},
      // 0.21: new line t = -0.0163213 > -0.0461089 -> unload (old line: t = -1.00934 -> adhesive)
      {Branch::unload, -0.018321297844337614, 0.21589482238799665},
      // 0.3: t = 0.256009 >= 0.164317 -> the new k2 line has met k1: load
      {Branch::load, 0.16231676725154981, 0.24764454366709701},
      {Branch::free, 0.0, 0.0},
      {Branch::load, 0.029622776601683797, 0.08254818122236568},
  };
  expect_rows(p, ex, 1e-14, 1e-14);
}

TEST(Path, FirstTouchGivesF0) {
  const Law l = make(1000, 3500, -0.003, 0, 1, 1);
  const auto p = path_oracle(l, {1e-15});
  EXPECT_NEAR(p[0].f_hys, -0.003, 1e-11);
  EXPECT_EQ(p[0].branch, Branch::load);
}

TEST(Path, ElasticWhenK1EqualsK2) {
  const Law l = make(1000, 1000, -0.001, 500, 1, 1);
  const auto p = path_oracle(l, {1e-3, 0.5e-3, 0.1e-3, 0.7e-3});
  for (const auto& q : p) {
    EXPECT_EQ(q.branch, Branch::load);
    EXPECT_EQ(q.delta_p, 0.0);
  }
  EXPECT_NEAR(p[1].f_hys, -0.001 + 0.5, 1e-12);
}

// Dense sweeps through every kind of switch: |f(d_i+1) - f(d_i)| <= Lip |d_i+1 - d_i|, i.e. no
// jump at any switch, for several exponents (chi >= 1 so the Lipschitz constant is finite).
TEST(Path, ContinuousAtEverySwitch) {
  struct Case {
    double n, chi;
  };
  for (const Case c : {Case{1, 1}, Case{1.5, 1.5}, Case{1.5, 1.2}, Case{2, 1}, Case{1.2, 1.7}}) {
    SCOPED_TRACE(c.n * 10 + c.chi);
    const Law l = make(1, 4, -0.002, 0.3, c.n, c.chi);
    // load to 1, unload to 0.05 (through delta_min), reload to 1.3 (meets k1), unload to 0.1,
    // reload to 0.2 (new line from the adhesive branch), back to 0.02.
    std::vector<double> d;
    const double h = 1e-5;
    auto ramp = [&](double a, double b) {
      const int steps = static_cast<int>(std::abs(b - a) / h);
      for (int i = 1; i <= steps; ++i)
        d.push_back(a + (b - a) * i / steps);
    };
    ramp(0, 1);
    ramp(1, 0.05);
    ramp(0.05, 1.3);
    ramp(1.3, 0.1);
    ramp(0.1, 0.2);
    ramp(0.2, 0.02);
    const auto p = path_oracle(l, d);
    const double lip = c.n * 4 * std::pow(1.3, c.n - 1) + c.chi * 0.3 * std::pow(1.3, c.chi - 1);
    int switches = 0;
    for (std::size_t i = 1; i < d.size(); ++i) {
      if (p[i].branch != p[i - 1].branch) ++switches;
      ASSERT_LE(std::abs(p[i].f_hys - p[i - 1].f_hys), lip * std::abs(d[i] - d[i - 1]) * (1 + 1e-9))
          << "jump at d = " << d[i] << " (" << branch_name(p[i - 1].branch) << " -> "
          << branch_name(p[i].branch) << ")";
    }
    EXPECT_GE(switches, 6);
  }
}
