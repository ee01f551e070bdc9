// Faults in the middle of a run (issue 10 item 6), at the solver's checkpoint API: a run stopped at
// an arbitrary step and continued from its checkpoint in a fresh process state gives the
// uninterrupted result bitwise; a truncated, foreign or non-demkit checkpoint is refused with a
// message that says which.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include "reference/scene/scene.hpp"
#include "reference/scene/scene_run.hpp"

using namespace demkit::ref;
using namespace demkit::ref::scene;
using nlohmann::json;
using V3 = Eigen::Vector3d;

namespace {

// 30 paired particles with friction and rolling friction rain onto a floor, pressed by a platen
// that moves down and back up (wall program state, contact and wall history all in play).
json busy_scene(int count = 30, double density = 1e4) {
  const json law = {{"k1", 1000}, {"k2", 3500}, {"f0", -0.001}, {"kadh", 0},
                    {"e", 0.4},   {"mu", 0.5},  {"mu_r", 0.001}};
  const json hm = {{"G", 1e7},        {"nu", 0.3},      {"G_wall", 1e10},
                   {"nu_wall", 0.25}, {"mu_wall", 0.1}, {"e", 0.4}};
  return {
      {"dt_factor", 0.1},
      {"duration", 0.03},
      {"gravity", {0, 0, -9.81}},
      {"seed", 5},
      {"materials", {{"default", law}}},
      {"templates",
       {{"pair", {{"paired_particle", {{"diameter", 1e-3}, {"centre_distance", 5e-4}}}}}}},
      {"bodies",
       {{{"generate",
          {{"count", count},
           {"clump", "pair"},
           {"density", density},
           {"region", {{"box", {{"min", {-3e-3, -3e-3, 0}}, {"max", {3e-3, 3e-3, 6e-3}}}}}}}}}}},
      {"walls",
       {{{"name", "floor"},
         {"plane", {{"point", {0, 0, 0}}, {"normal", {0, 0, 1}}}},
         {"law", {{"hertz_mindlin", hm}}}},
        {{"name", "top"},
         {"disk", {{"centre", {0, 0, 7e-3}}, {"normal", {0, 0, -1}}, {"radius", 5e-3}}},
         {"law", {{"hertz_mindlin", hm}}},
         {"program",
          {{{"hold", 0.01}},
           {{"move", {0, 0, -0.2}}, {"until", {{"time", 0.01}}}},
           {{"move", {0, 0, 0.2}}, {"until", {{"time", 0.005}}}}}}}}}};
}

Scene load(const json& j) {
  return load_scene(j, "ckpt.json: scene");
}

void expect_same(const SceneRun& a, const SceneRun& b) {
  const auto &A = a.system().bodies, &B = b.system().bodies;
  ASSERT_EQ(A.size(), B.size());
  for (std::size_t i = 0; i < A.size(); ++i) {
    ASSERT_EQ(A.position[i], B.position[i]) << "body " << i;
    ASSERT_EQ(A.velocity[i], B.velocity[i]) << "body " << i;
    ASSERT_EQ(A.omega[i], B.omega[i]) << "body " << i;
    ASSERT_EQ(A.orientation[i].coeffs(), B.orientation[i].coeffs()) << "body " << i;
  }
  EXPECT_EQ(a.solver().time(), b.solver().time());
}

// The message of loading `bytes` into `into` ("" when it loads).
std::string refusal_by(SceneRun& into, const std::string& bytes) {
  std::istringstream in(bytes);
  try {
    into.solver().load_checkpoint(in);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

std::string refusal(const std::string& bytes, const json& scene) {
  SceneRun r(load(scene));
  return refusal_by(r, bytes);
}

// The checkpoint of `r` after `steps` more steps.
std::string checkpoint_after(SceneRun& r, int steps) {
  for (int i = 0; i < steps; ++i)
    r.step();
  std::stringstream ck;
  r.solver().save_checkpoint(ck);
  return ck.str();
}

}  // namespace

TEST(HardCheckpoint, StopAnywhereAndContinueIsBitwise) {
  SceneRun whole(load(busy_scene()));
  whole.run();
  const std::uint64_t n = whole.total_steps();
  for (std::uint64_t k :
       {n / 7, n / 2, n - 3}) {  // during the fall, the press, just before the end
    SceneRun first(load(busy_scene()));
    while (first.solver().steps() < k)
      first.step();
    std::stringstream ck;
    first.solver().save_checkpoint(ck);
    SceneRun second(load(busy_scene()));  // a fresh start, as after a killed process
    second.solver().load_checkpoint(ck);
    ASSERT_EQ(second.solver().steps(), k);
    second.run();
    expect_same(whole, second);
  }
}

bool starts(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

TEST(HardCheckpoint, TruncatedForeignOrGarbageIsRefused) {
  SceneRun r(load(busy_scene()));
  const std::string full = checkpoint_after(r, 200);
  ASSERT_EQ(refusal(full, busy_scene()), "");
  for (double f : {0.0, 0.001, 0.2, 0.5, 0.9, 0.999}) {
    const std::string cut =
        full.substr(0, static_cast<std::size_t>(f * static_cast<double>(full.size())));
    const std::string e = refusal(cut, busy_scene());
    EXPECT_TRUE(starts(e, "checkpoint: truncated") || e == "checkpoint: empty (no header)")
        << f << ": " << e;
  }
  EXPECT_EQ(refusal(full, busy_scene(31)),
            "checkpoint: scene does not match (bodies, spheres or walls differ: the checkpoint "
            "has 30, 60, 2; this scene 31, 62, 2)");
  EXPECT_EQ(refusal(std::string(full.size(), 'x'), busy_scene()),
            "checkpoint: not a demkit checkpoint");
  // A checkpoint saved from a diverged state (the NaN check runs every 64 steps) is refused by
  // name, not passed on to the neighbour list (whose refusal would be an internal error).
  r.solver().system().bodies.velocity[3].y() = std::numeric_limits<double>::quiet_NaN();
  std::stringstream nan_ck;
  r.solver().save_checkpoint(nan_ck);
  EXPECT_EQ(refusal(nan_ck.str(), busy_scene()),
            "checkpoint: non-finite state of body 3 (saved from a run that had diverged)");
}

// A checkpoint of another scene with the same counts (heavier bodies, or another dt) is refused
// by the scene fingerprint; before the fingerprint it loaded and the run went on with the wrong
// masses.
TEST(HardCheckpoint, ForeignSceneWithTheSameCountsIsRefused) {
  SceneRun r(load(busy_scene()));
  const std::string full = checkpoint_after(r, 50);
  json other_dt = busy_scene();
  other_dt["dt_factor"] = 0.05;
  for (const json& other : {busy_scene(30, 2e4), other_dt}) {
    const std::string e = refusal(full, other);
    EXPECT_TRUE(starts(e, "checkpoint: written for another scene (same counts")) << e;
  }
  // The seed only moves the starting positions, which the checkpoint restores: accepted.
  json other_seed = busy_scene();
  other_seed["seed"] = 6;
  EXPECT_EQ(refusal(full, other_seed), "");
}

// A file overwritten in place by a newer checkpoint and killed part-way keeps the old file's
// tail: the header and its length are the new ones, the payload is mixed. The payload checksum
// refuses it wherever the write stopped, as it refuses a single flipped bit; a refused load
// leaves the solver as it was.
TEST(HardCheckpoint, PartlyOverwrittenOrFlippedIsRefused) {
  SceneRun r(load(busy_scene()));
  const std::string a = checkpoint_after(r, 200), b = checkpoint_after(r, 3);
  ASSERT_EQ(a.size(), b.size()) << "the test wants equal lengths (same listed pairs)";
  for (double f : {0.01, 0.3, 0.6, 0.95}) {
    const std::size_t k = static_cast<std::size_t>(f * static_cast<double>(a.size()));
    const std::string mixed = b.substr(0, k) + a.substr(k);
    EXPECT_EQ(refusal(mixed, busy_scene()),
              "checkpoint: corrupt (payload checksum differs: partly overwritten or damaged)")
        << f;
  }
  std::string flipped = a;
  flipped[a.size() / 2] ^= 0x10;
  EXPECT_EQ(refusal(flipped, busy_scene()),
            "checkpoint: corrupt (payload checksum differs: partly overwritten or damaged)");
  // refused: the state is untouched, and the good checkpoint still loads and continues bitwise
  SceneRun fresh(load(busy_scene()));
  std::istringstream bad(flipped);
  EXPECT_THROW(fresh.solver().load_checkpoint(bad), std::runtime_error);
  EXPECT_EQ(fresh.solver().steps(), 0u);
  EXPECT_EQ(fresh.solver().time(), 0.0);
}

namespace {
std::uint64_t fnv1a(const char* p, std::size_t n) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::size_t i = 0; i < n; ++i)
    h = (h ^ static_cast<unsigned char>(p[i])) * 0x100000001b3ull;
  return h;
}
long peak_rss_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}
}  // namespace

// A forged checkpoint: an array count inside the payload set to 2^30 .. 2^40 and the checksum
// recomputed, so the payload parser is reached (a fuzzed checkpoint of this kind made the reader
// allocate about 1.4 GB and take 14 s). Every count is now bounded by the bytes left: refused
// as corrupt, nothing allocated, the solver untouched.
TEST(HardCheckpoint, ForgedArrayCountsAreRefusedWithoutAllocating) {
  SceneRun r(load(busy_scene()));
  const std::string full = checkpoint_after(r, 200);
  constexpr std::size_t kHeader = 7 * sizeof(std::uint64_t);
  // The payload's array counts: every uint64 equal to a count the state has (30 bodies, 60
  // spheres, 2 walls, 120 wall slots, the listed pairs). A match inside an array's data (two
  // uint32 wall segments read as one uint64, say) is edited too: it must load or be refused, not
  // crash.
  const std::size_t pairs = r.solver().listed_pairs();
  SceneRun into(load(busy_scene()));  // a refused load leaves it as it was: one for every edit
  std::size_t counts = 0, edits = 0;
  const long rss_before = peak_rss_kb();
  for (std::size_t at = kHeader; at + 8 <= full.size(); ++at) {
    std::uint64_t n = 0;
    std::memcpy(&n, full.data() + at, sizeof n);
    if (n != 30 && n != 60 && n != 2 && n != 120 && n != pairs) continue;
    bool refused_as_count = true;
    for (std::uint64_t huge : {1ull << 30, (1ull << 32) + 7, 1ull << 40}) {
      std::string bad = full;
      std::memcpy(bad.data() + at, &huge, sizeof huge);
      const std::uint64_t h = fnv1a(bad.data() + kHeader, bad.size() - kHeader);
      std::memcpy(bad.data() + kHeader - sizeof h, &h, sizeof h);
      const std::string e = refusal_by(into, bad);
      ++edits;
      EXPECT_TRUE(e.empty() || starts(e, "checkpoint: ")) << "byte " << at << ": " << e;
      refused_as_count &= starts(e, "checkpoint: corrupt (an array of " + std::to_string(huge));
    }
    counts += refused_as_count;
  }
  // 24 arrays have one of these lengths: 7 per body, 1 per sphere, 5 per pair, 2 per wall slot,
  // 9 per wall.
  EXPECT_GE(counts, 24u) << edits << " edits";
  // An allocation of 2^30 entries (>= 1 GiB, zero-filled by resize) would raise the peak by at
  // least 1 048 576 kB; the bound leaves room for AddressSanitizer's quarantine (+360 MB measured
  // in build-sanitize/, where freed memory is held back).
  EXPECT_LT(peak_rss_kb() - rss_before, 512 * 1024) << "kB";
}
