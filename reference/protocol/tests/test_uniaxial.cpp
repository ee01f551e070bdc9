// The uniaxial stage program: the rain generator keeps every sphere clear of every wall and of
// every other sphere; branching the unloading from a checkpoint taken at a sigma1 crossing of
// the path to a higher level gives exactly (bitwise) the separate run's result.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <sstream>

#include "reference/body/clump.hpp"
#include "reference/protocol/uniaxial.hpp"

using namespace demkit::ref;
using namespace demkit::ref::protocol;

namespace {

// A small, fast set: 60 particles in a 2.5 mm mould, fast platens, short relaxation. The
// physics self-checks are relaxed (they are exercised by the uniaxial case tier at SPEC rates).
UniaxialParams small_params() {
  UniaxialParams p;
  p.particles = 60;
  p.geometry.mould_radius = 2.5e-3;
  p.geometry.platen_radius = 3e-3;
  p.dt_factor = 0.2;
  p.stages.consolidation_speed = 0.02;
  p.stages.unconfined_speed = 0.02;
  p.stages.relax_time = 0.01;
  p.stages.settle_ke_pe = 1e-4;
  p.stages.inertial_limit = 1e9;
  p.stages.balance_rel_tol = 1e9;
  p.stages.post_peak_strain = 0.02;
  p.sigma1 = {4e3, 8e3};
  return p;
}

// The small set without adhesion, one level (4 kPa).
UniaxialParams cohesionless_params() {
  UniaxialParams p = small_params();
  p.law.f0 = 0;
  p.sigma1 = {4e3};
  return p;
}

void fill_and_load(UniaxialTest& t, const UniaxialParams& p) {
  t.fill();
  t.load_to(p.sigma1[0]);
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Every listed double member of a and b has the same bits.
template <class T>
void expect_same_bits(const T& a, const T& b, std::initializer_list<double T::*> fields) {
  for (auto f : fields)
    EXPECT_TRUE(same_bits(a.*f, b.*f)) << a.*f << " vs " << b.*f;
}

void expect_same(const BranchResult& a, const BranchResult& b) {
  using B = BranchResult;
  expect_same_bits(a, b,
                   {&B::sigma_u, &B::strain_at_peak, &B::porosity_c, &B::Z_peak, &B::f_atp,
                    &B::bulk_plasticity, &B::inertial_number_max, &B::t_peak, &B::H_c});
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.stop_reason, b.stop_reason);
}

}  // namespace

TEST(UniaxialRain, EverySphereClearOfWallsAndOthers) {
  UniaxialParams p;  // the paper's size
  UniaxialLayout L;
  const DemSystem s = build_uniaxial_system(p, 7, L);
  ASSERT_EQ(s.bodies.size(), 2200u);
  // the rain region's height: solid fraction 0.15 in r <= 6.75 mm from z = 0.75 mm
  const double V = paired_particle().volume;
  EXPECT_NEAR(2200 * V / (std::numbers::pi * 6.75e-3 * 6.75e-3 * (L.rain_top - 0.75e-3)), 0.15,
              1e-12);
  // sphere centres of the bodies (the solver is not built: compute from orientation)
  const Clump c = paired_particle();
  std::vector<Eigen::Vector3d> x;
  for (std::size_t b = 0; b < s.bodies.size(); ++b)
    for (const auto& off : c.offsets)
      x.push_back(s.bodies.position[b] + s.bodies.orientation[b] * off);
  double min_gap = 1;
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_LE(std::hypot(x[i].x(), x[i].y()) + 0.5e-3, 7.5e-3 + 1e-15);
    EXPECT_GE(x[i].z() - 0.5e-3, 0.0);
    EXPECT_LE(x[i].z() + 0.5e-3, L.mould_top);
    for (std::size_t j = i + 1; j < x.size(); ++j)
      if (i / 2 != j / 2) min_gap = std::min(min_gap, (x[i] - x[j]).norm() - 1e-3);
  }
  EXPECT_GE(min_gap, 0.0);
}

TEST(UniaxialRain, TimeStepIsThePapersRuleAndTheWallRuleWarns) {
  UniaxialParams p;
  UniaxialLayout L;
  (void)build_uniaxial_system(p, 1, L);
  const double m = paired_particle().mass;
  EXPECT_DOUBLE_EQ(L.dt.dt, 0.1 * std::sqrt(m / 3500.0));
  EXPECT_LT(L.dt.wall_rule_dt, L.dt.dt);  // the Hertz walls are stiffer at the rain's speed
  ASSERT_EQ(L.dt.warnings.size(), 1u);
  EXPECT_NE(L.dt.warnings[0].find("sqrt(m/k_wall)"), std::string::npos);
  p.dt_factor = 1.5;
  EXPECT_THROW((void)build_uniaxial_system(p, 1, L), std::invalid_argument);
}

namespace {

// The paper's particle's mass in closed form: two spheres of radius r, centres c apart, minus
// the lens counted twice, pi (4r + c)(2r - c)^2 / 12 (the exact union; independent of the kit's
// clump integration).
double paired_mass_closed_form(double d, double c, double rho) {
  const double r = 0.5 * d;
  return rho * (2 * 4.0 / 3.0 * std::numbers::pi * r * r * r -
                std::numbers::pi * (4 * r + c) * (2 * r - c) * (2 * r - c) / 12);
}

bool has_warning(const UniaxialLayout& L, const std::string& what) {
  for (const auto& w : L.dt.warnings)
    if (w.find(what) != std::string::npos) return true;
  return false;
}

}  // namespace

// [choice] dt from the stiffest branch: with kadh > k2 the adhesive branch sets dt, its 0.3
// warning and its refusal (the pair limit sqrt(2 m*/kadh) = sqrt(m/kadh), m* = m/2); with
// kadh <= k2 it is SPEC §5's sqrt(m/k2) as before. Table 1's largest kadh: 100 kN/m at
// k2 = 10 kN/m (Fig. 16's kadh axis).
TEST(UniaxialRain, TimeStepTakesTheStiffestBranchWhereKadhExceedsK2) {
  UniaxialParams p;
  p.law.k2 = 1e4;
  p.law.kadh = 1e5;
  p.law.f0 = 0;
  const double m = paired_mass_closed_form(1e-3, 0.5e-3, 1e4);
  const UniaxialLayout L = uniaxial_layout(p);
  // 1e-12: the closed-form mass and the clump integration agree to round-off
  EXPECT_NEAR(L.body_mass / m, 1.0, 1e-12);
  EXPECT_NEAR(L.dt.dt / (0.1 * std::sqrt(m / 1e5)), 1.0, 1e-12);  // 9.40e-7 s, not 2.97e-6 s
  EXPECT_EQ(L.dt.k_pair, 1e5);
  EXPECT_NEAR(L.dt.pair_scale / std::sqrt(m / 1e4), 1.0, 1e-12);  // still reported in k2 units
  EXPECT_FALSE(has_warning(L, "(> 0.3"));
  // kadh <= k2: SPEC's rule exactly (the same bits as before the stiffest-branch rule)
  p.law.kadh = 1e4;
  EXPECT_EQ(uniaxial_layout(p).dt.dt, p.dt_factor * std::sqrt(L.body_mass / 1e4));
  p.law.kadh = 1e5;
  // the 0.3 warning at 0.3 sqrt(m/kadh) (= 0.095 sqrt(m/k2): the k2 rule never warned here)
  p.dt = 0.31 * std::sqrt(m / 1e5);
  UniaxialLayout W = uniaxial_layout(p);
  EXPECT_TRUE(has_warning(W, "sqrt(m/kadh) (> 0.3; kadh > k2"));
  p.dt = 0.29 * std::sqrt(m / 1e5);
  EXPECT_FALSE(has_warning(uniaxial_layout(p), "(> 0.3"));
  // the refusal at sqrt(m/kadh) (= 0.316 sqrt(m/k2), which the k2 rule ran without a word)
  p.dt = 0.99 * std::sqrt(m / 1e5);
  ASSERT_LT(*p.dt, std::sqrt(2 * m / W.dt.k_wall));  // the walls' limit is not the one tested
  EXPECT_NO_THROW((void)uniaxial_layout(p));
  p.dt = 1.01 * std::sqrt(m / 1e5);
  try {
    (void)uniaxial_layout(p);
    ADD_FAILURE() << "dt = 1.01 sqrt(m/kadh) was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sqrt(m/kadh)"), std::string::npos) << e.what();
  }
  // the same through dt_factor
  p.dt.reset();
  p.dt_factor = 1.01;
  EXPECT_THROW((void)uniaxial_layout(p), std::invalid_argument);
  // chi != 1: kadh is no stiffness, the rule refuses
  p.dt_factor = 0.1;
  p.law.chi = 1.5;
  EXPECT_THROW((void)uniaxial_layout(p), std::invalid_argument);
}

// The layout without a system is the built system's (the case reader and the assembly of a
// run's results read it so; the build adds only the bodies and the walls).
TEST(UniaxialRain, LayoutWithoutRainIsTheBuiltSystems) {
  const UniaxialParams p = small_params();
  UniaxialLayout built;
  const DemSystem s = build_uniaxial_system(p, 5, built);
  const UniaxialLayout L = uniaxial_layout(p);
  EXPECT_EQ(L.spheres, s.spheres.size());
  EXPECT_EQ(L.spheres, built.spheres);
  for (auto [a, b] : {std::pair{L.area, built.area},
                      {L.rain_top, built.rain_top},
                      {L.mould_top, built.mould_top},
                      {L.solid_volume, built.solid_volume},
                      {L.body_mass, built.body_mass},
                      {L.weight, built.weight},
                      {L.dt.dt, built.dt.dt},
                      {L.dt.k_wall, built.dt.k_wall}})
    EXPECT_EQ(a, b);
  EXPECT_EQ(L.dt.warnings, built.dt.warnings);
  EXPECT_EQ(L.bottom, built.bottom);
  EXPECT_EQ(L.mould, built.mould);
  EXPECT_EQ(L.top, built.top);
}

TEST(Uniaxial, BranchFromCheckpointEqualsSeparateRunBitwise) {
  const UniaxialParams p = small_params();
  // separate: fill, load to the lower level, unload and compress in one process
  UniaxialTest sep(p, 3);
  const FillResult f = sep.fill();
  EXPECT_GT(f.Z, 1.0);
  sep.load_to(p.sigma1[0]);
  const BranchResult a = sep.branch();
  EXPECT_GT(a.sigma_u, 0.0);
  EXPECT_GT(a.porosity_c, 0.2);
  EXPECT_LT(a.porosity_c, 0.7);

  // branched: one loading path to the higher level, checkpointed at each crossing
  UniaxialTest path(p, 3);
  path.fill();
  std::stringstream ck0, ck1;
  path.load_to(p.sigma1[0]);
  path.save(ck0);
  path.load_to(p.sigma1[1]);
  path.save(ck1);
  EXPECT_LT(path.loading().H_sigma1, a.H_sigma1);

  UniaxialTest b0(p, 3);
  b0.restore(ck0);
  expect_same(a, b0.branch());
  UniaxialTest b1(p, 3);
  b1.restore(ck1);
  const BranchResult hi = b1.branch();
  EXPECT_EQ(hi.sigma1, p.sigma1[1]);
  EXPECT_LT(hi.porosity_c, a.porosity_c);  // consolidated further
}

// Resuming a killed path (demkit run --resume): restoring the checkpoint of the lower crossing in
// a new UniaxialTest and continuing the path to the higher level gives the uninterrupted path's
// crossing, balance checks and branch bit for bit (before, the restored platen had no loading
// program and the path never reached the higher level; the balance window started empty).
TEST(Uniaxial, PathContinuedFromCheckpointEqualsUninterruptedPathBitwise) {
  const UniaxialParams p = small_params();
  UniaxialTest whole(p, 3);
  whole.fill();
  std::stringstream ck0;
  whole.load_to(p.sigma1[0]);
  whole.save(ck0);
  const std::size_t checks_before = whole.balance_checks().size();
  whole.load_to(p.sigma1[1]);
  const LoadingState a = whole.loading();
  const std::vector<BalanceCheck> checks_a(whole.balance_checks().begin() +
                                               static_cast<long>(checks_before),
                                           whole.balance_checks().end());
  const std::uint64_t steps_a = whole.solver().steps();
  const BranchResult ba = whole.branch();

  UniaxialTest resumed(p, 3);
  resumed.restore(ck0);
  resumed.load_to(p.sigma1[1]);
  const LoadingState b = resumed.loading();
  EXPECT_EQ(resumed.solver().steps(), steps_a);
  using L = LoadingState;
  expect_same_bits(a, b,
                   {&L::H_contact, &L::eta_f, &L::eta_f_alt, &L::sigma_cross, &L::H_sigma1,
                    &L::eps_sigma1, &L::t_sigma1, &L::inertial_max});
  ASSERT_EQ(resumed.balance_checks().size(), checks_a.size());
  for (std::size_t i = 0; i < checks_a.size(); ++i) {
    EXPECT_EQ(resumed.balance_checks()[i].moment, checks_a[i].moment);
    EXPECT_TRUE(same_bits(resumed.balance_checks()[i].residual, checks_a[i].residual));
  }
  expect_same(ba, resumed.branch());
}

// Without adhesion the sample slumps once the mould is gone, so the end of the relaxation is not
// a quasi-static moment: the force balance there is exempt when (and only when) the sample is
// still moving by the fill's own settle rule (KE/PE >= settle_ke_pe). Measured on this sample:
// residual 25.6 % of the load, KE/PE = 0.037 (before the exemption the branch threw RunFailure
// at "relax"). The exemption is recorded; every other moment keeps the tolerance.
TEST(Uniaxial, RelaxBalanceIsExemptOnlyWhileTheSampleMoves) {
  UniaxialParams p = cohesionless_params();
  p.stages.balance_rel_tol = 0.05;
  UniaxialTest t(p, 3);
  fill_and_load(t, p);
  const BranchResult b = t.branch();  // must not throw at "relax"
  int relax = 0;
  for (const BalanceCheck& c : t.balance_checks()) {
    if (c.moment != "relax") {
      EXPECT_TRUE(c.quasi_static) << c.moment;
      continue;
    }
    ++relax;
    EXPECT_FALSE(c.pass) << c.residual;  // the slump's inertia: far outside 5 %
    EXPECT_FALSE(c.quasi_static);
    EXPECT_GE(c.ke_pe, p.stages.settle_ke_pe);
  }
  EXPECT_EQ(relax, 1);
  EXPECT_GE(b.sigma_u, 0.0);

  // A moment that is not exempt still fails the run when the balance misses its tolerance.
  UniaxialParams q = p;
  q.stages.balance_rel_tol = 1e-12;
  UniaxialTest u(q, 3);
  EXPECT_THROW(
      {
        u.fill();
        u.load_to(q.sigma1[0]);
      },
      RunFailure);
}

// A cohesionless sample that slumps in the relaxation ends as "collapsed" when the relaxation ends
// (its top below half the consolidated height), with sigma_u = 0 and no descent of the platen.
// Measured on this sample with the shortcut disabled: the same verdict (collapsed, no contact)
// after 27 811 branch steps, the platen travelling 0.5 H_c = 2.6 mm through the gap; the bound
// below (1.5 x the relaxation's 14 927 steps) fails that run and holds with the shortcut.
TEST(Uniaxial, SlumpedSampleIsCollapsedWithoutDrivingThePlatenThroughTheGap) {
  UniaxialParams p = cohesionless_params();
  p.stages.relax_time = 0.15;
  UniaxialTest t(p, 3);
  fill_and_load(t, p);
  const std::uint64_t before = t.solver().steps();
  const BranchResult b = t.branch();
  EXPECT_EQ(b.stop_reason, "collapsed");
  EXPECT_EQ(b.sigma_u, 0.0);
  EXPECT_FALSE(b.peak_reached);
  EXPECT_TRUE(std::isnan(b.strain_at_peak));
  const double relax_steps = p.stages.relax_time / t.layout().dt.dt;
  // unloading + relaxation, nothing after it
  EXPECT_LT(static_cast<double>(t.solver().steps() - before), relax_steps + 0.5 * relax_steps);
}

// Each step is written once (issue 22: unloading.csv repeated the stage's last step, rows 0 s
// apart). With a row at every step (sample_interval below dt) every stage end falls on the row
// grid, where the stage-end row used to be written a second time; the rows' steps must rise
// strictly, and the unloading's last row is the state at its end (H = H_c).
TEST(Uniaxial, EveryStepIsWrittenOnce) {
  UniaxialParams p = small_params();
  p.stages.sample_interval = 1e-9;  // < dt: one row per step
  std::vector<CurveRow> rows;
  Hooks h;
  h.row = [&rows](const CurveRow& r) { rows.push_back(r); };
  UniaxialTest t(p, 3, h);
  fill_and_load(t, p);
  rows.clear();
  const BranchResult b = t.branch();
  ASSERT_GT(rows.size(), 2u);
  std::size_t unloading = 0, relax = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (i > 0) {
      EXPECT_LT(rows[i - 1].step, rows[i].step) << "row " << i;
    }
    if (rows[i].stage == Stage::unloading) unloading = i;
    if (rows[i].stage == Stage::relax) relax = i;
  }
  EXPECT_EQ(rows[unloading].H, b.H_c);
  EXPECT_EQ(rows[relax].step - rows[unloading].step,
            static_cast<std::uint64_t>(std::llround(p.stages.relax_time / t.layout().dt.dt)));
}

// The fill is settled when the force balance holds too (stages.fill_balance_wait). Truth from the
// same sample filled three ways: (a) a tolerance the balance meets at the first settled check ends
// the fill at that check, bit for bit the fill of the rule without the wait; (b) a tolerance half
// the residual measured there makes the fill go on, and it ends later with the residual within
// it, or fails the run after waiting at most fill_balance_wait; (c) no wait: the old rule (the run
// fails at once).
TEST(Uniaxial, FillWaitsForTheForceBalance) {
  UniaxialParams p = small_params();
  UniaxialTest a(p, 5);  // balance_rel_tol 1e9: the balance holds at every check
  const FillResult fa = a.fill();
  ASSERT_EQ(a.balance_checks().size(), 1u);
  const double r0 = std::abs(a.balance_checks()[0].residual);
  ASSERT_GT(r0, 0.0);

  UniaxialParams q = p;
  q.stages.balance_rel_tol = r0 * 1.01;
  UniaxialTest same(q, 5);
  const FillResult fs = same.fill();
  EXPECT_EQ(fs.steps, fa.steps);
  EXPECT_TRUE(same_bits(same.balance_checks()[0].residual, a.balance_checks()[0].residual));

  q.stages.balance_rel_tol = r0 * 0.5;
  q.stages.fill_balance_wait = 0.05;
  UniaxialTest later(q, 5);
  try {
    const FillResult fl = later.fill();
    EXPECT_GT(fl.steps, fa.steps);
    EXPECT_LE(fl.time, fa.time + q.stages.fill_balance_wait + 1e-12);
    EXPECT_TRUE(later.balance_checks()[0].pass);
    EXPECT_LE(std::abs(later.balance_checks()[0].residual), r0 * 0.5);
  } catch (const RunFailure&) {
    // the wait ran out: at least fill_balance_wait past the first settled check
    EXPECT_GE(later.solver().time(), fa.time + q.stages.fill_balance_wait - 1e-3);
  }

  q.stages.fill_balance_wait = 0;
  UniaxialTest at_once(q, 5);
  EXPECT_THROW(at_once.fill(), RunFailure);
  EXPECT_EQ(at_once.solver().steps(), fa.steps);
}
