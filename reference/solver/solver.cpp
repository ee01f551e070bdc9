#include "reference/solver/solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "reference/contact/law.hpp"
#include "reference/contact/rolling.hpp"
#include "reference/walls/wall_force.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace demkit::ref {

std::string Features::name() const {
  std::string s = clumps ? "clumps" : "spheres";
  if (tangential) s += "+tangential";
  if (rolling) s += "+rolling";
  if (adhesion) s += "+adhesion";
  if (hertz_mindlin) s += "+hertz_mindlin";
  if (walls) s += "+walls";
  return s;
}

namespace {
using V3 = Eigen::Vector3d;

bool detect_clumps(const DemSystem& s) {
  if (s.spheres.size() != s.bodies.size()) return true;
  for (std::size_t i = 0; i < s.spheres.size(); ++i)
    if (s.spheres.body[i] != i || s.spheres.offset[i].squaredNorm() != 0.0) return true;
  return false;
}
}  // namespace

Solver::Solver(DemSystem sys, SolverOptions opt) : sys_(std::move(sys)), opt_(opt) {
  auto& S = sys_.spheres;
  const std::size_t ns = S.size(), nb = sys_.bodies.size();
  if (!(sys_.dt > 0)) throw std::invalid_argument("Solver: dt must be > 0");
  if (sys_.pair_law.size() != static_cast<std::size_t>(sys_.types * sys_.types))
    throw std::invalid_argument("Solver: pair_law must hold types x types laws");
  for (std::size_t s = 0; s < ns; ++s)
    if (S.body[s] >= nb || S.type[s] >= sys_.types || !(S.radius[s] > 0))
      throw std::invalid_argument("Solver: sphere " + std::to_string(s) +
                                  " has a bad body, type or radius");
  if (sys_.walls.law.size() != sys_.walls.size())
    throw std::invalid_argument("Solver: one wall law per wall");
  if (opt_.threads < 1) opt_.threads = 1;

  feat_.clumps = detect_clumps(sys_);
  if (feat_.clumps) sys_.rotation = RotationMode::rigid;
  for (const PairLaw& l : sys_.pair_law) {
    feat_.tangential = feat_.tangential || l.tangential;
    feat_.rolling = feat_.rolling || l.mu_r > 0;
    if (l.kind == LawKind::hertz_mindlin) {
      feat_.hertz_mindlin = true;
      continue;
    }
    feat_.adhesion = feat_.adhesion || l.eepa.f0 < 0 || l.eepa.kadh > 0;
  }
  feat_.walls = sys_.walls.size() > 0;
  // The specialisations of the pair kernel; one pair (fused for one thread, stored for more)
  // is chosen here, once.
  select_kernels();

  double dmin = std::numeric_limits<double>::infinity();
  for (double r : S.radius)
    dmin = std::min(dmin, 2 * r);
  nlist_.set_skin(opt_.skin >= 0 ? opt_.skin : (ns ? 0.1 * dmin : 0.0));
  nlist_.reserve(ns, 8 * ns);

  const std::size_t nw = sys_.walls.size();
  wt_.assign(ns * nw, TangentialState{});
  wtouch_.assign(ns * nw, 0);
  wf_.assign(ns * nw, V3::Zero());
  wtq_.assign(ns * nw, V3::Zero());
  wfn_.assign(ns * nw, 0.0);
  force_.assign(nb, V3::Zero());
  torque_.assign(nb, V3::Zero());
  vpred_.assign(nb, V3::Zero());
  wpred_.assign(nb, V3::Zero());
  bool wall_rolling = false;
  for (const WallLaw& l : sys_.walls.law)
    wall_rolling = wall_rolling || l.mu_r > 0;
  if (feat_.rolling || wall_rolling || opt_.generic_kernel) roll_stop_.assign(nb, 0.0);

  refresh_positions();
  rebuild_if_needed(true);
  build_wall_candidates();
  compute_forces();
}

template <bool C, bool T, bool R, bool H> void Solver::pick() {
  pair_fused_ = &Solver::pair_forces<C, T, R, H, true>;
  pair_stored_ = &Solver::pair_forces<C, T, R, H, false>;
}

void Solver::select_kernels() {
  // generic_kernel: the most general EEPA kernel; a scene with Hertz–Mindlin pairs always gets
  // a Hertz–Mindlin instantiation (the EEPA ones do not know the law).
  const int code = opt_.generic_kernel ? 7
                                       : (feat_.clumps ? 4 : 0) + (feat_.tangential ? 2 : 0) +
                                             (feat_.rolling ? 1 : 0);
  if (feat_.hertz_mindlin) {
    switch (code) {
    case 0:
      pick<false, false, false, true>();
      break;
    case 1:
      pick<false, false, true, true>();
      break;
    case 2:
      pick<false, true, false, true>();
      break;
    case 3:
      pick<false, true, true, true>();
      break;
    case 4:
      pick<true, false, false, true>();
      break;
    case 5:
      pick<true, false, true, true>();
      break;
    case 6:
      pick<true, true, false, true>();
      break;
    default:
      pick<true, true, true, true>();
      break;
    }
    return;
  }
  switch (code) {
  case 0:
    pick<false, false, false, false>();
    break;
  case 1:
    pick<false, false, true, false>();
    break;
  case 2:
    pick<false, true, false, false>();
    break;
  case 3:
    pick<false, true, true, false>();
    break;
  case 4:
    pick<true, false, false, false>();
    break;
  case 5:
    pick<true, false, true, false>();
    break;
  case 6:
    pick<true, true, false, false>();
    break;
  default:
    pick<true, true, true, false>();
    break;
  }
}

void Solver::refresh_positions() {
  auto& S = sys_.spheres;
  if (!feat_.clumps) {
    for (std::size_t s = 0; s < S.size(); ++s)
      S.position[s] = sys_.bodies.position[s];
    return;
  }
  sphere_world_positions(sys_.bodies, S.body, S.offset, S.position, sys_.rotation);
}

bool Solver::rebuild_if_needed(bool force_rebuild) {
  auto& S = sys_.spheres;
  if (!force_rebuild && !nlist_.needs_rebuild(S.position)) return false;
  nlist_.build(S.position, S.radius, S.body);
  hmap_.match(nlist_.previous_keys(), nlist_.keys());
  hmap_.apply(pn_, pn_scratch_, NormalState{});
  if (feat_.tangential || opt_.generic_kernel) hmap_.apply(pt_, pt_scratch_, TangentialState{});
  hmap_.apply(touching_, touching_scratch_, std::uint8_t{0});
  hmap_.apply(pfn_, pfn_scratch_, 0.0);
  hmap_.apply(pfhys_, pfn_scratch_, 0.0);
  const std::size_t np = nlist_.size();
  pf_.resize(np);
  pti_.resize(np);
  ptj_.resize(np);
  cache_pair_masses();
  return true;
}

void Solver::build_wall_candidates() {
  // Spheres within 2 skins of each wall. Between two builds a sphere moves less than one skin
  // from here (half a skin from the neighbour list's build, which may itself be half a skin
  // back after a restart) and a wall less than half a skin (moved_walls_past_half_skin), so no
  // sphere outside the list can touch its wall.
  auto& W = sys_.walls;
  const auto& S = sys_.spheres;
  const std::size_t nw = W.size(), ns = S.size();
  const double inflate = 2 * nlist_.skin();
  ++wall_list_builds_;
  wall_cand_.resize(nw);
  wall_cand_pos_.resize(nw);
  std::vector<std::uint8_t> cand(ns * nw, 0);
  for (std::size_t w = 0; w < nw; ++w) {
    wall_cand_[w].clear();
    wall_cand_pos_[w] = W.geometry[w].point;
    if (!W.active[w]) continue;
    for (std::size_t i = 0; i < ns; ++i)
      if (W.contact(w, S.position[i], S.radius[i] + inflate).touching) {
        wall_cand_[w].push_back(static_cast<std::uint32_t>(i));
        cand[i * nw + w] = 1;
      }
  }
  for (std::size_t slot = 0; slot < ns * nw; ++slot)
    if (wtouch_[slot] && !cand[slot]) {  // cannot happen with a valid skin; keep the state clean
      wtouch_[slot] = 0;
      wt_[slot] = TangentialState{};
    }
}

bool Solver::walls_moved_past_half_skin() const {
  const auto& W = sys_.walls;
  const double lim2 = 0.25 * nlist_.skin() * nlist_.skin();
  for (std::size_t w = 0; w < W.size(); ++w)
    if (W.active[w] && (W.geometry[w].point - wall_cand_pos_[w]).squaredNorm() > lim2) return true;
  return false;
}

void Solver::cache_pair_masses() {
  // sqrt(m*) of every listed pair (the dashpots scale with it); body masses never change.
  const auto first = nlist_.first(), second = nlist_.second();
  const auto& B = sys_.spheres.body;
  const auto& inv = sys_.bodies.inv_mass;
  pair_sqrt_mstar_.resize(nlist_.size());
  for (std::size_t k = 0; k < nlist_.size(); ++k) {
    const double inv_sum = inv[B[first[k]]] + inv[B[second[k]]];
    pair_sqrt_mstar_[k] = inv_sum > 0 ? std::sqrt(1.0 / inv_sum) : 0.0;
  }
}

template <bool Clumps, bool Tangential, bool Rolling, bool HertzMindlin, bool Fused>
void Solver::pair_forces() {
  const auto first = nlist_.first(), second = nlist_.second();
  const long np = static_cast<long>(nlist_.size());
  const auto& S = sys_.spheres;
  const auto& bodies = sys_.bodies;
  const double dt = sys_.dt;
  // Fused: one thread computes and accumulates in pair order. Otherwise threads store each
  // pair's result in its slot and accumulate_pairs() adds them in the same pair order, so both
  // give the same bits.
#pragma omp parallel for schedule(static) num_threads(opt_.threads) if (!Fused)
  for (long kk = 0; kk < np; ++kk) {
    const std::size_t k = static_cast<std::size_t>(kk);
    const std::uint32_t i = first[k], j = second[k];
    const V3 d = S.position[i] - S.position[j];
    const double dist2 = d.squaredNorm();
    const double ri = S.radius[i], rj = S.radius[j], rs = ri + rj;
    if (dist2 >= rs * rs) {
      if (touching_[k]) {  // separation: the contact and its history end
        touching_[k] = 0;
        pn_[k] = NormalState{};
        if constexpr (Tangential) pt_[k] = TangentialState{};
        pfn_[k] = 0;
        pfhys_[k] = 0;
      }
      continue;
    }
    touching_[k] = 1;
    const double dist = std::sqrt(dist2);
    const V3 n = d * (1.0 / dist);  // from j to i
    const double delta = rs - dist;
    const std::uint32_t bi = Clumps ? S.body[i] : i, bj = Clumps ? S.body[j] : j;
    // Levers from the body centres to the contact point (the middle of the overlap). For
    // spheres they are -ai n and +aj n, which folds both spin terms into one cross product.
    V3 li, lj, vrel;
    double ai = 0, aj = 0;
    if constexpr (Clumps) {
      const V3 c = S.position[j] + (rj - 0.5 * delta) * n;
      li = c - bodies.position[bi];
      lj = c - bodies.position[bj];
      vrel = (vpred_[bi] + wpred_[bi].cross(li)) - (vpred_[bj] + wpred_[bj].cross(lj));
    } else {
      ai = ri - 0.5 * delta;
      aj = rj - 0.5 * delta;
      vrel = (vpred_[bi] - vpred_[bj]) - (ai * wpred_[bi] + aj * wpred_[bj]).cross(n);
    }
    const PairLaw& law = sys_.law(S.type[i], S.type[j]);
    ContactKinematics kin;
    kin.normal = n;
    kin.v_rel = vrel;
    kin.delta = delta;
    kin.sqrt_m_star = pair_sqrt_mstar_[k];
    if constexpr (HertzMindlin) {  // SPEC §4 between two particles: R* and m* of this pair
      kin.m_star = kin.sqrt_m_star * kin.sqrt_m_star;
      kin.R_star = ri * rj / rs;
    }
    kin.dt = dt;
    TangentialState no_spring;
    const ContactForce cf = contact_force<Tangential, true, HertzMindlin>(
        law, kin, pn_[k], Tangential ? pt_[k] : no_spring);
    const V3& F = cf.force;
    V3 ti, tj;
    if constexpr (Clumps) {
      ti = li.cross(F);
      tj = -lj.cross(F);
    } else {
      const V3 c = n.cross(F);
      ti = -ai * c;
      tj = -aj * c;
    }
    if constexpr (Rolling) {
      if (law.mu_r > 0) {
        const double Ri = Clumps ? li.norm() : ai, Rj = Clumps ? lj.norm() : aj;
        ti += rolling_couple(law, cf, Ri, bodies.omega[bi], roll_stop_[bi]);
        tj += rolling_couple(law, cf, Rj, bodies.omega[bj], roll_stop_[bj]);
      }
    }
    pfn_[k] = cf.f_n;
    pfhys_[k] = cf.f_hys;
    if constexpr (Fused) {
      force_[bi] += F;
      force_[bj] -= F;
      torque_[bi] += ti;
      torque_[bj] += tj;
    } else {
      pf_[k] = F;
      pti_[k] = ti;
      ptj_[k] = tj;
    }
  }
}

void Solver::accumulate_pairs() {
  // Owner-computes: thread t adds the contributions to the bodies of its range, scanning the
  // pairs in order, so every body sums its contacts in pair order whatever the thread count.
  const auto first = nlist_.first(), second = nlist_.second();
  const auto& B = sys_.spheres.body;
  const std::size_t np = nlist_.size(), nb = sys_.bodies.size();
  const int T = opt_.threads;
#pragma omp parallel num_threads(T)
  {
#ifdef _OPENMP
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
#else
    const int t = 0, nt = 1;
#endif
    const std::size_t lo = nb * static_cast<std::size_t>(t) / static_cast<std::size_t>(nt);
    const std::size_t hi = nb * static_cast<std::size_t>(t + 1) / static_cast<std::size_t>(nt);
    for (std::size_t k = 0; k < np; ++k) {
      if (!touching_[k]) continue;
      const std::uint32_t bi = B[first[k]], bj = B[second[k]];
      if (bi >= lo && bi < hi) {
        force_[bi] += pf_[k];
        torque_[bi] += pti_[k];
      }
      if (bj >= lo && bj < hi) {
        force_[bj] -= pf_[k];
        torque_[bj] += ptj_[k];
      }
    }
  }
}

namespace {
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

void Solver::wall_forces(bool parallel) {
  auto& W = sys_.walls;
  const std::size_t nw = W.size();
  W.begin_step();
  if (nw == 0) return;
  const auto& S = sys_.spheres;
  const auto& bodies = sys_.bodies;
  const double dt = sys_.dt;
  const bool clumps = feat_.clumps;
  for (std::size_t w = 0; w < nw; ++w) {
    if (!W.active[w]) continue;
    const auto& cand = wall_cand_[w];
    const long nc = static_cast<long>(cand.size());
    const WallLaw& law = W.law[w];
#pragma omp parallel for schedule(static)                                                          \
    num_threads(opt_.threads) if (parallel && nc >= opt_.min_parallel)
    for (long cc = 0; cc < nc; ++cc) {
      const std::size_t s = cand[static_cast<std::size_t>(cc)];
      const std::uint32_t b = S.body[s];
      const std::size_t slot = s * nw + w;
      if (surely_apart(W.geometry[w], S.position[s], S.radius[s])) {
        if (wtouch_[slot]) {
          wtouch_[slot] = 0;
          wt_[slot] = TangentialState{};
        }
        continue;
      }
      const WallContact c = W.contact(w, S.position[s], S.radius[s]);
      if (!c.touching) {
        if (wtouch_[slot]) {
          wtouch_[slot] = 0;
          wt_[slot] = TangentialState{};
        }
        continue;
      }
      wtouch_[slot] = 1;
      const V3 lever = S.position[s] - bodies.position[b];
      const V3 v_centre = vpred_[b] + wpred_[b].cross(lever);
      // Rolling: the arm is the distance from the contact point to the body's centre of mass
      // (r - delta for a lone sphere), the cap the torque that stops the body's spin in one step.
      double arm = 0;
      if (law.mu_r > 0)
        arm = clumps ? (lever - (S.radius[s] - c.delta) * c.normal).norm() : S.radius[s] - c.delta;
      const WallForce f =
          wall_contact_force(law, bodies.mass[b], S.radius[s], c, v_centre, wpred_[b], wt_[slot],
                             dt, arm, roll_stop_.empty() ? 0.0 : roll_stop_[b], &bodies.omega[b]);
      const V3& F = f.force;
      const V3& Tq = f.torque;
      const double fn = f.f_n;
      wf_[slot] = F;
      wtq_[slot] = Tq + lever.cross(F);
      wfn_[slot] = fn;
    }
  }
  // Bodies and wall loads take the wall contacts wall by wall, in sphere order, serially:
  // independent of the thread count.
  for (std::size_t w = 0; w < nw; ++w) {
    if (!W.active[w]) continue;
    for (const std::uint32_t s : wall_cand_[w]) {
      const std::size_t slot = s * nw + w;
      if (!wtouch_[slot]) continue;
      force_[S.body[s]] += wf_[slot];
      torque_[S.body[s]] += wtq_[slot];
      W.load[w].add(-wf_[slot], wfn_[slot]);
    }
  }
}

void Solver::compute_forces() {
  // Predicted velocities for the dashpots: v(t+dt/2) + dt/2 F(t)/m.
  const auto& bodies = sys_.bodies;
  const double h = 0.5 * sys_.dt;
  const bool iso = sys_.rotation == RotationMode::isotropic;
  const long nb = static_cast<long>(bodies.size());
#pragma omp parallel for schedule(static)                                                          \
    num_threads(opt_.threads) if (opt_.threads > 1 && nb >= opt_.min_parallel)
  for (long bb = 0; bb < nb; ++bb) {
    const std::size_t b = static_cast<std::size_t>(bb);
    vpred_[b] = bodies.velocity[b] + (h * bodies.inv_mass[b]) * force_[b];
    wpred_[b] =
        iso ? V3(bodies.omega[b] + (h * bodies.inv_inertia[b].x()) * torque_[b]) : bodies.omega[b];
    force_[b] = std::isfinite(bodies.mass[b]) ? V3(bodies.mass[b] * sys_.gravity) : V3::Zero();
    torque_[b].setZero();
    // Rolling: the torque that stops the spin in one step (the no-reversal cap, SPEC §3).
    if (!roll_stop_.empty())
      roll_stop_[b] =
          iso ? rolling_stop_torque(bodies.inertia[b].x(), bodies.omega[b].norm(), sys_.dt)
              : rolling_stop_torque_rigid(
                    bodies.inv_inertia[b].cwiseProduct(bodies.angular_momentum_body[b]),
                    bodies.inv_inertia[b], sys_.dt);
  }
  const bool parallel = opt_.threads > 1 && static_cast<long>(nlist_.size()) >= opt_.min_parallel;
  if (parallel) {
    (this->*pair_stored_)();
    accumulate_pairs();
  } else {
    (this->*pair_fused_)();
  }
  wall_forces(opt_.threads > 1);
}

void Solver::step() {
  auto& b = sys_.bodies;
  verlet_first_half(b, force_, torque_, sys_.dt, sys_.rotation);
  sys_.walls.step_motion(sys_.dt);
  refresh_positions();
  if (rebuild_if_needed(false) || walls_moved_past_half_skin()) build_wall_candidates();
  compute_forces();
  verlet_second_half(b, force_, torque_, sys_.dt, sys_.rotation);
  time_ += sys_.dt;
  ++steps_;
  if (opt_.finite_check_every > 0 && steps_ % opt_.finite_check_every == 0) check_finite();
}

std::size_t Solver::sphere_contacts() const {
  std::size_t c = 0;
  for (std::uint8_t t : touching_)
    c += t;
  return c;
}

std::size_t Solver::body_contacts() const {
  // distinct body pairs with at least one touching sphere pair; pairs are sorted by sphere key,
  // so collect body keys and count unique ones.
  std::vector<std::uint64_t> keys;
  const auto first = nlist_.first(), second = nlist_.second();
  const auto& S = sys_.spheres;
  for (std::size_t k = 0; k < nlist_.size(); ++k) {
    if (!touching_[k]) continue;
    keys.push_back(pair_key(S.body[first[k]], S.body[second[k]]));
  }
  std::sort(keys.begin(), keys.end());
  return static_cast<std::size_t>(std::unique(keys.begin(), keys.end()) - keys.begin());
}

double Solver::kinetic_energy() const {
  return ref::kinetic_energy(sys_.bodies, sys_.rotation);
}

double Solver::potential_energy(double z_datum) const {
  const double g = sys_.gravity.norm();
  if (g == 0) return 0;
  const V3 up = -sys_.gravity / g;
  double e = 0;
  for (std::size_t b = 0; b < sys_.bodies.size(); ++b)
    if (std::isfinite(sys_.bodies.mass[b]))
      e += sys_.bodies.mass[b] * g * (up.dot(sys_.bodies.position[b]) - z_datum);
  return e;
}

void Solver::tensile_contacts(std::size_t& count, double& mean_magnitude) const {
  count = 0;
  double sum = 0;
  for (double f : pfn_)
    if (f < 0) {
      ++count;
      sum -= f;
    }
  mean_magnitude = count ? sum / static_cast<double>(count) : 0.0;
}

}  // namespace demkit::ref
