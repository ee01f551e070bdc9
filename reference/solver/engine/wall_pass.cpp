// The wall pass (wall_pass.hpp): the candidate lists, sphere–wall contact forces into per-slot
// buffers (each thread its share of every wall's candidates), then the deterministic gather into
// the bodies and the wall loads.
#include <algorithm>
#include <cmath>

#include "reference/contact/kinematics.hpp"
#include "reference/contact/vec3.hpp"
#include "reference/solver/engine/wall_pass.hpp"
#include "reference/walls/wall_force.hpp"

namespace demkit::ref {

namespace {
using V3 = Eigen::Vector3d;

// Cheap rejection before the exact wall geometry: most spheres are far from most walls.
inline bool surely_apart(const WallGeometry& g, const V3& x, double r) {
  const V3 rel = x - g.point;
  switch (g.kind) {
  case WallKind::plane:
    return rel.dot(g.normal) >= r;
  case WallKind::disk: {
    const double d = rel.dot(g.normal);
    return d >= r || d <= 0;
  }
  case WallKind::cylinder_inside: {
    const double s = rel.dot(g.normal);
    if (s < g.zmin || s > g.zmax || g.radius <= r) return false;
    const double gap = g.radius - r;
    return (rel - s * g.normal).squaredNorm() <= gap * gap;
  }
  }
  return false;
}
}  // namespace

void WallPass::setup(const SolverState& s) {
  const auto& S = s.sys.spheres;
  const std::size_t ns = S.size(), nb = s.sys.bodies.size(), nw = s.sys.walls.size();
  // The batched pass: the widest width allowed (scalar: the general path).
  simd_ = s.opt.generic_kernel ? SimdWidth::scalar : simd_width_available(s.opt.simd);
  scratch_.resize(static_cast<std::size_t>(std::max(s.opt.threads, 1)));
  wf_.assign(ns * nw, V3::Zero());
  wtq_.assign(ns * nw, V3::Zero());
  wfn_.assign(ns * nw, 0.0);
  cand_flag_.assign(ns * nw, 0);
  if (s.feat.clumps) {  // per body, its spheres in ascending order
    body_sphere_start_.assign(nb + 1, 0);
    for (std::size_t i = 0; i < ns; ++i)
      ++body_sphere_start_[S.body[i] + 1];
    for (std::size_t b = 0; b < nb; ++b)
      body_sphere_start_[b + 1] += body_sphere_start_[b];
    body_sphere_.resize(ns);
    std::vector<std::uint32_t> fill(body_sphere_start_.begin(), body_sphere_start_.end() - 1);
    for (std::size_t i = 0; i < ns; ++i)
      body_sphere_[fill[S.body[i]]++] = static_cast<std::uint32_t>(i);
  }
  // Spheres numbered body by body (always for sphere scenes): a thread's bodies own one
  // contiguous range of spheres, which share() uses.
  spheres_in_body_order_ = std::is_sorted(S.body.begin(), S.body.end());
}

void WallPass::build_candidates(SolverState& s) {
  // Spheres within 2 skins of each wall. Between two builds a sphere moves less than one skin
  // from here (half a skin from the neighbour list's build, which may itself be half a skin
  // back after a restart) and a wall less than half a skin (moved_past_half_skin), so no
  // sphere outside the list can touch its wall.
  auto& W = s.sys.walls;
  const auto& S = s.sys.spheres;
  const std::size_t nw = W.size(), ns = S.size();
  const double inflate = 2 * s.nlist.skin();
  ++builds_;
  cand_.resize(nw);
  cand_pos_.resize(nw);
  std::vector<std::uint8_t>& cand = cand_flag_;  // kept between builds (no allocation)
  std::fill(cand.begin(), cand.end(), std::uint8_t{0});
  for (std::size_t w = 0; w < nw; ++w) {
    cand_[w].clear();
    cand_pos_[w] = W.geometry[w].point;
    if (!W.active[w]) continue;
    for (std::size_t i = 0; i < ns; ++i)
      if (W.contact(w, S.position[i], S.radius[i] + inflate).touching) {
        cand_[w].push_back(static_cast<std::uint32_t>(i));
        cand[i * nw + w] = 1;
      }
  }
  for (std::size_t slot = 0; slot < ns * nw; ++slot)
    if (!cand[slot]) end_contact(s, slot);  // cannot happen with a valid skin; keep it clean
}

bool WallPass::moved_past_half_skin(const SolverState& s) const {
  const auto& W = s.sys.walls;
  const double lim2 = 0.25 * s.nlist.skin() * s.nlist.skin();
  for (std::size_t w = 0; w < W.size(); ++w)
    if (W.active[w] && (W.geometry[w].point - cand_pos_[w]).squaredNorm() > lim2) return true;
  return false;
}

void WallPass::compute(SolverState& s, const Team& team) {
  // Each thread takes its share of every wall's candidates; a slot belongs to one sphere and wall.
  const auto& W = s.sys.walls;
  for (std::size_t w = 0; w < W.size(); ++w) {
    if (!W.active[w]) continue;
    if (batch_takes(s, w)) {
      batch(s, team, w);
      continue;
    }
    const auto& cand = cand_[w];
    const BodyRange mine = share(s, team, cand, Team::slot());
    for (std::size_t cc = mine.begin; cc < mine.end; ++cc)
      contact_scalar(s, w, cand[cc]);
  }
}

BodyRange WallPass::share(const SolverState& s, const Team& team,
                          const std::vector<std::uint32_t>& cand, TeamSlot slot) const {
  if (slot.size == 1) return {0, cand.size()};
  if (!spheres_in_body_order_) return ref::share(cand.size(), slot);
  const BodyRange b = team.bodies(s.sys.bodies.size(), slot);
  const auto first_sphere = [&](std::size_t body) -> std::size_t {
    return s.feat.clumps ? body_sphere_start_[body] : body;
  };
  // the candidates are ascending sphere numbers
  const auto lo = std::lower_bound(cand.begin(), cand.end(), first_sphere(b.begin));
  const auto hi = std::lower_bound(lo, cand.end(), first_sphere(b.end));
  return {static_cast<std::size_t>(lo - cand.begin()), static_cast<std::size_t>(hi - cand.begin())};
}

void WallPass::end_contact(SolverState& s, std::size_t slot) {
  // A sphere that has left its wall: the contact and its history end (SPEC §1).
  if (s.wall_history.get<history::Touching>()[slot]) s.wall_history.reset(slot);
}

void WallPass::contact_scalar(SolverState& st, std::size_t w, std::size_t s) {
  // The contact of sphere s with wall w into its slot (the general path: every wall kind and law).
  const auto& W = st.sys.walls;
  const std::size_t nw = W.size();
  const auto& S = st.sys.spheres;
  const auto& bodies = st.sys.bodies;
  const WallLaw& law = W.law[w];
  const std::uint32_t b = S.body[s];
  const std::size_t slot = s * nw + w;
  if (surely_apart(W.geometry[w], S.position[s], S.radius[s])) {
    end_contact(st, slot);
    return;
  }
  const WallContact c = W.contact(w, S.position[s], S.radius[s]);
  if (!c.touching) {
    end_contact(st, slot);
    return;
  }
  st.wall_history.get<history::Touching>()[slot] = 1;
  const Vec3 lever = load(S.position[s]) - load(bodies.position[b]);
  const V3 v_centre = point_velocity(load(st.vpred[b]), load(st.wpred[b]), lever).eigen();
  // Rolling: the arm is the distance from the contact point to the body's centre of mass
  // (r - delta for a lone sphere), the cap the torque that stops the body's spin in one step.
  const double arm =
      law.mu_r > 0 ? wall_rolling_arm(st.feat.clumps, lever, S.radius[s], c.delta, Vec3(c.normal))
                   : 0.0;
  const WallForce f =
      wall_contact_force(law, bodies.mass[b], S.radius[s], c, v_centre, st.wpred[b],
                         st.wall_history.get<history::Spring>()[slot], st.sys.dt, arm,
                         st.roll_stop.empty() ? 0.0 : st.roll_stop[b], &bodies.omega[b]);
  wf_[slot] = f.force;
  wtq_[slot] = (Vec3(f.torque) + cross(lever, Vec3(f.force))).eigen();
  wfn_[slot] = f.f_n;
}

void WallPass::gather(SolverState& s, const Team& team, BodyRange r, bool all_loads) {
  // Every body of r adds its wall contacts wall by wall in sphere order (after its pair
  // contacts): independent of the thread count.
  auto& W = s.sys.walls;
  const std::size_t nw = W.size();
  const std::uint8_t* const wtouch = s.wall_history.data<history::Touching>();
  if (nw == 0) return;
  auto& force = s.force;
  auto& torque = s.torque;
  if (!s.feat.clumps) {
    // Sphere s is body s: the bodies of r are the candidates of each wall between s = r.begin and
    // r.end (the lists are ascending), taken wall by wall.
    for (std::size_t w = 0; w < nw; ++w) {
      if (!W.active[w]) continue;
      const auto& cand = cand_[w];
      const auto lo = std::lower_bound(cand.begin(), cand.end(), r.begin);
      const auto hi = std::lower_bound(lo, cand.end(), r.end);
      // all_loads: the wall's load summed in the same loop, in add_loads()' order, in a local
      // (the stores into the bodies would otherwise make it a chain through memory). Not read
      // otherwise: with the relay another thread may be adding to it now.
      WallLoad load = all_loads ? W.load[w] : WallLoad{};
      for (auto it = lo; it != hi; ++it) {
        const std::size_t slot = *it * nw + w;
        if (!wtouch[slot]) continue;
        force[*it] += wf_[slot];
        torque[*it] += wtq_[slot];
        if (all_loads) load.add(-wf_[slot], wfn_[slot]);
      }
      if (all_loads) W.load[w] = load;
    }
    return;
  }
  for (std::size_t b = r.begin; b < r.end; ++b) {
    for (std::size_t w = 0; w < nw; ++w) {
      if (!W.active[w]) continue;
      for (std::uint32_t e = body_sphere_start_[b]; e < body_sphere_start_[b + 1]; ++e) {
        const std::size_t slot = body_sphere_[e] * nw + w;
        if (!wtouch[slot]) continue;
        force[b] += wf_[slot];
        torque[b] += wtq_[slot];
      }
    }
  }
  if (all_loads) add_loads(s, team, 0, 1, 1);  // every candidate (one thread)
}

void WallPass::loads_first(SolverState& s, Team& team, bool relay) {
  const auto [me, size] = Team::slot();
  if (me == 0 && size > 1) {
    add_loads(s, team, 0, 1, size);
    if (relay) team.relay_pass(0);
  }
}

void WallPass::loads_rest(SolverState& s, Team& team, bool relay) {
  const auto [me, size] = Team::slot();
  if (relay && me > 0) {
    team.relay_wait_turn(me);
    add_loads(s, team, me, me + 1, size);
    team.relay_pass(me);
  } else if (size > 1 && me == size - 1) {
    add_loads(s, team, 1, size, size);
  }
}

void WallPass::add_loads(SolverState& s, const Team& team, std::size_t from, std::size_t to,
                         std::size_t size) {
  // The shares of threads from, from + 1, ... are consecutive runs of each wall's (ascending)
  // candidate list, so adding them in thread order is adding in sphere order.
  auto& W = s.sys.walls;
  const std::size_t nw = W.size();
  const std::uint8_t* const wtouch = s.wall_history.data<history::Touching>();
  for (std::size_t w = 0; w < nw; ++w) {
    if (!W.active[w]) continue;
    const auto& cand = cand_[w];
    const std::size_t lo = share(s, team, cand, {from, size}).begin;
    const std::size_t hi = share(s, team, cand, {to - 1, size}).end;
    WallLoad load = W.load[w];  // summed in a register, stored once
    for (std::size_t c = lo; c < hi; ++c) {
      const std::size_t slot = cand[c] * nw + w;
      if (!wtouch[slot]) continue;
      load.add(-wf_[slot], wfn_[slot]);
    }
    W.load[w] = load;
  }
}

}  // namespace demkit::ref
