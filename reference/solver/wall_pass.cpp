// The wall pass of the Solver: sphere–wall contact forces into per-slot buffers (each thread its
// share of every wall's candidates), then the deterministic gather into the bodies and the wall
// loads.
#include <algorithm>

#include "reference/contact/kinematics.hpp"
#include "reference/contact/vec3.hpp"
#include "reference/solver/share.hpp"
#include "reference/solver/solver.hpp"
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

void Solver::wall_forces() {
  // Each thread takes its share of every wall's candidates; a slot belongs to one sphere and wall.
  const auto& W = sys_.walls;
  for (std::size_t w = 0; w < W.size(); ++w) {
    if (!W.active[w]) continue;
    if (wall_batch_takes(w)) {
      wall_batch(w);
      continue;
    }
    const auto& cand = wall_cand_[w];
    const BodyRange mine = wall_share(cand);
    for (std::size_t cc = mine.begin; cc < mine.end; ++cc)
      wall_contact_scalar(w, cand[cc]);
  }
}

BodyRange Solver::body_share(TeamSlot slot) const {
  if (body_cut_.size() == slot.size + 1) return {body_cut_[slot.me], body_cut_[slot.me + 1]};
  return share(sys_.bodies.size(), slot);
}

BodyRange Solver::wall_share(const std::vector<std::uint32_t>& cand, TeamSlot slot) const {
  if (slot.size == 1) return {0, cand.size()};
  if (!spheres_in_body_order_) return share(cand.size(), slot);
  const BodyRange b = body_share(slot);
  const auto first_sphere = [&](std::size_t body) -> std::size_t {
    return feat_.clumps ? body_sphere_start_[body] : body;
  };
  // the candidates are ascending sphere numbers
  const auto lo = std::lower_bound(cand.begin(), cand.end(), first_sphere(b.begin));
  const auto hi = std::lower_bound(lo, cand.end(), first_sphere(b.end));
  return {static_cast<std::size_t>(lo - cand.begin()), static_cast<std::size_t>(hi - cand.begin())};
}

void Solver::end_wall_contact(std::size_t slot) {
  // A sphere that has left its wall: the contact and its history end (SPEC §1).
  if (wall_history_.get<history::Touching>()[slot]) wall_history_.reset(slot);
}

void Solver::wall_contact_scalar(std::size_t w, std::size_t s) {
  // The contact of sphere s with wall w into its slot (the general path: every wall kind and law).
  const auto& W = sys_.walls;
  const std::size_t nw = W.size();
  const auto& S = sys_.spheres;
  const auto& bodies = sys_.bodies;
  const WallLaw& law = W.law[w];
  const std::uint32_t b = S.body[s];
  const std::size_t slot = s * nw + w;
  if (surely_apart(W.geometry[w], S.position[s], S.radius[s])) {
    end_wall_contact(slot);
    return;
  }
  const WallContact c = W.contact(w, S.position[s], S.radius[s]);
  if (!c.touching) {
    end_wall_contact(slot);
    return;
  }
  wall_history_.get<history::Touching>()[slot] = 1;
  const Vec3 lever = load(S.position[s]) - load(bodies.position[b]);
  const V3 v_centre = point_velocity(load(vpred_[b]), load(wpred_[b]), lever).eigen();
  // Rolling: the arm is the distance from the contact point to the body's centre of mass
  // (r - delta for a lone sphere), the cap the torque that stops the body's spin in one step.
  const double arm =
      law.mu_r > 0 ? wall_rolling_arm(feat_.clumps, lever, S.radius[s], c.delta, Vec3(c.normal))
                   : 0.0;
  const WallForce f =
      wall_contact_force(law, bodies.mass[b], S.radius[s], c, v_centre, wpred_[b],
                         wall_history_.get<history::Spring>()[slot], sys_.dt, arm,
                         roll_stop_.empty() ? 0.0 : roll_stop_[b], &bodies.omega[b]);
  wf_[slot] = f.force;
  wtq_[slot] = (Vec3(f.torque) + cross(lever, Vec3(f.force))).eigen();
  wfn_[slot] = f.f_n;
}

void Solver::gather_contacts(bool fused, BodyRange r, bool all_loads) {
  // Every body of r adds its pair contacts in pair order (already done by the fused kernel),
  // then its wall contacts wall by wall in sphere order: independent of the thread count.
  if (!fused) {
    const auto* start = body_pair_start_.data();
    const auto* entry = body_pair_.data();
    for (std::size_t b = r.begin; b < r.end; ++b) {
      V3 f = force_[b], t = torque_[b];
      // Every listed pair, touching or not: a pair that does not touch holds +0 in its slots
      // (after_neighbor_build, and the kernels at separation), and adding +0 leaves a sum as it
      // is, bit for bit (the sums start at gravity or +0 and a sum of them is never -0), so no
      // data-dependent jump on touching is needed.
      for (std::uint32_t e = start[b]; e < start[b + 1]; ++e) {
        const std::uint32_t k = entry[e] >> 1;
        if (entry[e] & 1u) {
          f -= pf_[k];
          t += ptj_[k];
        } else {
          f += pf_[k];
          t += pti_[k];
        }
      }
      force_[b] = f;
      torque_[b] = t;
    }
  }
  auto& W = sys_.walls;
  const std::size_t nw = W.size();
  const std::uint8_t* const wtouch = wall_history_.data<history::Touching>();
  if (nw == 0) return;
  if (!feat_.clumps) {
    // Sphere s is body s: the bodies of r are the candidates of each wall between s = r.begin and
    // r.end (the lists are ascending), taken wall by wall.
    for (std::size_t w = 0; w < nw; ++w) {
      if (!W.active[w]) continue;
      const auto& cand = wall_cand_[w];
      const auto lo = std::lower_bound(cand.begin(), cand.end(), r.begin);
      const auto hi = std::lower_bound(lo, cand.end(), r.end);
      // all_loads: the wall's load summed in the same loop, in add_wall_loads()' order, in a
      // local (the stores into the bodies would otherwise make it a chain through memory). Not
      // read otherwise: with the relay another thread may be adding to it now.
      WallLoad load = all_loads ? W.load[w] : WallLoad{};
      for (auto it = lo; it != hi; ++it) {
        const std::size_t slot = *it * nw + w;
        if (!wtouch[slot]) continue;
        force_[*it] += wf_[slot];
        torque_[*it] += wtq_[slot];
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
        force_[b] += wf_[slot];
        torque_[b] += wtq_[slot];
      }
    }
  }
  if (all_loads) add_wall_loads();
}

void Solver::add_wall_loads(std::size_t from, std::size_t to, std::size_t team) {
  // The shares of threads from, from + 1, ... are consecutive runs of each wall's (ascending)
  // candidate list, so adding them in thread order is adding in sphere order.
  auto& W = sys_.walls;
  const std::size_t nw = W.size();
  const std::uint8_t* const wtouch = wall_history_.data<history::Touching>();
  for (std::size_t w = 0; w < nw; ++w) {
    if (!W.active[w]) continue;
    const auto& cand = wall_cand_[w];
    const std::size_t lo = wall_share(cand, {from, team}).begin;
    const std::size_t hi = wall_share(cand, {to - 1, team}).end;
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
