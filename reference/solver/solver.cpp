#include "reference/solver/solver.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>

#include "reference/contact/law.hpp"
#include "reference/contact/rolling.hpp"
#include "reference/contact/vec3.hpp"
#include "reference/solver/balance.hpp"
#include "reference/solver/share.hpp"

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
  // A -0 component of g becomes +0 (x + 0.0), so that no force sum starts at -0: the parallel
  // gather relies on "sum + (+0) == sum" bit for bit (gather_contacts).
  sys_.gravity += Eigen::Vector3d::Zero();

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
  wall_history_.assign(ns * nw);
  // The pairs' history is sized by the first build; no spring where no law has a tangential force.
  pair_history_.enable<history::Spring>(feat_.tangential || opt_.generic_kernel);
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
  wall_cand_flag_.assign(ns * nw, 0);
  if (feat_.clumps) {  // per body, its spheres in ascending order
    body_sphere_start_.assign(nb + 1, 0);
    for (std::size_t s = 0; s < ns; ++s)
      ++body_sphere_start_[S.body[s] + 1];
    for (std::size_t b = 0; b < nb; ++b)
      body_sphere_start_[b + 1] += body_sphere_start_[b];
    body_sphere_.resize(ns);
    std::vector<std::uint32_t> fill(body_sphere_start_.begin(), body_sphere_start_.end() - 1);
    for (std::size_t s = 0; s < ns; ++s)
      body_sphere_[fill[S.body[s]]++] = static_cast<std::uint32_t>(s);
  }

  // Spheres numbered body by body (always for sphere scenes): a thread's bodies own one
  // contiguous range of spheres, which wall_share() uses.
  spheres_in_body_order_ = std::is_sorted(S.body.begin(), S.body.end());
  moved_by_thread_.assign(static_cast<std::size_t>(opt_.threads), 0);
  barrier_.reset(static_cast<std::size_t>(std::max(opt_.threads, 1)));
  load_relay_.reset(static_cast<std::size_t>(std::max(opt_.threads, 1)));
  team_clock_.assign(static_cast<std::size_t>(std::max(opt_.threads, 1)), TeamClock{});
  refresh_positions(0, ns);
  rebuild_lists(true);
  compute_forces();
}

void Solver::refresh_positions(std::size_t lo, std::size_t hi) {
  auto& S = sys_.spheres;
  if (!feat_.clumps) {
    for (std::size_t s = lo; s < hi; ++s)
      S.position[s] = sys_.bodies.position[s];
    return;
  }
  const std::span<Eigen::Vector3d> out(S.position);
  sphere_world_positions(sys_.bodies, std::span(S.body).subspan(lo, hi - lo),
                         std::span(S.offset).subspan(lo, hi - lo), out.subspan(lo, hi - lo),
                         sys_.rotation);
}

void Solver::rebuild_lists(bool neighbours) {
  // One thread: the neighbour list (and the contact history carried over) when `neighbours`,
  // then the per-wall candidate lists.
  if (neighbours) {
    auto& S = sys_.spheres;
    nlist_.build(S.position, S.radius, S.body);
    hmap_.match(nlist_.previous_keys(), nlist_.keys());
    pair_history_.carry(hmap_);
    after_neighbor_build();
  }
  build_wall_candidates();
}

void Solver::after_neighbor_build() {
  const std::size_t np = nlist_.size();
  // Pair slots start at +0 and a pair's slots are set back to +0 when it separates, so the
  // parallel gather adds every listed pair without a touching test (gather_contacts).
  pf_.assign(np, V3::Zero());
  pti_.assign(np, V3::Zero());
  ptj_.assign(np, V3::Zero());
  cache_pair_masses();
  if (opt_.threads < 2) return;
  build_owner_lists();
  if (owner_mode_) return;  // no per-body pair lists needed
  // Per body, its pairs in pair order (k << 1 | side), for the parallel gather.
  const auto first = nlist_.first(), second = nlist_.second();
  const auto& B = sys_.spheres.body;
  const std::size_t nb = sys_.bodies.size();
  body_pair_start_.assign(nb + 1, 0);
  for (std::size_t k = 0; k < np; ++k) {
    ++body_pair_start_[B[first[k]] + 1];
    ++body_pair_start_[B[second[k]] + 1];
  }
  for (std::size_t b = 0; b < nb; ++b)
    body_pair_start_[b + 1] += body_pair_start_[b];
  body_pair_.resize(2 * np);
  // Fill with running offsets kept in body_pair_start_[b] (shifted back afterwards).
  for (std::size_t k = 0; k < np; ++k) {
    const auto key = static_cast<std::uint32_t>(k << 1);
    body_pair_[body_pair_start_[B[first[k]]]++] = key;
    body_pair_[body_pair_start_[B[second[k]]]++] = key | 1u;
  }
  for (std::size_t b = nb; b > 0; --b)
    body_pair_start_[b] = body_pair_start_[b - 1];
  body_pair_start_[0] = 0;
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
  std::vector<std::uint8_t>& cand = wall_cand_flag_;  // kept between builds (no allocation)
  std::fill(cand.begin(), cand.end(), std::uint8_t{0});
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
    if (!cand[slot]) end_wall_contact(slot);  // cannot happen with a valid skin; keep it clean
}

bool Solver::walls_moved_past_half_skin() const {
  const auto& W = sys_.walls;
  const double lim2 = 0.25 * nlist_.skin() * nlist_.skin();
  for (std::size_t w = 0; w < W.size(); ++w)
    if (W.active[w] && (W.geometry[w].point - wall_cand_pos_[w]).squaredNorm() > lim2) return true;
  return false;
}

void Solver::predict(BodyRange r) {
  // Predicted velocities for the dashpots: v(t+dt/2) + dt/2 F(t)/m; then the force buffers start
  // the new evaluation with gravity.
  const auto& bodies = sys_.bodies;
  const double h = 0.5 * sys_.dt;
  const bool iso = sys_.rotation == RotationMode::isotropic;
  for (std::size_t b = r.begin; b < r.end; ++b) {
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
}

void Solver::compute_forces() {
  const BodyRange all{0, sys_.bodies.size()};
  predict(all);
  sys_.walls.begin_step();
  (this->*pair_fused_)();
  wall_forces();
  gather_contacts(true, all, true);
}

template <class Wait> void Solver::count_wait(Wait&& wait) {
  const std::uint64_t t0 = team_ticks();
  wait();
  team_clock_[team_slot().me].waited += team_ticks() - t0;
}

void Solver::step_team(bool fused, bool kick_first, bool defer_kick) {
  // Run by every thread of the team (or by the one thread when fused). Phases and barriers:
  //   1. own bodies: first half-kick and drift, dashpot prediction, force = gravity;
  //      one thread: wall motion (stop conditions on the loads at t), wall loads cleared
  //   2. own spheres: world positions, displacement since the neighbour build
  //   3. one thread, only when needed: neighbour list + history, wall candidate lists
  //   4. own pairs and own share of every wall's candidates: contact forces into slots;
  //      thread 0: the wall loads of its own candidates
  //   5. own bodies: gather the contacts, second half-kick (sphere scenes inside run(): left to
  //      the next step's phase 1, defer_kick); last thread: the other threads' wall loads
  // The barriers are TeamBarrier's (no system call); the rebuild's single keeps OpenMP's.
  auto& B = sys_.bodies;
  const double dt = sys_.dt;
  BodyRange bodies = body_share();  // again after a rebuild, which may move the cut
  const auto [me, team] = team_slot();
  const auto sync = [this, team = team] {
    if (team > 1) team_wait();
  };
  int moved = 0;
  if (spheres_fast_path()) {
    // Sphere s is body s and both shares are the same: no barrier between drift and skin test.
    moved_by_thread_[me] = advance_spheres(bodies, kick_first);
#pragma omp single nowait
    {
      sys_.walls.step_motion(dt);
      sys_.walls.begin_step();
    }
    sync();
    for (std::size_t t = 0; t < team; ++t)
      moved |= moved_by_thread_[t];
  } else {
    if (rigid_fast_path()) {
      advance_rigid(bodies);
    } else {
      verlet_first_half(B, force_, torque_, dt, sys_.rotation, 1, bodies);
      predict(bodies);
    }
#pragma omp single nowait
    {
      sys_.walls.step_motion(dt);
      sys_.walls.begin_step();
      moved_ = 0;
    }
    sync();
    const BodyRange spheres = share(sys_.spheres.size());
    const bool past =
        rigid_fast_path()
            ? place_clump_spheres(spheres.begin, spheres.end)
            : (refresh_positions(spheres.begin, spheres.end),
               nlist_.needs_rebuild(sys_.spheres.position, spheres.begin, spheres.end));
    if (past) {
#pragma omp atomic write
      moved_ = 1;
    }
    sync();
#pragma omp atomic read
    moved = moved_;
  }
  if (moved || walls_moved_past_half_skin()) {
    // A non-finite position (a diverging run) is not handed to the list builders: the step ends
    // here and step() stops the run with a NumericalError naming step, body and contact.
    // The rebuild is one thread's: for the cut (run_team) it is waiting time on every thread.
    count_wait([&] {
#pragma omp single
      {
        diverged_ = first_nonfinite_sphere() < sys_.spheres.size();
        if (!diverged_) rebuild_lists(moved != 0);
      }
    });
    if (diverged_) return;
    bodies = body_share();
  }
  if (fused) {
    (this->*pair_fused_)();
  } else if (owner_mode_) {
    (this->*pair_owner_)();
  } else {
    (this->*pair_stored_)();
  }
  wall_forces();
  // Wall loads, one sum per wall in sphere order: one thread, in the gather. Several: when each
  // thread's gather reads only what it wrote itself (owner mode, and its wall slots are those of
  // its own spheres), thread after thread along a relay, with no barrier before the gathers —
  // thread 0 at once (its slots are in its cache), thread t after its gather once thread t - 1
  // has passed. Otherwise thread 0 adds its own before the barrier, the last thread the rest
  // after it.
  const bool relay = team > 1 && owner_mode_ && spheres_in_body_order_;
  if (me == 0 && team > 1) {
    add_wall_loads(0, 1, team);
    if (relay) load_relay_.pass(0);
  }
  if (!relay) sync();
  gather_contacts(fused || owner_mode_, bodies, team == 1);
  if (spheres_fast_path()) {
    if (!defer_kick) kick_spheres(bodies);
  } else if (rigid_fast_path()) {
    kick_rigid(bodies);
  } else {
    verlet_second_half(B, force_, torque_, dt, sys_.rotation, bodies);
  }
  if (relay && me > 0) {
    count_wait([this, me = me] { load_relay_.wait_turn(me); });
    add_wall_loads(me, me + 1, team);
    load_relay_.pass(me);
  } else if (team > 1 && me == team - 1) {
    add_wall_loads(1, team, team);
  }
}

void Solver::team_wait() {
  count_wait([this] { barrier_.wait(); });
}

void Solver::recut_bodies(const std::vector<double>& busy) {
  if (owner_mode_) move_cut(recut(body_cut_, busy, 0));
}

void Solver::move_cut(const std::vector<std::size_t>& next) {
  // Between steps, owner mode. The owner lists again (and the shared pairs' copies, from the
  // state between steps); a cut that would share more than a quarter of the pairs is not taken:
  // the stored slots it would fall back to need the per-body pair lists, which only a neighbour
  // build makes.
  if (next == body_cut_) return;
  const std::vector<std::size_t> old = body_cut_;
  body_cut_ = next;
  build_owner_lists();
  if (owner_mode_) return;
  body_cut_ = old;
  build_owner_lists();
}

bool Solver::team_step() const {
  const long big = static_cast<long>(std::max(nlist_.size(), sys_.bodies.size()));
  return opt_.threads > 1 && big >= opt_.min_parallel;
}

bool Solver::defers_kick(bool more, std::uint64_t steps_after) const {
  // The second half-kick waits for the next step's sphere pass only inside run(), and not on a
  // step whose state the finite check reads.
  const std::uint64_t every = opt_.finite_check_every;
  return more && spheres_fast_path() && !(every > 0 && steps_after % every == 0);
}

void Solver::step(bool more) {
  const bool defer = defers_kick(more, steps_ + 1);
  if (team_step()) {
    refresh_mirrors();
#pragma omp parallel num_threads(opt_.threads) proc_bind(close)
    step_team(false, kick_pending_, defer);
  } else {
    step_team(true, kick_pending_, defer);
  }
  // A diverged step ends before its forces (step_team): no kick is left over.
  kick_pending_ = defer && !diverged_;
  time_ += sys_.dt;
  ++steps_;
  const std::uint64_t every = opt_.finite_check_every;
  if (diverged_ || (every > 0 && steps_ % every == 0)) check_finite();
}

void Solver::run(std::uint64_t steps) {
  for (std::uint64_t done = 0; done < steps;) {
    if (steps - done > 1 && team_step()) {
      done += run_team(steps - done);
    } else {
      step(done + 1 < steps);
      ++done;
    }
  }
}

std::uint64_t Solver::run_team(std::uint64_t steps) {
  // Up to `steps` steps in one parallel region (a region's start and end are system calls, see
  // team_barrier.hpp), each step what step() does: the same bits. Thread 0 keeps the clock and
  // runs the finite check (the others wait at a barrier); the team leaves early when a rebuild
  // makes the scene too small for threads (team_step) or the step diverged. Owner mode: every
  // rebalance_every steps thread 0 moves the cut of the bodies toward equal busy times (the
  // window's time less its waits, balance.hpp) while the others wait; the same bits.
  const std::uint64_t start = steps_, every = opt_.finite_check_every;
  std::uint64_t done = 0;
  std::exception_ptr error;
  refresh_mirrors();
#pragma omp parallel num_threads(opt_.threads) proc_bind(close)
  {
    const auto [me, team] = team_slot();
    const bool master = me == 0;
    TeamClock& clock = team_clock_[me];
    clock.start = team_ticks();
    clock.waited = 0;
    const std::uint64_t every_cut = opt_.rebalance_every;
    bool kick_first = kick_pending_;  // read by all before thread 0 writes it (after a barrier)
    for (std::uint64_t s = 0; s < steps; ++s) {
      const std::uint64_t after = start + s + 1;
      const bool defer = defers_kick(s + 1 < steps, after);
      step_team(false, kick_first, defer);
      kick_first = defer && !diverged_;
      // The window ends on the same step on every thread (s is the team's).
      const bool cut = every_cut > 0 && (s + 1) % every_cut == 0 && owner_mode_ && !diverged_;
      if (cut)
        clock.busy =
            static_cast<double>(team_ticks() - clock.start) - static_cast<double>(clock.waited);
      team_wait();  // every thread's part of the step is done
      // Read by every thread between this barrier and the next step's list rebuild, the only
      // writer of diverged_ and of the list: the same values on all.
      const bool check = diverged_ || (every > 0 && after % every == 0);
      const bool leave = diverged_ || s + 1 == steps || !team_step();
      if (master) {
        kick_pending_ = kick_first;
        time_ += sys_.dt;
        ++steps_;
        done = s + 1;
        if (check) {
          try {
            check_finite();
          } catch (...) {
            error = std::current_exception();
          }
        }
      }
      if (check) team_wait();  // the check reads every body: none moves on before it ends
      if (leave || (check && error)) break;
      if (cut) {
        if (master) {
          std::vector<double> busy(team);
          for (std::size_t t = 0; t < team; ++t)
            busy[t] = team_clock_[t].busy;
          // A dead band of 1 / 400 of the bodies: a smaller move is within the times' noise.
          move_cut(recut(body_cut_, busy, sys_.bodies.size() / 400));
        }
        barrier_.wait();  // the new cut and lists before anyone's next step
        clock.start = team_ticks();
        clock.waited = 0;
      }
    }
  }
  if (error) std::rethrow_exception(error);
  return done;
}

std::size_t Solver::sphere_contacts() const {
  std::size_t c = 0;
  for (std::uint8_t t : pair_history_.get<history::Touching>())
    c += t;
  return c;
}

std::size_t Solver::body_contacts() const {
  // distinct body pairs with at least one touching sphere pair; pairs are sorted by sphere key,
  // so collect body keys and count unique ones.
  std::vector<std::uint64_t> keys;
  const auto first = nlist_.first(), second = nlist_.second();
  const auto& S = sys_.spheres;
  const auto& touching = pair_history_.get<history::Touching>();
  for (std::size_t k = 0; k < nlist_.size(); ++k) {
    if (!touching[k]) continue;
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
  for (double f : pair_history_.get<history::NormalForce>())
    if (f < 0) {
      ++count;
      sum -= f;
    }
  mean_magnitude = count ? sum / static_cast<double>(count) : 0.0;
}

}  // namespace demkit::ref
