// Solver::save_checkpoint / load_checkpoint: the whole dynamic state in a flat binary stream
// (a magic number, the scene's sizes, then every state array with its length), so that
// continuing from a checkpoint reproduces an uninterrupted run bitwise. The static scene (laws,
// wall programs) is not stored: restore into a Solver built from the same scene.
#include <istream>
#include <ostream>
#include <stdexcept>

#include "reference/solver/solver.hpp"

namespace demkit::ref {

namespace {
using V3 = Eigen::Vector3d;

constexpr std::uint64_t kMagic = 0x314b4d4b44u;  // "DKMK1"
template <class T> void put(std::ostream& o, const T& x) {
  o.write(reinterpret_cast<const char*>(&x), sizeof(T));
}
template <class T> void get(std::istream& i, T& x) {
  i.read(reinterpret_cast<char*>(&x), sizeof(T));
  if (!i) throw std::runtime_error("checkpoint: truncated");
}
template <class T> void put_vec(std::ostream& o, const std::vector<T>& v) {
  put(o, static_cast<std::uint64_t>(v.size()));
  o.write(reinterpret_cast<const char*>(v.data()),
          static_cast<std::streamsize>(v.size() * sizeof(T)));
}
template <class T> void get_vec(std::istream& i, std::vector<T>& v) {
  std::uint64_t n = 0;
  get(i, n);
  if (n > (1ull << 32)) throw std::runtime_error("checkpoint: corrupt size");
  v.resize(n);
  i.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
  if (!i) throw std::runtime_error("checkpoint: truncated");
}

// The state arrays of the bodies and of the walls, in stream order: `f` is put_vec (save) or
// get_vec (load) bound to the stream.
template <class Bodies, class Vecs, class F>
void body_state(Bodies& b, Vecs& force, Vecs& torque, F&& f) {
  f(b.position);
  f(b.velocity);
  f(b.orientation);
  f(b.angular_momentum_body);
  f(b.omega);
  f(force);
  f(torque);
}
// The contact history (pairs, then sphere–wall slots), in stream order.
template <class Pn, class Pt, class D, class U, class Wt, class F>
void contact_state(Pn& pn, Pt& pt, D& pfn, D& pfhys, U& touching, Wt& wt, U& wtouch, F&& f) {
  f(pn);
  f(pt);
  f(pfn);
  f(pfhys);
  f(touching);
  f(wt);
  f(wtouch);
}
template <class Walls, class F> void wall_state(Walls& W, F&& f) {
  f(W.velocity);
  f(W.active);
  f(W.load);
  f(W.segment);
  f(W.segment_elapsed);
  f(W.segment_start);
  f(W.segment_armed);
  f(W.segment_start_time);
}
}  // namespace

void Solver::save_checkpoint(std::ostream& o) const {
  const auto& b = sys_.bodies;
  put(o, kMagic);
  put(o, static_cast<std::uint64_t>(b.size()));
  put(o, static_cast<std::uint64_t>(sys_.spheres.size()));
  put(o, static_cast<std::uint64_t>(sys_.walls.size()));
  put(o, time_);
  put(o, steps_);
  const auto put_any = [&o](const auto& v) { put_vec(o, v); };
  body_state(b, force_, torque_, put_any);
  // neighbour list: the positions of its last build (rebuilt from them on load), and the history
  const auto ref = nlist_.reference_positions();
  put_vec(o, std::vector<V3>(ref.begin(), ref.end()));
  contact_state(pn_, pt_, pfn_, pfhys_, touching_, wt_, wtouch_, put_any);
  const auto& W = sys_.walls;
  std::vector<V3> points;
  for (const auto& g : W.geometry)
    points.push_back(g.point);
  put_vec(o, points);
  wall_state(W, put_any);
  put(o, W.time);
  put(o, W.last_dt);
  if (!o) throw std::runtime_error("checkpoint: write failed");
}

void Solver::load_checkpoint(std::istream& in) {
  auto& b = sys_.bodies;
  std::uint64_t magic = 0, nb = 0, ns = 0, nw = 0;
  get(in, magic);
  if (magic != kMagic) throw std::runtime_error("checkpoint: not a demkit checkpoint");
  get(in, nb);
  get(in, ns);
  get(in, nw);
  if (nb != b.size() || ns != sys_.spheres.size() || nw != sys_.walls.size())
    throw std::runtime_error("checkpoint: scene does not match (bodies, spheres or walls differ)");
  get(in, time_);
  get(in, steps_);
  const auto get_any = [&in](auto& v) { get_vec(in, v); };
  body_state(b, force_, torque_, get_any);
  std::vector<V3> ref;
  get_vec(in, ref);
  std::vector<NormalState> pn;
  std::vector<TangentialState> pt;
  contact_state(pn, pt, pfn_, pfhys_, touching_, wt_, wtouch_, get_any);
  auto& W = sys_.walls;
  std::vector<V3> points;
  get_vec(in, points);
  for (std::size_t w = 0; w < W.size(); ++w)
    W.geometry[w].point = points.at(w);
  wall_state(W, get_any);
  get(in, W.time);
  get(in, W.last_dt);
  // The neighbour list is rebuilt from the positions of its last build, so it lists exactly the
  // same pairs in the same order as when it was saved; then the saved history is put back.
  auto& S = sys_.spheres;
  nlist_.build(ref, S.radius, S.body);
  pn_ = std::move(pn);
  pt_ = std::move(pt);
  if (pn_.size() != nlist_.size() ||
      ((feat_.tangential || opt_.generic_kernel) && pt_.size() != nlist_.size()))
    throw std::runtime_error("checkpoint: contact history does not match the rebuilt list");
  const std::size_t np = nlist_.size();
  if (pfn_.size() != np || pfhys_.size() != np || touching_.size() != np)
    throw std::runtime_error("checkpoint: contact forces do not match the rebuilt list");
  after_neighbor_build();
  refresh_positions(0, S.size());
  build_wall_candidates();
}

}  // namespace demkit::ref
