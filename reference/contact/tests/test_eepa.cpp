// Branch-by-branch tests of the EEPA normal kernel against hand-derived values (SPEC §1).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "reference/contact/eepa.hpp"

using namespace demkit::ref;

namespace {
EepaParams base() {
  EepaParams p;
  p.k1 = 1000;
  p.k2 = 3500;
  p.f0 = 0;
  p.kadh = 0;
  p.n = 1;
  p.chi = 1;
  p.e = 1;
  p.kt = 2.0 / 7.0 * 1000;
  p.mu = 0.5;
  return p;
}
double hys(const EepaCoeffs& c, NormalState& s, double d, Branch* b = nullptr) {
  Branch br;
  const double f = eepa_hysteretic(c, s, d, br);
  if (b) *b = br;
  return f;
}
}  // namespace

TEST(Eepa, ElasticWhenK1EqualsK2) {
  auto p = base();
  p.k2 = p.k1;
  p.f0 = -0.003;
  const auto c = make_eepa_coeffs(p);
  NormalState s;
  for (double d : {1e-6, 5e-6, 2e-6, 1e-7, 8e-6}) {
    Branch b;
    EXPECT_DOUBLE_EQ(hys(c, s, d, &b), -0.003 + 1000 * d);
    EXPECT_EQ(b, Branch::load);
    EXPECT_EQ(s.delta_p_n, 0.0);
  }
}

TEST(Eepa, LoadUnloadReloadToK1) {
  const auto c = make_eepa_coeffs(base());
  NormalState s;
  Branch b;
  EXPECT_NEAR(hys(c, s, 1e-5, &b), 0.01, 1e-15);
  EXPECT_EQ(b, Branch::load);
  const double dp = (1 - 1000.0 / 3500.0) * 1e-5;  // eq. 16
  EXPECT_NEAR(s.delta_p_n, dp, 1e-20);
  EXPECT_NEAR(hys(c, s, 9e-6, &b), 3500 * (9e-6 - dp), 1e-15);
  EXPECT_EQ(b, Branch::unload);
  EXPECT_NEAR(s.delta_p_n, dp, 1e-20);  // unloading leaves the state alone
  // Reload past the old maximum: back on the k1 curve, delta_p grows.
  EXPECT_NEAR(hys(c, s, 1.1e-5, &b), 0.011, 1e-15);
  EXPECT_EQ(b, Branch::load);
  EXPECT_NEAR(s.delta_p_n, (1 - 1000.0 / 3500.0) * 1.1e-5, 1e-20);
}

TEST(Eepa, PlateauBelowDeltaPWithoutAdhesion) {
  // kadh = 0: below delta_p the force is f0 and delta_p follows delta (adhesive row, kadh = 0).
  auto p = base();
  p.f0 = -0.003;
  const auto c = make_eepa_coeffs(p);
  NormalState s;
  hys(c, s, 1e-5);
  Branch b;
  EXPECT_DOUBLE_EQ(hys(c, s, 3e-6, &b), -0.003);
  EXPECT_EQ(b, Branch::adhesive);
  EXPECT_DOUBLE_EQ(s.delta_p_n, 3e-6);
  EXPECT_NEAR(hys(c, s, 4e-6, &b), -0.003 + 3500 * 1e-6, 1e-15);  // new k2 line from 3e-6
  EXPECT_EQ(b, Branch::unload);
}

TEST(Eepa, AdhesiveBranchAndReloadOnNewK2Line) {
  auto p = base();
  p.f0 = -0.003;
  p.kadh = 500;
  const auto c = make_eepa_coeffs(p);
  NormalState s;
  hys(c, s, 1e-5);
  const double dp = (1 - 1000.0 / 3500.0) * 1e-5;
  // delta_min = delta_p k2/(k2 + kadh) = 6.25e-6: the pull-off maximum sits there.
  const double dmin = dp * 3500 / 4000;
  EXPECT_NEAR(dmin, 6.25e-6, 1e-18);
  Branch b;
  EXPECT_NEAR(hys(c, s, dmin * (1 + 1e-9), &b), -0.003 - 500 * dmin, 1e-10);  // k2 * 1e-9 dmin
  EXPECT_EQ(b, Branch::unload);
  EXPECT_NEAR(hys(c, s, 5e-6, &b), -0.003 - 500 * 5e-6, 1e-15);
  EXPECT_EQ(b, Branch::adhesive);
  const double dp_new = 5e-6 + 500.0 / 3500.0 * 5e-6;
  EXPECT_NEAR(s.delta_p_n, dp_new, 1e-20);
  // Reload: a NEW k2 line through (5e-6, f0 - kadh 5e-6). The old line would still be adhesive.
  EXPECT_NEAR(hys(c, s, 5.5e-6, &b), -0.003 + 3500 * (5.5e-6 - dp_new), 1e-15);
  EXPECT_EQ(b, Branch::unload);
  EXPECT_NEAR(-0.003 + 3500 * (5.5e-6 - dp_new), -0.003 - 7.5e-4, 1e-15);
  // ... until it meets the k1 curve at delta = dp_new / lambda_p.
  const double meet = dp_new / (1 - 1000.0 / 3500.0);
  EXPECT_NEAR(hys(c, s, meet * 1.01, &b), -0.003 + 1000 * meet * 1.01, 1e-13);
  EXPECT_EQ(b, Branch::load);
}

TEST(Eepa, NonlinearExponentAndSeparateChi) {
  auto p = base();
  p.n = 1.5;
  p.chi = 1.2;
  p.k1 = 1e5;
  p.k2 = 3.5e5;
  p.kadh = 2e4;
  p.f0 = -0.001;
  const auto c = make_eepa_coeffs(p);
  NormalState s;
  Branch b;
  const double d1 = 2e-5;
  EXPECT_NEAR(hys(c, s, d1, &b), -0.001 + 1e5 * std::pow(d1, 1.5), 1e-15);
  EXPECT_NEAR(s.delta_p_n, (1 - 1 / 3.5) * std::pow(d1, 1.5), 1e-22);
  EXPECT_NEAR(delta_p_of(s, 1.5), std::pow((1 - 1 / 3.5), 1 / 1.5) * d1, 1e-18);
  const double d2 = 1.6e-5;
  EXPECT_NEAR(hys(c, s, d2, &b), -0.001 + 3.5e5 * (std::pow(d2, 1.5) - s.delta_p_n), 1e-15);
  EXPECT_EQ(b, Branch::unload);
  const double d3 = 2e-6;  // deep below: adhesive branch with its own exponent
  EXPECT_NEAR(hys(c, s, d3, &b), -0.001 - 2e4 * std::pow(d3, 1.2), 1e-15);
  EXPECT_EQ(b, Branch::adhesive);
  EXPECT_NEAR(s.delta_p_n, std::pow(d3, 1.5) + 2e4 / 3.5e5 * std::pow(d3, 1.2), 1e-22);
}

// f_hys is continuous in delta along any path: sweep load -> deep adhesive -> reload -> load with
// fine steps and bound every jump by the steepest local slope times the step.
TEST(Eepa, ContinuousAtEverySwitch) {
  for (double n : {1.0, 1.5}) {
    for (double chi : {n, 1.25}) {
      auto p = base();
      p.n = n;
      p.chi = chi;
      p.k1 = 1000 * std::pow(1e-5, 1 - n);  // similar force levels for both exponents
      p.k2 = 3.5 * p.k1;
      p.kadh = 0.5 * p.k1;
      p.f0 = -0.003;
      const auto c = make_eepa_coeffs(p);
      std::vector<double> path;
      const int N = 20000;
      for (int i = 1; i <= N; ++i)
        path.push_back(1e-5 * i / N);
      for (int i = N; i >= N / 20; --i)
        path.push_back(1e-5 * i / N);
      for (int i = N / 20; i <= 2 * N; ++i)
        path.push_back(1e-5 * i / N);
      NormalState s;
      double prev_f = hys(c, s, path[0]);
      double prev_d = path[0];
      int switches = 0;
      Branch prev_b = Branch::load;
      for (std::size_t i = 1; i < path.size(); ++i) {
        Branch b;
        const double f = hys(c, s, path[i], &b);
        const double dd = std::abs(path[i] - prev_d);
        // steepest slope of any branch over this step, n x k x delta^(n-1) bounded generously
        const double dm = std::max(path[i], prev_d);
        const double slope = 4 * std::max({c.k2 * n, c.kadh * chi}) *
                             std::max(std::pow(dm, n - 1), std::pow(dm, chi - 1));
        ASSERT_LE(std::abs(f - prev_f), slope * dd + 1e-15) << "n=" << n << " i=" << i;
        if (b != prev_b) ++switches;
        prev_b = b;
        prev_f = f;
        prev_d = path[i];
      }
      EXPECT_GE(switches, 4);  // load->unload->adhesive->unload->load
    }
  }
}

TEST(Eepa, SeparationResetsHistory) {
  auto p = base();
  p.f0 = -0.003;
  const auto c = make_eepa_coeffs(p);
  NormalState s;
  eepa_normal(c, 0, s, 1e-5, 0);
  EXPECT_GT(s.delta_p_n, 0);
  const auto r = eepa_normal(c, 0, s, 0.0, -0.1);
  EXPECT_EQ(r.branch, Branch::free);
  EXPECT_EQ(r.f_n, 0.0);
  EXPECT_EQ(s.delta_p_n, 0.0);
  // First touch again: attractive f0 at delta -> 0+ (SPEC §1).
  const auto r2 = eepa_normal(c, 0, s, 1e-12, 0);
  EXPECT_NEAR(r2.f_hys, -0.003, 1e-9);
  EXPECT_EQ(r2.branch, Branch::load);
}

// The total-normal friction limit is mu |f_hys + f_nd|: the dashpot counts (SPEC §1). Truth from
// the closed forms: f_hys = k1 delta on virgin loading, beta = sqrt(4 m* k1 / (1 + pi^2/ln^2 e)).
// (With delta_dot = 0, as in FrictionLimitVariants, f_n = f_hys and the dashpot's share is unseen.)
TEST(Eepa, TotalNormalFrictionLimitIncludesTheDashpot) {
  auto p = base();
  p.e = 0.4;
  p.friction_limit = FrictionLimit::total_normal;
  const auto c = make_eepa_coeffs(p);
  const double mstar = 2.618e-6, l = std::log(0.4);
  const double beta = std::sqrt(4 * mstar * 1000 / (1 + M_PI * M_PI / (l * l)));
  for (double v : {0.1, -0.01}) {  // approaching: f_nd adds to f_hys; separating: it takes away
    NormalState s;
    const auto r = eepa_normal(c, beta, s, 1e-6, v);
    EXPECT_NEAR(friction_limit(c, r, 1e-6), 0.5 * std::abs(1000 * 1e-6 + beta * v), 1e-15) << v;
  }
}

TEST(Eepa, DampingSignAndLimitForce) {
  auto p = base();
  p.e = 0.4;
  auto c = make_eepa_coeffs(p);
  const double mstar = 2.618e-6;
  const double beta = c.damping_n * std::sqrt(mstar);
  const double l = std::log(0.4);
  EXPECT_NEAR(beta, std::sqrt(4 * mstar * 1000 / (1 + M_PI * M_PI / (l * l))), 1e-18);
  NormalState s;
  auto r = eepa_normal(c, beta, s, 1e-6, 0.1);  // approaching: dashpot repulsive
  EXPECT_NEAR(r.f_nd, beta * 0.1, 1e-18);
  EXPECT_GT(r.f_nd, 0);
  eepa_normal(c, beta, s, 1e-5, 0.0);
  r = eepa_normal(c, beta, s, 7.2e-6, -0.1);  // on the plateau region, separating: tension
  EXPECT_LT(r.f_n, 0);
  p.limit_force = true;
  c = make_eepa_coeffs(p);
  NormalState s2;
  eepa_normal(c, beta, s2, 1e-5, 0.0);
  r = eepa_normal(c, beta, s2, 7.2e-6, -0.1);
  EXPECT_EQ(r.f_n, 0.0);
  EXPECT_LT(r.f_nd, 0.0);  // the dashpot itself is reported unclamped
  // limit_force has no effect with adhesion (LIGGGHTS semantics, SPEC §1)
  p.f0 = -0.003;
  c = make_eepa_coeffs(p);
  EXPECT_FALSE(c.clamp_tension);
}

TEST(Eepa, FrictionLimitVariants) {
  auto p = base();
  p.f0 = -0.003;
  p.kadh = 500;
  auto c = make_eepa_coeffs(p);
  NormalState s;
  auto r = eepa_normal(c, 0, s, 1e-5, 0);
  EXPECT_NEAR(friction_limit(c, r, 1e-5), 0.5 * (1000 + 500) * 1e-5,
              1e-15);  // mu (k1 + kadh) delta
  r = eepa_normal(c, 0, s, 2e-6, 0);
  EXPECT_EQ(r.branch, Branch::adhesive);
  EXPECT_NEAR(friction_limit(c, r, 2e-6), 0.0, 1e-18);  // exactly 0 on the adhesive branch
  p.friction_limit = FrictionLimit::total_normal;
  c = make_eepa_coeffs(p);
  EXPECT_NEAR(friction_limit(c, r, 2e-6), 0.5 * std::abs(-0.003 - 500 * 2e-6), 1e-15);
}

// positive-normal: mu max(f_n, 0). Closed forms (SPEC §1) on four states of one path (k1 1 kN/m,
// k2 3.5 kN/m, f0 -3 mN, kadh 500 N/m, mu 0.5, no dashpot): virgin loading to 10 um (f_n = f0 +
// k1 delta = 7 mN: the limit mu f_n, as total-normal), then on the unloading line f_n = f0 + k2
// (delta - delta_p), delta_p = (1 - k1/k2) 10 um: at 9 um f_n = 3.5 mN > 0 (mu f_n), at 7.5 um
// f_n = -1.75 mN < 0 (0, where eq13 gives mu (f_n - f0 + kadh delta) > 0), and at 2 um the adhesive
// branch f_n = f0 - kadh delta = -4 mN (0, where total-normal gives mu |f_n|).
TEST(Eepa, PositiveNormalFrictionLimitIsZeroInTension) {
  auto p = base();
  p.f0 = -0.003;
  p.kadh = 500;
  p.friction_limit = FrictionLimit::positive_normal;
  const auto c = make_eepa_coeffs(p);
  const double dp = (1 - 1000.0 / 3500.0) * 1e-5;
  NormalState s;
  auto r = eepa_normal(c, 0, s, 1e-5, 0);
  EXPECT_EQ(r.branch, Branch::load);
  EXPECT_NEAR(r.f_n, -0.003 + 1000 * 1e-5, 1e-15);
  EXPECT_NEAR(friction_limit(c, r, 1e-5), 0.5 * (-0.003 + 1000 * 1e-5), 1e-15);
  r = eepa_normal(c, 0, s, 9e-6, 0);
  EXPECT_EQ(r.branch, Branch::unload);
  EXPECT_NEAR(r.f_n, -0.003 + 3500 * (9e-6 - dp), 1e-15);
  EXPECT_NEAR(friction_limit(c, r, 9e-6), 0.5 * (-0.003 + 3500 * (9e-6 - dp)), 1e-15);
  r = eepa_normal(c, 0, s, 7.5e-6, 0);
  EXPECT_EQ(r.branch, Branch::unload);
  EXPECT_NEAR(r.f_n, -0.003 + 3500 * (7.5e-6 - dp), 1e-15);
  EXPECT_LT(r.f_n, 0.0);
  EXPECT_EQ(friction_limit(c, r, 7.5e-6), 0.0);
  auto q = p;
  q.friction_limit = FrictionLimit::eq13;
  EXPECT_NEAR(friction_limit(make_eepa_coeffs(q), r, 7.5e-6),
              0.5 * (3500 * (7.5e-6 - dp) + 500 * 7.5e-6), 1e-15);
  r = eepa_normal(c, 0, s, 2e-6, 0);
  EXPECT_EQ(r.branch, Branch::adhesive);
  EXPECT_NEAR(r.f_n, -0.003 - 500 * 2e-6, 1e-15);
  EXPECT_EQ(friction_limit(c, r, 2e-6), 0.0);
  q.friction_limit = FrictionLimit::total_normal;
  EXPECT_NEAR(friction_limit(make_eepa_coeffs(q), r, 2e-6), 0.5 * (0.003 + 500 * 2e-6), 1e-15);
}
