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
  const auto& b = sys_.bodies;
  std::ostringstream o;
  put(o, time_);
  put(o, steps_);
  put_vec(o, b.position);
  put_vec(o, b.velocity);
  put_vec(o, b.orientation);
  put_vec(o, b.angular_momentum_body);
  put_vec(o, b.omega);
  put_vec(o, force_);
  put_vec(o, torque_);
  // neighbour list: the positions of its last build (rebuilt from them on load), and the history
  const auto ref = nlist_.reference_positions();
  put_vec(o, std::vector<V3>(ref.begin(), ref.end()));
  put_vec(o, pn_);
  put_vec(o, pt_);
  put_vec(o, pfn_);
  put_vec(o, pfhys_);
  put_vec(o, touching_);
  put_vec(o, wt_);
  put_vec(o, wtouch_);
  const auto& W = sys_.walls;
  std::vector<V3> points;
  for (const auto& g : W.geometry)
    points.push_back(g.point);
  put_vec(o, points);
  put_vec(o, W.velocity);
  put_vec(o, W.active);
  put_vec(o, W.load);
  put_vec(o, W.segment);
  put_vec(o, W.segment_elapsed);
  put_vec(o, W.segment_start);
  put_vec(o, W.segment_armed);
  put_vec(o, W.segment_start_time);
  put(o, W.time);
  put(o, W.last_dt);
  const std::string payload = std::move(o).str();
  Fnv sum;
  sum.bytes(payload.data(), payload.size());
  put(out, kMagic);
  put(out, static_cast<std::uint64_t>(b.size()));
  put(out, static_cast<std::uint64_t>(sys_.spheres.size()));
  put(out, static_cast<std::uint64_t>(sys_.walls.size()));
  put(out, scene_fingerprint(sys_));
  put(out, static_cast<std::uint64_t>(payload.size()));
  put(out, sum.h);
  out.write(payload.data(), static_cast<std::streamsize>(payload.size()));
  if (!out) throw fail("write failed");
}

void Solver::load_checkpoint(std::istream& in) {
  auto& b = sys_.bodies;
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
  if (nb != b.size() || ns != sys_.spheres.size() || nw != sys_.walls.size())
    throw fail("scene does not match (bodies, spheres or walls differ: the checkpoint has " +
               std::to_string(nb) + ", " + std::to_string(ns) + ", " + std::to_string(nw) +
               "; this scene " + std::to_string(b.size()) + ", " +
               std::to_string(sys_.spheres.size()) + ", " + std::to_string(sys_.walls.size()) +
               ")");
  if (fp != scene_fingerprint(sys_))
    throw fail("written for another scene (same counts, but the sphere sizes, masses, walls, "
               "gravity or dt differ: scene fingerprint of the checkpoint " +
               std::to_string(fp) + ", of this scene " + std::to_string(scene_fingerprint(sys_)) +
               ")");
  std::istringstream p(std::move(payload));
  const std::size_t nbody = b.size(), nwall = sys_.walls.size();
  double time = 0;
  std::uint64_t steps = 0;
  get(p, time);
  get(p, steps);
  BodyArrays B = b;
  get_vec(p, B.position, nbody);
  get_vec(p, B.velocity, nbody);
  get_vec(p, B.orientation, nbody);
  get_vec(p, B.angular_momentum_body, nbody);
  get_vec(p, B.omega, nbody);
  std::vector<V3> force, torque;
  get_vec(p, force, force_.size());
  get_vec(p, torque, torque_.size());
  std::vector<V3> ref;
  get_vec(p, ref, sys_.spheres.size());
  std::vector<NormalState> pn;
  std::vector<TangentialState> pt;
  std::vector<double> pfn, pfhys;
  std::vector<std::uint8_t> touching, wtouch;
  std::vector<TangentialState> wt;
  get_vec(p, pn);
  get_vec(p, pt);
  get_vec(p, pfn);
  get_vec(p, pfhys);
  get_vec(p, touching);
  get_vec(p, wt, wt_.size());
  get_vec(p, wtouch, wtouch_.size());
  WallSet W = sys_.walls;
  std::vector<V3> points;
  get_vec(p, points, nwall);
  get_vec(p, W.velocity, nwall);
  get_vec(p, W.active, nwall);
  get_vec(p, W.load, nwall);
  get_vec(p, W.segment, nwall);
  get_vec(p, W.segment_elapsed, nwall);
  get_vec(p, W.segment_start, nwall);
  get_vec(p, W.segment_armed, nwall);
  get_vec(p, W.segment_start_time, nwall);
  get(p, W.time);
  get(p, W.last_dt);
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
  auto& S = sys_.spheres;
  NeighborList list = nlist_;
  list.build(ref, S.radius, S.body);
  const std::size_t np = list.size();
  if (pn.size() != np || ((feat_.tangential || opt_.generic_kernel) && pt.size() != np))
    throw fail("corrupt (contact history does not match the rebuilt list)");
  if (pfn.size() != np || pfhys.size() != np || touching.size() != np)
    throw fail("corrupt (contact forces do not match the rebuilt list)");
  // Every check passed: only now the state changes.
  time_ = time;
  steps_ = steps;
  b = std::move(B);
  force_ = std::move(force);
  torque_ = std::move(torque);
  sys_.walls = std::move(W);
  pfn_ = std::move(pfn);
  pfhys_ = std::move(pfhys);
  touching_ = std::move(touching);
  wt_ = std::move(wt);
  wtouch_ = std::move(wtouch);
  nlist_ = std::move(list);
  pn_ = std::move(pn);
  pt_ = std::move(pt);
  after_neighbor_build();
  refresh_positions(0, S.size());
  build_wall_candidates();
}

}  // namespace demkit::ref
