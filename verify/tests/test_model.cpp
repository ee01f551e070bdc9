// verify's LawModel: without faults it is the oracle's path (bit for bit) plus the dashpot and
// the clamp; every fault variant of the catalogue reproduces the number the faulty formula
// gives, computed by hand here from the fault's description.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <set>
#include <string>

#include "demkit/oracles/path.hpp"
#include "verify/faults.hpp"
#include "verify/model.hpp"
#include "verify/tests/test_support.hpp"

using namespace demkit;
using namespace demkit::verify;
using namespace demkit::verify::test;

namespace {

// The paper's ESKAL-like set with adhesion: k1 = 1 kN/m, k2 = 3.5 kN/m, f0 = -3 mN, kadh = 500 N/m.
oracles::Law law1(double e = 1.0) {
  return eskal_adhesive(e);
}

// The LIGGGHTS peer's n = 1.5 set: k scaled at 10 um, kadh = 0, f0 = 0.
oracles::Law law15() {
  oracles::Law l = law1();
  l.n = 1.5;
  l.k1 = 1000 * std::pow(1e-5, -0.5);
  l.k2 = 3.5 * l.k1;
  l.kadh = 0;
  l.f0 = 0;
  return l;
}

double zeta(double e) {
  const double le = std::log(e);
  return -le / std::sqrt(le * le + std::numbers::pi * std::numbers::pi);
}

// Runs the model along (delta) with delta_dot = 0 and returns the last step.
StepResult run(const oracles::Law& l, FaultSet f, std::initializer_list<double> deltas) {
  LawModel m(l, f);
  StepResult r;
  for (double d : deltas)
    r = m.step(d, 0.0);
  return r;
}

constexpr double um = 1e-6;

}  // namespace

TEST(VerifyFaults, CatalogueIsConsistent) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < fault_count; ++i) {
    const auto& f = fault_catalogue()[i];
    EXPECT_EQ(static_cast<std::size_t>(f.id), i) << f.name;
    EXPECT_TRUE(names.insert(f.name).second) << "duplicate " << f.name;
    ASSERT_TRUE(fault_by_name(f.name).has_value());
    EXPECT_EQ(*fault_by_name(f.name), f.id);
    EXPECT_GT(std::string(f.cause).size(), 20u);
  }
  EXPECT_GE(fault_count, 10u);
  EXPECT_EQ(fault_set_name(0), "none");
  EXPECT_EQ(fault_set_name(bit(Fault::damping_sign) | bit(Fault::f0_sign)), "damping-sign+f0-sign");
  EXPECT_FALSE(fault_by_name("no-such-fault").has_value());
}

TEST(VerifyModel, CorrectLawIsTheOraclePathPlusDashpot) {
  const auto l = law1(0.4);
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> u(-2 * um, 30 * um);
  std::vector<double> d(500);
  for (auto& x : d)
    x = u(g);
  const auto o = oracles::path_oracle(l, d);
  LawModel m(l);
  const double beta = 2 * zeta(0.4) * std::sqrt(l.mass_star * l.k1);  // eq. 7 in closed form
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double dd = 0.01 * static_cast<double>(i % 7) - 0.03;
    const auto r = m.step(d[i], dd);
    EXPECT_EQ(r.f_hys, o[i].f_hys) << i;
    EXPECT_EQ(r.branch, o[i].branch) << i;
    EXPECT_EQ(r.delta_p, o[i].delta_p) << i;
    EXPECT_NEAR(r.f_nd, d[i] > 0 ? beta * dd : 0.0, 1e-15) << i;
    EXPECT_EQ(r.f_n, r.f_hys + r.f_nd) << i;  // no clamp without limit_force
  }
}

TEST(VerifyModel, LimitForceClampsOnlyWithoutAdhesion) {
  auto l = law1(0.4);
  l.f0 = 0;
  l.kadh = 0;
  l.limit_force = true;
  LawModel m(l);
  m.step(20 * um, 0.0);
  const auto r =
      m.step(19 * um, -1.0);  // unloading fast: f_hys = 3500 * (19 - 14.2857) um > 0, big tension
  EXPECT_LT(r.f_hys + r.f_nd, 0.0);
  EXPECT_EQ(r.f_n, 0.0);
  l.kadh = 500;  // with adhesion the clamp is off (SPEC §1)
  LawModel m2(l);
  m2.step(20 * um, 0.0);
  EXPECT_LT(m2.step(19 * um, -1.0).f_n, 0.0);
}

TEST(VerifyModel, AdhesiveBranchFaults) {
  const auto l = law1();
  // correct: 20 um (virgin) -> 5 um (adhesive, new k2 line through it) -> 6 um:
  // delta_p = 5 (1 + 500/3500) um, f = f0 + 3500 (6 - 5.714286) um = -2.000 mN (FINDINGS A1)
  EXPECT_NEAR(run(l, 0, {20 * um, 5 * um, 6 * um}).f_hys,
              -0.003 + 3500 * (6 - 5 * 4000.0 / 3500) * um, 1e-15);
  // adhesive-no-update: the old line delta_p = (1 - k1/k2) 20 um stays, 6 um is still adhesive
  const auto r = run(l, bit(Fault::adhesive_no_update), {20 * um, 5 * um, 6 * um});
  EXPECT_EQ(r.branch, oracles::Branch::adhesive);
  EXPECT_NEAR(r.f_hys, -0.003 - 500 * 6 * um, 1e-15);
  // adhesive-update-linear (LIGGGHTS D1): n = 1.5, kadh = 0: delta_p / delta on the plateau is
  // lambda_p^(1/n) k2/(k2 - k1) = 0.7991 * 1.4 = 1.1187 (FINDINGS D1), SPEC: 1
  const auto a = law15();
  const double ratio = std::pow(1 - a.k1 / a.k2, 1 / 1.5) * a.k2 / (a.k2 - a.k1);
  EXPECT_NEAR(ratio, 1.1187, 1e-4);
  EXPECT_NEAR(run(a, bit(Fault::adhesive_update_linear), {20 * um, 5 * um}).delta_p / (5 * um),
              ratio, 1e-12);
  EXPECT_NEAR(run(a, 0, {20 * um, 5 * um}).delta_p / (5 * um), 1.0, 1e-12);
  // for n = chi = 1 the LIGGGHTS formula is SPEC's: no difference
  EXPECT_NEAR(run(l, bit(Fault::adhesive_update_linear), {20 * um, 5 * um, 6 * um}).f_hys,
              run(l, 0, {20 * um, 5 * um, 6 * um}).f_hys, 1e-17);
}

TEST(VerifyModel, HistoryFaults) {
  const auto a = law15();
  // virgin-update-linear: delta_p = (1 - k1/k2) delta instead of (1 - k1/k2)^(1/n) delta
  EXPECT_NEAR(run(a, bit(Fault::virgin_update_linear), {20 * um}).delta_p, (2.5 / 3.5) * 20 * um,
              1e-18);
  EXPECT_NEAR(run(a, 0, {20 * um}).delta_p, std::pow(2.5 / 3.5, 1 / 1.5) * 20 * um, 1e-18);
  // no-history-reset: 20 um, separation, 10 um is adhesive on the old line instead of virgin
  const auto l = law1();
  EXPECT_NEAR(run(l, 0, {20 * um, -1 * um, 10 * um}).f_hys, -0.003 + 1000 * 10 * um, 1e-15);
  const auto r = run(l, bit(Fault::no_history_reset), {20 * um, -1 * um, 10 * um});
  EXPECT_EQ(r.branch, oracles::Branch::adhesive);
  EXPECT_NEAR(r.f_hys, -0.003 - 500 * 10 * um, 1e-15);
  // unload-on-k1: 20 -> 16 um follows k1 (f0 + 16 mN) instead of k2 (f0 + 6 mN)
  EXPECT_NEAR(run(l, 0, {20 * um, 16 * um}).f_hys, -0.003 + 3500 * (16 - 20 * 2.5 / 3.5) * um,
              1e-15);
  EXPECT_NEAR(run(l, bit(Fault::unload_on_k1), {20 * um, 16 * um}).f_hys, -0.003 + 0.016, 1e-15);
}

TEST(VerifyModel, DashpotFaults) {
  const auto l = law1(0.4);
  const double beta = 2 * zeta(0.4) * std::sqrt(l.mass_star * l.k1), v = 0.02;
  auto fnd = [&](FaultSet f) {
    LawModel m(l, f);
    return m.step(10 * um, v).f_nd;
  };
  EXPECT_NEAR(fnd(0), beta * v, 1e-16);
  EXPECT_NEAR(fnd(bit(Fault::damping_sign)), -beta * v, 1e-16);
  EXPECT_EQ(fnd(bit(Fault::damping_missing)), 0.0);
  EXPECT_NEAR(fnd(bit(Fault::damping_k2)), beta * std::sqrt(3.5) * v, 1e-16);
  EXPECT_NEAR(fnd(bit(Fault::damping_body_mass)), beta * std::sqrt(2.0) * v, 1e-16);
}

TEST(VerifyModel, ParameterFaults) {
  const auto l = law1();
  const std::initializer_list<double> adh = {20 * um, 5 * um};  // ends on the adhesive branch
  EXPECT_NEAR(run(l, 0, adh).f_hys, -0.003 - 500 * 5 * um, 1e-15);
  EXPECT_NEAR(run(l, bit(Fault::f0_sign), adh).f_hys, +0.003 - 500 * 5 * um, 1e-15);
  EXPECT_NEAR(run(l, bit(Fault::f0_missing), adh).f_hys, -500 * 5 * um, 1e-15);
  // kadh-missing: the unloading line ends on the plateau f0
  EXPECT_NEAR(run(l, bit(Fault::kadh_missing), adh).f_hys, -0.003, 1e-15);
  // kadh-as-ratio: kadh = 1000 * 500 N/m: the k2 line (delta_p = 14.29 um) no longer reaches
  // the (500x steeper) adhesive branch at 5 um: f = f0 + k2 (delta - delta_p)
  const double dp20 = 20 * um * 2.5 / 3.5;
  const auto kr = run(l, bit(Fault::kadh_as_ratio), adh);
  EXPECT_EQ(kr.branch, oracles::Branch::unload);
  EXPECT_NEAR(kr.f_hys, -0.003 + 3500 * (5 * um - dp20), 1e-15);
  EXPECT_NEAR(run(l, bit(Fault::kadh_as_ratio), {20 * um, 0.01 * um}).f_hys,
              -0.003 - 5e5 * 0.01 * um, 1e-15);
  // k2-as-ratio: k2 = 3.5e6 N/m: 20 -> 19.99 um unloads on the very stiff line
  const double dp = (1 - 1000 / 3.5e6) * 20 * um;
  EXPECT_NEAR(run(l, bit(Fault::k2_as_ratio), {20 * um, 19.999 * um}).f_hys,
              -0.003 + 3.5e6 * (19.999 * um - dp), 1e-12);
  // chi-ignored: n = 1, chi = 1.5: the adhesive branch uses delta^1 instead of delta^1.5
  auto c = l;
  c.chi = 1.5;
  c.kadh = 500 * std::pow(1e-5, -0.5);
  EXPECT_EQ(run(c, 0, adh).branch, oracles::Branch::adhesive);
  EXPECT_NEAR(run(c, 0, adh).f_hys, -0.003 - c.kadh * std::pow(5 * um, 1.5), 1e-15);
  // kadh delta = 0.79 N > |k2 (delta - delta_p)| = 0.0325 N: the branch is not reached
  EXPECT_NEAR(run(c, bit(Fault::chi_ignored), adh).f_hys, -0.003 + 3500 * (5 * um - dp20), 1e-15);
  EXPECT_NEAR(run(c, bit(Fault::chi_ignored), {20 * um, 0.01 * um}).f_hys,
              -0.003 - c.kadh * 0.01 * um, 1e-15);
  // exponent-ignored: n = 1.5 law evaluated as linear
  EXPECT_NEAR(run(law15(), bit(Fault::exponent_ignored), {20 * um}).f_hys, law15().k1 * 20 * um,
              1e-15);
}

TEST(VerifyModel, ClampFaults) {
  auto l = law1(0.4);
  l.f0 = 0;
  l.limit_force = true;  // kadh = 500: SPEC applies no clamp
  EXPECT_NEAR(run(l, 0, {20 * um, 5 * um}).f_n, -500 * 5 * um, 1e-15);
  EXPECT_EQ(run(l, bit(Fault::limit_force_ignores_kadh), {20 * um, 5 * um}).f_n, 0.0);  // D3
  EXPECT_EQ(run(law1(), bit(Fault::force_clamped_nonnegative), {20 * um, 5 * um}).f_n, 0.0);
  // viscous tension while unloading, f0 = kadh = 0
  auto t = law1(0.4);
  t.f0 = t.kadh = 0;
  auto tension = [&](const oracles::Law& law, FaultSet f) {
    LawModel m(law, f);
    m.step(20 * um, 0.0);
    return m.step(19 * um, -1.0).f_n;
  };
  const double beta = 2 * zeta(0.4) * std::sqrt(t.mass_star * t.k1);
  const double expected = 3500 * (19 - 20 * 2.5 / 3.5) * um - beta;
  ASSERT_LT(expected, 0);
  EXPECT_NEAR(tension(t, 0), expected, 1e-15);
  EXPECT_EQ(tension(t, bit(Fault::limit_force_default_on)), 0.0);  // D4
  t.limit_force = true;
  EXPECT_EQ(tension(t, 0), 0.0);
  EXPECT_NEAR(tension(t, bit(Fault::limit_force_missing)), expected, 1e-15);
}
