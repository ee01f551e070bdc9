// The reference step of SPEC §5 (solver.hpp): predict, pairs, walls, gather, kick, on the
// passes of engine/ (body_pass.hpp, pair_pass.hpp, wall_pass.hpp) and the threads of a Team.
#include "reference/solver/solver.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>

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

Solver::Solver(DemSystem system, SolverOptions opt) {
  s_.sys = std::move(system);
  s_.opt = opt;
  DemSystem& sys = s_.sys;
  auto& S = sys.spheres;
  const std::size_t ns = S.size(), nb = sys.bodies.size();
  if (!(sys.dt > 0)) throw std::invalid_argument("Solver: dt must be > 0");
  if (sys.pair_law.size() != static_cast<std::size_t>(sys.types * sys.types))
    throw std::invalid_argument("Solver: pair_law must hold types x types laws");
  for (std::size_t s = 0; s < ns; ++s)
    if (S.body[s] >= nb || S.type[s] >= sys.types || !(S.radius[s] > 0))
      throw std::invalid_argument("Solver: sphere " + std::to_string(s) +
                                  " has a bad body, type or radius");
  if (sys.walls.law.size() != sys.walls.size())
    throw std::invalid_argument("Solver: one wall law per wall");
  if (s_.opt.threads < 1) s_.opt.threads = 1;
  // A -0 component of g becomes +0 (x + 0.0), so that no force sum starts at -0: the parallel
  // gather relies on "sum + (+0) == sum" bit for bit (PairPass::gather).
  sys.gravity += Eigen::Vector3d::Zero();

  Features& feat = s_.feat;
  feat.clumps = detect_clumps(sys);
  if (feat.clumps) sys.rotation = RotationMode::rigid;
  for (const PairLaw& l : sys.pair_law) {
    feat.tangential = feat.tangential || l.tangential;
    feat.rolling = feat.rolling || l.mu_r > 0;
    if (l.kind == LawKind::hertz_mindlin) {
      feat.hertz_mindlin = true;
      continue;
    }
    feat.adhesion = feat.adhesion || l.eepa.f0 < 0 || l.eepa.kadh > 0;
  }
  feat.walls = sys.walls.size() > 0;
  // The passes for this scene, chosen once: the pair kernel (one specialisation, or the batched
  // kernel's width), the wall pass's and the body passes' widths.
  walls_.setup(s_);
  pairs_.select(s_);
  bodies_.select(s_, pairs_.simd());

  double dmin = std::numeric_limits<double>::infinity();
  for (double r : S.radius)
    dmin = std::min(dmin, 2 * r);
  s_.nlist.set_skin(s_.opt.skin >= 0 ? s_.opt.skin : (ns ? 0.1 * dmin : 0.0));
  s_.nlist.reserve(ns, 8 * ns);

  const std::size_t nw = sys.walls.size();
  s_.wall_history.assign(ns * nw);
  // The pairs' history is sized by the first build; no spring where no law has a tangential force.
  s_.pair_history.enable<history::Spring>(feat.tangential || s_.opt.generic_kernel);
  s_.force.assign(nb, V3::Zero());
  s_.torque.assign(nb, V3::Zero());
  s_.vpred.assign(nb, V3::Zero());
  s_.wpred.assign(nb, V3::Zero());
  bool wall_rolling = false;
  for (const WallLaw& l : sys.walls.law)
    wall_rolling = wall_rolling || l.mu_r > 0;
  if (feat.rolling || wall_rolling || s_.opt.generic_kernel) s_.roll_stop.assign(nb, 0.0);

  team_.reset(s_.opt.threads);
  bodies_.refresh_positions(s_, 0, ns);
  rebuild_lists(true);
  compute_forces();
}

void Solver::rebuild_lists(bool neighbours) {
  // One thread: the neighbour list (and the contact history carried over) when `neighbours`,
  // then the per-wall candidate lists.
  if (neighbours) {
    auto& S = s_.sys.spheres;
    s_.nlist.build(S.position, S.radius, S.body);
    s_.hmap.match(s_.nlist.previous_keys(), s_.nlist.keys());
    s_.pair_history.carry(s_.hmap);
    pairs_.after_build(s_, team_);
  }
  walls_.build_candidates(s_);
}

void Solver::gather_contacts(bool fused, BodyRange r, bool all_loads) {
  // Every body of r adds its pair contacts in pair order (already done by the fused kernel and
  // by owner mode), then its wall contacts wall by wall in sphere order: independent of the
  // thread count.
  if (!fused) pairs_.gather(s_, r);
  walls_.gather(s_, team_, r, all_loads);
}

void Solver::compute_forces() {
  const BodyRange all{0, s_.sys.bodies.size()};
  bodies_.predict(s_, all);
  s_.sys.walls.begin_step();
  pairs_.compute(s_, team_, true);
  walls_.compute(s_, team_);
  gather_contacts(true, all, true);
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
  //      the next step's phase 1, defer_kick); the other threads' wall loads
  // Team::sync() is a barrier on several threads, nothing on one.
  SolverState& s = s_;
  const double dt = s.sys.dt;
  BodyRange bodies = team_.bodies(s.sys.bodies.size());  // again after a rebuild (the cut)
  // 1. Sphere scenes: the sphere centres and the skin test in the same pass (sphere s is body s),
  // with no barrier between drift and skin test.
  team_.note_moved(bodies_.advance(s, bodies, kick_first));
  team_.single_nowait([&s, dt] {
    s.sys.walls.step_motion(dt);
    s.sys.walls.begin_step();
  });
  team_.sync();
  // 2. Other scenes: the sphere centres of this thread's share of the spheres.
  if (!bodies_.spheres_fast_path(s)) {
    team_.note_moved(bodies_.place_spheres(s, Team::share(s.sys.spheres.size())));
    team_.sync();
  }
  const bool moved = team_.anyone_moved();
  // 3. A non-finite position (a diverging run) is not handed to the list builders: the step ends
  // here and step() stops the run with a NumericalError naming step, body and contact.
  if (moved || walls_.moved_past_half_skin(s)) {
    team_.single([&] {
      diverged_ = first_nonfinite_sphere() < s.sys.spheres.size();
      if (!diverged_) rebuild_lists(moved);
    });
    if (diverged_) return;
    bodies = team_.bodies(s.sys.bodies.size());
  }
  // 4. Contact forces at t + dt: pairs, then walls.
  pairs_.compute(s, team_, fused);
  walls_.compute(s, team_);
  const bool relay = walls_.relays(pairs_.owner_mode());
  walls_.loads_first(s, team_, relay);
  if (!relay) team_.sync();
  // 5. Gather into the bodies, second half-kick.
  gather_contacts(fused || pairs_.owner_mode(), bodies, Team::slot().size == 1);
  if (!defer_kick) bodies_.kick(s, bodies);
  walls_.loads_rest(s, team_, relay);
}

void Solver::recut_bodies(const std::vector<double>& busy) {
  pairs_.rebalance(s_, team_, busy, 0);
}

bool Solver::team_step() const {
  const long big = static_cast<long>(std::max(s_.nlist.size(), s_.sys.bodies.size()));
  return s_.opt.threads > 1 && big >= s_.opt.min_parallel;
}

bool Solver::defers_kick(bool more, std::uint64_t steps_after) const {
  // The second half-kick waits for the next step's sphere pass only inside run(), and not on a
  // step whose state the finite check reads.
  const std::uint64_t every = s_.opt.finite_check_every;
  return more && bodies_.spheres_fast_path(s_) && !(every > 0 && steps_after % every == 0);
}

void Solver::step(bool more) {
  const bool defer = defers_kick(more, steps_ + 1);
  if (team_step()) {
    pairs_.refresh_mirrors(s_);
#pragma omp parallel num_threads(s_.opt.threads) proc_bind(close)
    step_team(false, kick_pending_, defer);
  } else {
    step_team(true, kick_pending_, defer);
  }
  // A diverged step ends before its forces (step_team): no kick is left over.
  kick_pending_ = defer && !diverged_;
  time_ += s_.sys.dt;
  ++steps_;
  const std::uint64_t every = s_.opt.finite_check_every;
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
  // engine/team_barrier.hpp), each step what step() does: the same bits. Thread 0 keeps the
  // clock and runs the finite check (the others wait at a barrier); the team leaves early when
  // a rebuild makes the scene too small for threads (team_step) or the step diverged. Owner
  // mode: every rebalance_every steps thread 0 moves the cut of the bodies toward equal busy
  // times (the window's time less its waits, PairPass::rebalance) while the others wait; the
  // same bits.
  const std::uint64_t start = steps_, every = s_.opt.finite_check_every;
  std::uint64_t done = 0;
  std::exception_ptr error;
  pairs_.refresh_mirrors(s_);
#pragma omp parallel num_threads(s_.opt.threads) proc_bind(close)
  {
    const auto [me, team] = Team::slot();
    const bool master = me == 0;
    team_.open_window();
    const std::uint64_t every_cut = s_.opt.rebalance_every;
    bool kick_first = kick_pending_;  // read by all before thread 0 writes it (after a barrier)
    for (std::uint64_t s = 0; s < steps; ++s) {
      const std::uint64_t after = start + s + 1;
      const bool defer = defers_kick(s + 1 < steps, after);
      step_team(false, kick_first, defer);
      kick_first = defer && !diverged_;
      // The window ends on the same step on every thread (s is the team's).
      const bool cut =
          every_cut > 0 && (s + 1) % every_cut == 0 && pairs_.owner_mode() && !diverged_;
      if (cut) team_.close_window();
      team_.wait();  // every thread's part of the step is done
      // Read by every thread between this barrier and the next step's list rebuild, the only
      // writer of diverged_ and of the list: the same values on all.
      const bool check = diverged_ || (every > 0 && after % every == 0);
      const bool leave = diverged_ || s + 1 == steps || !team_step();
      if (master) {
        kick_pending_ = kick_first;
        time_ += s_.sys.dt;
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
      if (check) team_.wait();  // the check reads every body: none moves on before it ends
      if (leave || (check && error)) break;
      if (cut) {
        // A dead band of 1 / 400 of the bodies: a smaller move is within the times' noise.
        if (master) pairs_.rebalance(s_, team_, team_.busy(team), s_.sys.bodies.size() / 400);
        team_.wait_uncounted();  // the new cut and lists before anyone's next step
        team_.open_window();
      }
    }
  }
  if (error) std::rethrow_exception(error);
  return done;
}

std::size_t Solver::sphere_contacts() const {
  std::size_t c = 0;
  for (std::uint8_t t : s_.pair_history.get<history::Touching>())
    c += t;
  return c;
}

std::size_t Solver::body_contacts() const {
  // distinct body pairs with at least one touching sphere pair; pairs are sorted by sphere key,
  // so collect body keys and count unique ones.
  std::vector<std::uint64_t> keys;
  const auto first = s_.nlist.first(), second = s_.nlist.second();
  const auto& S = s_.sys.spheres;
  const auto& touching = s_.pair_history.get<history::Touching>();
  for (std::size_t k = 0; k < s_.nlist.size(); ++k) {
    if (!touching[k]) continue;
    keys.push_back(pair_key(S.body[first[k]], S.body[second[k]]));
  }
  std::sort(keys.begin(), keys.end());
  return static_cast<std::size_t>(std::unique(keys.begin(), keys.end()) - keys.begin());
}

double Solver::kinetic_energy() const {
  return ref::kinetic_energy(s_.sys.bodies, s_.sys.rotation);
}

double Solver::potential_energy(double z_datum) const {
  const DemSystem& sys = s_.sys;
  const double g = sys.gravity.norm();
  if (g == 0) return 0;
  const V3 up = -sys.gravity / g;
  double e = 0;
  for (std::size_t b = 0; b < sys.bodies.size(); ++b)
    if (std::isfinite(sys.bodies.mass[b]))
      e += sys.bodies.mass[b] * g * (up.dot(sys.bodies.position[b]) - z_datum);
  return e;
}

void Solver::tensile_contacts(std::size_t& count, double& mean_magnitude) const {
  count = 0;
  double sum = 0;
  for (double f : s_.pair_history.get<history::NormalForce>())
    if (f < 0) {
      ++count;
      sum -= f;
    }
  mean_magnitude = count ? sum / static_cast<double>(count) : 0.0;
}

}  // namespace demkit::ref
