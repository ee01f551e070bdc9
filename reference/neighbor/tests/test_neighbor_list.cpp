// Tests of the cell-grid half Verlet list and the sorted-key history merge.
#include "reference/neighbor/history.hpp"
#include "reference/neighbor/neighbor_list.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <vector>

namespace demkit::ref {
namespace {

struct Spheres {
  std::vector<Eigen::Vector3d> x;
  std::vector<double> r;
  std::vector<std::uint32_t> body;
};

std::vector<std::uint64_t> brute_force(const Spheres& s, double skin) {
  std::vector<std::uint64_t> keys;
  const std::size_t n = s.x.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (s.body[i] == s.body[j]) continue;
      const Eigen::Vector3d d = s.x[j] - s.x[i];
      const double cut = (s.r[i] + s.r[j]) + skin;
      if (d.x() * d.x() + d.y() * d.y() + d.z() * d.z() < cut * cut)
        keys.push_back(pair_key(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)));
    }
  return keys;  // ascending by construction
}

void check_list(const NeighborList& nl, const Spheres& s, double skin, const char* what) {
  const std::vector<std::uint64_t> bf = brute_force(s, skin);
  const std::vector<std::uint64_t> got(nl.keys().begin(), nl.keys().end());
  ASSERT_EQ(got.size(), bf.size()) << what;
  EXPECT_TRUE(got == bf) << what;
  for (std::size_t k = 0; k < nl.size(); ++k) {
    ASSERT_LT(nl.first()[k], nl.second()[k]);
    ASSERT_EQ(pair_key(nl.first()[k], nl.second()[k]), nl.keys()[k]);
    ASSERT_NE(s.body[nl.first()[k]], s.body[nl.second()[k]]);
  }
}

// Random polydisperse spheres (radii in [rmin, rmax]) in a box of edge L; each sphere its own body.
Spheres random_spheres(std::mt19937_64& g, std::size_t n, double L, double rmin, double rmax) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  Spheres s;
  for (std::size_t i = 0; i < n; ++i) {
    s.x.emplace_back(L * U(g), L * U(g), L * U(g));
    s.r.push_back(rmin + (rmax - rmin) * U(g));
    s.body.push_back(static_cast<std::uint32_t>(i));
  }
  return s;
}

// Clumps: each body has `per` overlapping spheres (paired particles for per = 2), randomly
// oriented, in a tall box (a mould-like column, bounded, not periodic).
Spheres random_clumps(std::mt19937_64& g, std::size_t bodies, int per, double d) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  Spheres s;
  for (std::size_t b = 0; b < bodies; ++b) {
    const Eigen::Vector3d c(15 * d * U(g), 15 * d * U(g), 40 * d * U(g));
    for (int k = 0; k < per; ++k) {
      Eigen::Vector3d dir(U(g) - 0.5, U(g) - 0.5, U(g) - 0.5);
      dir.normalize();
      s.x.push_back(c + (k == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(0.5 * d * dir)));
      s.r.push_back(0.5 * d * (0.8 + 0.2 * U(g)));
      s.body.push_back(static_cast<std::uint32_t>(b));
    }
  }
  return s;
}

TEST(NeighborList, MatchesBruteForcePolydisperse) {
  std::mt19937_64 g(1);
  for (double rmax : {0.5, 1.0, 2.0}) {
    const Spheres s = random_spheres(g, 3000, 20.0, 0.3, rmax);
    for (double skin : {0.0, 0.05, 0.3}) {
      NeighborList nl(skin);
      nl.build(s.x, s.r, s.body);
      check_list(nl, s, skin, "polydisperse");
      EXPECT_GT(nl.size(), 0u);
    }
  }
}

TEST(NeighborList, MatchesBruteForceClumps) {
  std::mt19937_64 g(2);
  for (int per : {2, 3, 4}) {
    const Spheres s = random_clumps(g, 1000, per, 1e-3);
    NeighborList nl(0.1e-3);
    nl.build(s.x, s.r, s.body);
    check_list(nl, s, 0.1e-3, "clumps");
  }
}

TEST(NeighborList, ExtremeCases) {
  std::mt19937_64 g(3);
  // Empty, single sphere, two spheres of one body.
  NeighborList nl(0.1);
  Spheres s;
  nl.build(s.x, s.r, s.body);
  EXPECT_EQ(nl.size(), 0u);
  s.x = {Eigen::Vector3d(0, 0, 0)};
  s.r = {1.0};
  s.body = {0};
  nl.build(s.x, s.r, s.body);
  EXPECT_EQ(nl.size(), 0u);
  s.x.push_back(Eigen::Vector3d(0.5, 0, 0));
  s.r.push_back(1.0);
  s.body.push_back(0);
  nl.build(s.x, s.r, s.body);
  EXPECT_EQ(nl.size(), 0u);
  // All spheres at one point (degenerate bounding box).
  Spheres same;
  for (std::uint32_t i = 0; i < 50; ++i) {
    same.x.emplace_back(1, 2, 3);
    same.r.push_back(0.5);
    same.body.push_back(i / 2);
  }
  nl.build(same.x, same.r, same.body);
  check_list(nl, same, 0.1, "coincident");
  EXPECT_EQ(nl.size(), 50u * 49u / 2u - 25u);
  // One huge sphere among many small ones (cells sized by the largest).
  Spheres big = random_spheres(g, 2000, 10.0, 0.05, 0.1);
  big.x.emplace_back(5, 5, 5);
  big.r.push_back(3.0);
  big.body.push_back(99999);
  nl.build(big.x, big.r, big.body);
  check_list(nl, big, 0.1, "huge sphere");
  // Widely scattered spheres: the grid must not explode (cells capped at ~2N).
  Spheres far = random_spheres(g, 500, 1e6, 0.5, 1.0);
  for (std::size_t i = 0; i < 100; ++i) {  // plus a few near pairs
    far.x.push_back(far.x[i] + Eigen::Vector3d(1.0, 0.2, 0));
    far.r.push_back(0.5);
    far.body.push_back(static_cast<std::uint32_t>(far.body.size()));
  }
  nl.build(far.x, far.r, far.body);
  check_list(nl, far, 0.1, "scattered");
  const auto gd = nl.grid();
  EXPECT_LE(static_cast<double>(gd[0]) * gd[1] * gd[2], 2.0 * 600 * 1.2);
  // Flat layer (one cell thick in z).
  Spheres flat = random_spheres(g, 2000, 30.0, 0.3, 0.6);
  for (auto& x : flat.x)
    x.z() = 0.0;
  nl.build(flat.x, flat.r, flat.body);
  check_list(nl, flat, 0.1, "flat");
  // Invalid input.
  EXPECT_THROW(NeighborList(-1.0), std::invalid_argument);
  Spheres bad = flat;
  bad.x[7].y() = std::nan("");
  EXPECT_THROW(nl.build(bad.x, bad.r, bad.body), std::invalid_argument);
  bad.r[3] = 0.0;
  bad.x[7].y() = 0.0;
  EXPECT_THROW(nl.build(bad.x, bad.r, bad.body), std::invalid_argument);
  s.r.pop_back();
  EXPECT_THROW(nl.build(s.x, s.r, s.body), std::invalid_argument);
}

TEST(NeighborList, RebuildTrigger) {
  std::mt19937_64 g(4);
  Spheres s = random_spheres(g, 500, 10.0, 0.3, 0.5);
  const double skin = 0.2;
  NeighborList nl(skin);
  EXPECT_TRUE(nl.needs_rebuild(s.x));  // never built
  EXPECT_TRUE(nl.update(s.x, s.r, s.body));
  EXPECT_FALSE(nl.needs_rebuild(s.x));
  EXPECT_FALSE(nl.update(s.x, s.r, s.body));
  EXPECT_EQ(nl.build_count(), 1u);
  const std::vector<std::uint64_t> keys0(nl.keys().begin(), nl.keys().end());
  // One sphere moved by just under / just over half the skin.
  std::vector<Eigen::Vector3d> x = s.x;
  x[17] += Eigen::Vector3d(0.6, 0.8, 0.0) * (0.499 * skin);
  EXPECT_FALSE(nl.needs_rebuild(x));
  x[17] = s.x[17] + Eigen::Vector3d(0.6, 0.8, 0.0) * (0.501 * skin);
  EXPECT_TRUE(nl.needs_rebuild(x));
  EXPECT_TRUE(nl.update(x, s.r, s.body));
  EXPECT_EQ(nl.build_count(), 2u);
  EXPECT_TRUE(
      std::equal(keys0.begin(), keys0.end(), nl.previous_keys().begin(), nl.previous_keys().end()));
  // Sphere count change forces a rebuild.
  x.pop_back();
  EXPECT_TRUE(nl.needs_rebuild(x));
}

// Property: while needs_rebuild() is false, every pair in contact is in the list. Spheres
// random-walk (steps of 2 % of the skin, two spheres at a time approaching each other at full
// speed, the worst case); the list is updated only when the trigger fires.
TEST(NeighborList, ListStaysValidBetweenRebuilds) {
  std::mt19937_64 g(5);
  std::normal_distribution<double> N(0.0, 1.0);
  Spheres s = random_spheres(g, 800, 9.0, 0.3, 0.5);
  const double skin = 0.1;
  NeighborList nl(skin);
  nl.build(s.x, s.r, s.body);
  std::size_t checks = 0;
  for (int step = 0; step < 400; ++step) {
    for (auto& x : s.x)
      x += 0.02 * skin / std::sqrt(3.0) * Eigen::Vector3d(N(g), N(g), N(g));
    nl.update(s.x, s.r, s.body);
    // Every current contact must be listed.
    for (std::uint64_t k : brute_force(s, 0.0)) {
      ASSERT_TRUE(std::binary_search(nl.keys().begin(), nl.keys().end(), k))
          << "step " << step << " missing pair " << key_first(k) << "," << key_second(k);
      ++checks;
    }
  }
  EXPECT_GT(nl.build_count(), 3u);
  EXPECT_LT(nl.build_count(), 200u);
  EXPECT_GT(checks, 1000u);
}

TEST(History, MatchSortedKeysAgainstMap) {
  std::mt19937_64 g(6);
  std::uniform_int_distribution<std::uint32_t> id(0, 300);
  for (int trial = 0; trial < 20; ++trial) {
    auto random_keys = [&](std::size_t n) {
      std::vector<std::uint64_t> k;
      while (k.size() < n) {
        const std::uint32_t a = id(g), b = id(g);
        if (a != b) k.push_back(pair_key(a, b));
        std::sort(k.begin(), k.end());
        k.erase(std::unique(k.begin(), k.end()), k.end());
      }
      return k;
    };
    const std::vector<std::uint64_t> old_keys = random_keys(trial == 0 ? 0 : 200);
    std::vector<std::uint64_t> new_keys = random_keys(150);
    // Make sure a good share is common.
    for (std::size_t k = 0; k < old_keys.size(); k += 3)
      new_keys.push_back(old_keys[k]);
    std::sort(new_keys.begin(), new_keys.end());
    new_keys.erase(std::unique(new_keys.begin(), new_keys.end()), new_keys.end());

    std::map<std::uint64_t, double> ref;
    std::vector<double> hist(old_keys.size());
    std::vector<Eigen::Vector3d> spring(old_keys.size());
    for (std::size_t k = 0; k < old_keys.size(); ++k) {
      hist[k] = static_cast<double>(k) + 0.5;
      spring[k] = Eigen::Vector3d(1.0 * k, 2.0 * k, 3.0 * k);
      ref[old_keys[k]] = hist[k];
    }
    HistoryMap map;
    const std::size_t carried = map.match(old_keys, new_keys);
    std::vector<double> scratch;
    std::vector<Eigen::Vector3d> scratch3;
    map.apply(hist, scratch, -1.0);
    map.apply(spring, scratch3, Eigen::Vector3d::Zero().eval());
    ASSERT_EQ(hist.size(), new_keys.size());
    std::size_t common = 0;
    for (std::size_t k = 0; k < new_keys.size(); ++k) {
      const auto it = ref.find(new_keys[k]);
      if (it == ref.end()) {
        EXPECT_EQ(hist[k], -1.0);
        EXPECT_EQ(spring[k], Eigen::Vector3d::Zero());
      } else {
        ++common;
        EXPECT_EQ(hist[k], it->second);
        EXPECT_EQ(spring[k].x(), it->second - 0.5);
      }
    }
    EXPECT_EQ(carried, common);
    EXPECT_EQ(map.carried(), common);
  }
}

TEST(History, CarriedAcrossRealRebuilds) {
  // History tagged with its own key survives rebuilds exactly; new pairs start fresh.
  std::mt19937_64 g(7);
  std::normal_distribution<double> N(0.0, 1.0);
  Spheres s = random_clumps(g, 600, 2, 1.0);
  NeighborList nl(0.1);
  nl.build(s.x, s.r, s.body);
  std::vector<double> tag(nl.keys().begin(), nl.keys().end()), scratch;  // tag = key value
  HistoryMap map;
  int rebuilds = 0;
  std::size_t carried = 0;
  for (int step = 0; step < 300; ++step) {
    for (std::size_t b = 0; b < s.x.size(); b += 2) {
      const Eigen::Vector3d d = 0.01 * Eigen::Vector3d(N(g), N(g), N(g));
      s.x[b] += d;
      s.x[b + 1] += d;  // bodies move rigidly
    }
    if (nl.update(s.x, s.r, s.body)) {
      ++rebuilds;
      carried += map.match(nl.previous_keys(), nl.keys());
      map.apply(tag, scratch, -1.0);
      for (std::size_t k = 0; k < nl.size(); ++k) {
        if (tag[k] < 0.0) tag[k] = static_cast<double>(nl.keys()[k]);  // a new pair's history
        ASSERT_EQ(tag[k], static_cast<double>(nl.keys()[k]));
      }
    }
  }
  EXPECT_GT(rebuilds, 3);
  EXPECT_GT(carried, 0u);
}

}  // namespace
}  // namespace demkit::ref
