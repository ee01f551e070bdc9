// Solver::save_checkpoint / load_checkpoint: a header (counts, scene fingerprint, payload length
// and checksum; checkpoint.hpp) and the whole dynamic state as a flat binary payload, so that
// continuing from a checkpoint reproduces an uninterrupted run bitwise. The static scene (laws,
// wall programs) is not stored: restore into a Solver built from the same scene.
#include "reference/solver/checkpoint.hpp"

#include <algorithm>
#include <istream>
#include <ostream>
#include <sstream>
#include <string_view>
#include <type_traits>

#include "reference/solver/solver.hpp"

namespace demkit::ref {

namespace {
using V3 = Eigen::Vector3d;

constexpr std::uint64_t kMagic1 = 0x314b4d4b44u;  // "DKMK1": format 1, no header
constexpr std::uint64_t kMagic = 0x324b4d4b44u;   // "DKMK2"
constexpr std::uint64_t kMaxPayload = 1ull << 40;

struct Fnv {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i)
      h = (h ^ c[i]) * 0x100000001b3ull;
  }
  void u64(std::uint64_t x) { bytes(&x, sizeof x); }
  void f64(double x) { bytes(&x, sizeof x); }
  void v3(const V3& v) {
    f64(v.x());
    f64(v.y());
    f64(v.z());
  }
};

CheckpointError fail(const std::string& why) {
  return CheckpointError("checkpoint: " + why);
}

template <class T> void put(std::ostream& o, const T& x) {
  o.write(reinterpret_cast<const char*>(&x), sizeof(T));
}
template <class T> void get(std::istream& i, T& x) {
  i.read(reinterpret_cast<char*>(&x), sizeof(T));
  if (!i) throw fail("truncated");
}
template <class T> void put_vec(std::ostream& o, const std::vector<T>& v) {
  put(o, static_cast<std::uint64_t>(v.size()));
  o.write(reinterpret_cast<const char*>(v.data()),
          static_cast<std::streamsize>(v.size() * sizeof(T)));
}
// Bytes left in a seekable stream (the payload's istringstream).
std::uint64_t remaining(std::istream& i) {
  const auto here = i.tellg();
  i.seekg(0, std::ios::end);
  const auto end = i.tellg();
  i.seekg(here);
  return here < 0 || end < here ? 0 : static_cast<std::uint64_t>(end - here);
}
// An array's length, refused before anything is allocated when the bytes left cannot hold it (a
// forged count must not allocate gigabytes: the checksum only proves the bytes were not changed
// after writing, not who wrote them).
template <class T> std::uint64_t get_count(std::istream& i) {
  std::uint64_t n = 0;
  get(i, n);
  const std::uint64_t left = remaining(i);
  if (n > left / sizeof(T))
    throw fail("corrupt (an array of " + std::to_string(n) + " entries of " +
               std::to_string(sizeof(T)) + " bytes, " + std::to_string(left) + " bytes left)");
  return n;
}
template <class T> void get_items(std::istream& i, std::vector<T>& v, std::uint64_t n) {
  v.resize(n);
  i.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
  if (!i) throw fail("truncated");
}
// `expect`: the length the scene implies (a mismatch after a good checksum is a format defect or
// a checkpoint of another build; refused all the same).
template <class T> void get_vec(std::istream& i, std::vector<T>& v, std::size_t expect) {
  const std::uint64_t n = get_count<T>(i);
  if (n != expect)
    throw fail("corrupt (an array of " + std::to_string(n) + " entries, expected " +
               std::to_string(expect) + ")");
  get_items(i, v, n);
}
template <class T> void get_vec(std::istream& i, std::vector<T>& v) {
  get_items(i, v, get_count<T>(i));
}

// The dynamic state: the solver's own members when writing (C = const), the reader's staging
// copies when reading. `ref`: the positions of the neighbour list's last build (rebuilt from
// them on load); `points`: the walls' points (the wall set keeps them in its geometry).
template <class T, bool C> using Ref = std::conditional_t<C, const T&, T&>;
template <bool C> struct State {
  Ref<double, C> time;
  Ref<std::uint64_t, C> steps;
  Ref<BodyArrays, C> bodies;
  Ref<std::vector<V3>, C> force, torque, ref;
  Ref<PairHistory, C> pairs;
  Ref<WallHistory, C> wall_contacts;
  Ref<std::vector<V3>, C> points;
  Ref<WallSet, C> walls;
};

// The array lengths the scene implies; kListed: the rebuilt contact list decides (checked after
// reading).
constexpr std::size_t kListed = static_cast<std::size_t>(-1);
struct Lengths {
  std::size_t bodies, force, torque, spheres, wall_slots, walls;
};

// The payload in order, one list for writing and reading so that the two cannot drift apart:
// ar(x) is a scalar, ar(v, n) an array of the length n the scene implies.
template <class Archive, bool C>
void visit_payload(Archive& ar, const State<C>& s, const Lengths& n) {
  ar(s.time);
  ar(s.steps);
  ar(s.bodies.position, n.bodies);
  ar(s.bodies.velocity, n.bodies);
  ar(s.bodies.orientation, n.bodies);
  ar(s.bodies.angular_momentum_body, n.bodies);
  ar(s.bodies.omega, n.bodies);
  ar(s.force, n.force);
  ar(s.torque, n.torque);
  ar(s.ref, n.spheres);
  // The contact history, field by field in declaration order (history_record.hpp): the pairs'
  // as long as the rebuilt list (checked after reading), the wall slots' one per sphere and wall.
  s.pairs.for_each_field([&](auto& v) { ar(v, kListed); });
  s.wall_contacts.for_each_field([&](auto& v) { ar(v, n.wall_slots); });
  ar(s.points, n.walls);
  ar(s.walls.velocity, n.walls);
  ar(s.walls.active, n.walls);
  ar(s.walls.load, n.walls);
  ar(s.walls.segment, n.walls);
  ar(s.walls.segment_elapsed, n.walls);
  ar(s.walls.segment_start, n.walls);
  ar(s.walls.segment_armed, n.walls);
  ar(s.walls.segment_start_time, n.walls);
  ar(s.walls.time);
  ar(s.walls.last_dt);
}

struct Writer {
  std::ostream& out;
  template <class T> void operator()(const T& x) { put(out, x); }
  template <class T> void operator()(const std::vector<T>& v, std::size_t) { put_vec(out, v); }
};

struct Reader {
  std::istream& in;
  template <class T> void operator()(T& x) { get(in, x); }
  template <class T> void operator()(std::vector<T>& v, std::size_t n) {
    if (n == kListed)
      get_vec(in, v);
    else
      get_vec(in, v, n);
  }
};
}  // namespace

std::uint64_t scene_fingerprint(const DemSystem& s) {
  Fnv f;
  f.u64(s.bodies.size());
  f.u64(s.spheres.size());
  f.u64(s.walls.size());
  f.u64(static_cast<std::uint64_t>(s.types));
  f.u64(static_cast<std::uint64_t>(s.rotation));
  f.f64(s.dt);
  f.v3(s.gravity);
  for (std::size_t i = 0; i < s.spheres.size(); ++i) {
    f.u64(s.spheres.body[i]);
    f.v3(s.spheres.offset[i]);
    f.f64(s.spheres.radius[i]);
    f.u64(s.spheres.type[i]);
  }
  for (std::size_t b = 0; b < s.bodies.size(); ++b) {
    f.f64(s.bodies.mass[b]);
    f.v3(s.bodies.inertia[b]);
  }
  for (std::size_t w = 0; w < s.walls.size(); ++w) {
    const auto& g = s.walls.geometry[w];
    f.u64(static_cast<std::uint64_t>(g.kind));
    f.v3(g.normal);
    f.f64(g.radius);
    f.f64(g.zmin);
    f.f64(g.zmax);
    f.bytes(s.walls.name[w].data(), s.walls.name[w].size());
    f.u64(s.walls.name[w].size());
  }
  return f.h;
}

void Solver::save_checkpoint(std::ostream& out) const {
  const DemSystem& sys = s_.sys;
  const auto& b = sys.bodies;
  const auto list_ref = s_.nlist.reference_positions();
  const std::vector<V3> ref(list_ref.begin(), list_ref.end());
  std::vector<V3> points;
  for (const auto& g : sys.walls.geometry)
    points.push_back(g.point);
  const State<true> s{.time = time_,
                      .steps = steps_,
                      .bodies = b,
                      .force = s_.force,
                      .torque = s_.torque,
                      .ref = ref,
                      .pairs = s_.pair_history,
                      .wall_contacts = s_.wall_history,
                      .points = points,
                      .walls = sys.walls};
  std::ostringstream o;
  Writer w{o};
  visit_payload(w, s, Lengths{});  // the writer takes every length as it is
  const std::string bytes = std::move(o).str();
  Fnv sum;
  sum.bytes(bytes.data(), bytes.size());
  put(out, kMagic);
  put(out, static_cast<std::uint64_t>(b.size()));
  put(out, static_cast<std::uint64_t>(sys.spheres.size()));
  put(out, static_cast<std::uint64_t>(sys.walls.size()));
  put(out, scene_fingerprint(sys));
  put(out, static_cast<std::uint64_t>(bytes.size()));
  put(out, sum.h);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw fail("write failed");
}

void Solver::load_checkpoint(std::istream& in) {
  DemSystem& sys = s_.sys;
  auto& b = sys.bodies;
  std::uint64_t magic = 0, nb = 0, ns = 0, nw = 0, fp = 0, bytes = 0, checksum = 0;
  in.read(reinterpret_cast<char*>(&magic), sizeof magic);
  if (!in) throw fail(in.gcount() == 0 ? "empty (no header)" : "truncated (in the header)");
  if (magic == kMagic1)
    throw fail("format 1 (no scene fingerprint or checksum) is no longer read: write it again");
  if (magic != kMagic) throw fail("not a demkit checkpoint");
  for (auto* x : {&nb, &ns, &nw, &fp, &bytes, &checksum}) {
    in.read(reinterpret_cast<char*>(x), sizeof *x);
    if (!in) throw fail("truncated (in the header)");
  }
  if (bytes > kMaxPayload)
    throw fail("corrupt header (payload of " + std::to_string(bytes) + " bytes)");
  // Read what the header promises in chunks (a corrupt length allocates no more than is there).
  std::string payload;
  while (payload.size() < bytes) {
    char chunk[1 << 16];
    const auto want =
        static_cast<std::streamsize>(std::min<std::uint64_t>(sizeof chunk, bytes - payload.size()));
    in.read(chunk, want);
    payload.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (in.gcount() != want)
      throw fail("truncated (" + std::to_string(payload.size()) + " of " + std::to_string(bytes) +
                 " payload bytes)");
  }
  Fnv sum;
  sum.bytes(payload.data(), payload.size());
  if (sum.h != checksum)
    throw fail("corrupt (payload checksum differs: partly overwritten or damaged)");
  if (nb != b.size() || ns != sys.spheres.size() || nw != sys.walls.size())
    throw fail("scene does not match (bodies, spheres or walls differ: the checkpoint has " +
               std::to_string(nb) + ", " + std::to_string(ns) + ", " + std::to_string(nw) +
               "; this scene " + std::to_string(b.size()) + ", " +
               std::to_string(sys.spheres.size()) + ", " + std::to_string(sys.walls.size()) + ")");
  if (fp != scene_fingerprint(sys))
    throw fail("written for another scene (same counts, but the sphere sizes, masses, walls, "
               "gravity or dt differ: scene fingerprint of the checkpoint " +
               std::to_string(fp) + ", of this scene " + std::to_string(scene_fingerprint(sys)) +
               ")");
  std::istringstream p(std::move(payload));
  const std::size_t nbody = b.size(), nwall = sys.walls.size();
  double time = 0;
  std::uint64_t steps = 0;
  BodyArrays B = b;
  std::vector<V3> force, torque, ref, points;
  PairHistory pairs = s_.pair_history;  // which fields are on
  WallHistory wall_contacts = s_.wall_history;
  WallSet W = sys.walls;
  Reader r{p};
  visit_payload(r,
                State<false>{.time = time,
                             .steps = steps,
                             .bodies = B,
                             .force = force,
                             .torque = torque,
                             .ref = ref,
                             .pairs = pairs,
                             .wall_contacts = wall_contacts,
                             .points = points,
                             .walls = W},
                Lengths{.bodies = nbody,
                        .force = s_.force.size(),
                        .torque = s_.torque.size(),
                        .spheres = sys.spheres.size(),
                        .wall_slots = sys.spheres.size() * nwall,
                        .walls = nwall});
  if (p.peek() != std::char_traits<char>::eof()) throw fail("corrupt (bytes after the state)");
  for (std::size_t i = 0; i < nbody; ++i)
    if (!B.position[i].allFinite() || !B.velocity[i].allFinite() || !B.omega[i].allFinite() ||
        !B.orientation[i].coeffs().allFinite() || !B.angular_momentum_body[i].allFinite())
      throw fail("non-finite state of body " + std::to_string(i) +
                 " (saved from a run that had diverged)");
  for (const auto& x : ref)
    if (!x.allFinite()) throw fail("non-finite neighbour-list positions");
  for (std::size_t w = 0; w < nwall; ++w) {
    if (!points[w].allFinite() || !W.velocity[w].allFinite())
      throw fail("non-finite state of wall " + std::to_string(w));
    W.geometry[w].point = points[w];
  }
  // The neighbour list is rebuilt from the positions of its last build, so it lists exactly the
  // same pairs in the same order as when it was saved; the saved history must fit it.
  auto& S = sys.spheres;
  NeighborList list = s_.nlist;
  list.build(ref, S.radius, S.body);
  const std::size_t np = list.size();
  if (!pairs.sized(np)) throw fail("corrupt (contact history does not match the rebuilt list)");
  // Every check passed: only now the state changes.
  time_ = time;
  steps_ = steps;
  b = std::move(B);
  s_.force = std::move(force);
  s_.torque = std::move(torque);
  sys.walls = std::move(W);
  s_.wall_history = std::move(wall_contacts);
  s_.nlist = std::move(list);
  s_.pair_history = std::move(pairs);
  pairs_.after_build(s_, team_);
  bodies_.refresh_positions(s_, 0, S.size());
  walls_.build_candidates(s_);
}

}  // namespace demkit::ref
