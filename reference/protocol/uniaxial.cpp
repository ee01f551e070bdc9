#include "reference/protocol/uniaxial.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <istream>
#include <limits>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "reference/io/text.hpp"

namespace demkit::ref::protocol {
namespace {

using V3 = Eigen::Vector3d;
constexpr std::uint64_t kStateMagic = 0x3258414955ull;  // "UIAX2" (UIAX1 had no balance ring)
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fmt(double x) {  // 4 significant digits
  return io::with_digits(x, 4);
}

}  // namespace

const char* to_string(Stage s) {
  constexpr std::array<const char*, 5> names{"fill", "loading", "unloading", "relax", "unconfined"};
  static_assert(names.size() == static_cast<std::size_t>(Stage::unconfined) + 1);
  const auto i = static_cast<std::size_t>(s);
  return i < names.size() ? names[i] : "?";
}

UniaxialTest::UniaxialTest(const UniaxialParams& p, std::uint64_t seed, Hooks hooks)
    : p_(p), seed_(seed), hooks_(std::move(hooks)) {
  DemSystem sys = build_uniaxial_system(p_, seed_, layout_);
  SolverOptions o;
  o.threads = p_.threads;
  solver_ = std::make_unique<Solver>(std::move(sys), o);
  every_ = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::llround(p_.stages.sample_interval / layout_.dt.dt)));
  bal_ring_.resize(std::max<std::size_t>(
      1, static_cast<std::size_t>(std::llround(p_.stages.balance_window / layout_.dt.dt))));
  rules_.solid_volume = layout_.solid_volume;
  rules_.area = layout_.area;
  rules_.eta_f_stress = p_.stages.eta_f_stress;
  rules_.eta_f_stress_alt = p_.stages.eta_f_stress_alt;
  rules_.rumpf_diameter = p_.stages.rumpf_diameter;
}

UniaxialTest::~UniaxialTest() = default;

double UniaxialTest::sigma_a() const {
  return solver_->system().walls.normal_load(layout_.top) / layout_.area;
}
double UniaxialTest::platen_z() const {
  return solver_->system().walls.position(layout_.top).z();
}
double UniaxialTest::highest_sphere_top() const {
  const auto& sp = solver_->system().spheres;
  double top = 0;
  for (std::size_t i = 0; i < sp.size(); ++i)
    top = std::max(top, sp.position[i].z() + sp.radius[i]);
  return top;
}
double UniaxialTest::porosity(double H) const {
  return protocol::porosity(layout_.solid_volume, layout_.area, H);
}

double UniaxialTest::inertial_number(double speed) const {
  const double s = sigma_a();
  if (!(s >= p_.stages.inertial_min_stress)) return 0.0;
  return speed / platen_z() * p_.particle_diameter / std::sqrt(s / p_.density);
}

CurveRow UniaxialTest::sample(Stage st, double eps_a, double inertial) const {
  const Solver& S = *solver_;
  const WallSet& W = S.system().walls;
  CurveRow r;
  r.stage = st;
  r.t = S.time();
  r.step = S.steps();
  r.H = load_.platen_placed ? platen_z() : kNaN;
  r.eps_a = eps_a;
  r.sigma_a = load_.platen_placed ? sigma_a() : 0.0;
  r.eta = load_.platen_placed ? porosity(r.H) : kNaN;
  r.Z = 2.0 * static_cast<double>(S.body_contacts()) / static_cast<double>(p_.particles);
  std::size_t n = 0;
  S.tensile_contacts(n, r.f_at);
  r.tensile = static_cast<double>(n);
  r.F_top = W.normal_load(layout_.top);
  r.F_bottom = W.normal_load(layout_.bottom);
  r.F_side = W.active[layout_.mould] ? -W.load[layout_.mould].force.z() : 0.0;
  r.ke = S.kinetic_energy();
  r.pe = S.potential_energy();
  r.inertial = inertial;
  return r;
}

void UniaxialTest::emit(const CurveRow& r) {
  rows_.push_back(r);
  if (r.stage == Stage::unconfined) unconfined_.row(r.t, r.Z, r.f_at);
  if (hooks_.row) hooks_.row(r);
}

std::pair<double, double> UniaxialTest::balance_terms() const {
  const WallSet& W = solver_->system().walls;
  const double top = W.normal_load(layout_.top), bottom = W.normal_load(layout_.bottom);
  const double side = W.active[layout_.mould] ? -W.load[layout_.mould].force.z() : 0.0;
  return {top + layout_.weight - bottom - side, std::max(top + layout_.weight, bottom)};
}

void UniaxialTest::emit_stage_end(Stage s, double eps_a) {
  // The stage's last step, unless the sampling has just written it (a step on the row grid):
  // each step once, so no two rows are 0 s apart.
  if (rows_.empty() || rows_.back().step != solver_->steps()) emit(sample(s, eps_a, 0));
}

void UniaxialTest::record_balance() {
  const std::pair<double, double> x = balance_terms();
  if (bal_count_ == bal_ring_.size()) {
    bal_num_ -= bal_ring_[bal_next_].first;
    bal_scale_ -= bal_ring_[bal_next_].second;
  } else {
    ++bal_count_;
  }
  bal_ring_[bal_next_] = x;
  bal_num_ += x.first;
  bal_scale_ += x.second;
  bal_next_ = (bal_next_ + 1) % bal_ring_.size();
  if (bal_next_ == 0) {  // re-sum once per window against the drift of the running sums
    bal_num_ = bal_scale_ = 0;
    for (std::size_t k = 0; k < bal_count_; ++k) {
      bal_num_ += bal_ring_[k].first;
      bal_scale_ += bal_ring_[k].second;
    }
  }
}

bool UniaxialTest::balance_holds() const {
  // check_balance()'s residual of the ring: (num / n) / (scale / n), once the ring is full.
  return bal_count_ == bal_ring_.size() &&
         std::abs(bal_num_ / bal_scale_) <= p_.stages.balance_rel_tol;
}

void UniaxialTest::check_balance(const std::string& moment, double num, double scale, std::size_t n,
                                 double t_end, bool moving_allowed) {
  if (n == 0) return;
  BalanceCheck c;
  c.moment = moment;
  c.t = t_end;
  c.scale = scale / static_cast<double>(n);
  c.residual = num / static_cast<double>(n) / c.scale;
  c.pass = std::abs(c.residual) <= p_.stages.balance_rel_tol;
  if (!c.pass && moving_allowed) {
    const double pe = solver_->potential_energy();
    c.ke_pe = pe > 0 ? solver_->kinetic_energy() / pe : kNaN;
    c.quasi_static = !(c.ke_pe >= p_.stages.settle_ke_pe);  // NaN (nothing above z = 0): fail
  }
  checks_.push_back(c);
  if (!c.pass && c.quasi_static)
    throw RunFailure("uniaxial self-check: vertical force balance fails at " + moment +
                     " (t = " + fmt(t_end) + " s, seed " + std::to_string(seed_) +
                     "): F_top + W - F_bottom - F_side = " + fmt(c.residual * 100) + " % of " +
                     fmt(c.scale) + " N (tolerance " + fmt(p_.stages.balance_rel_tol * 100) +
                     " %, mean over " + std::to_string(n) + " steps)");
}

void UniaxialTest::advance(Stage s, std::uint64_t& stage_steps, double t0) {
  solver_->step();
  record_balance();
  ++stage_steps;
  if (hooks_.progress && stage_steps % 5000 == 0)
    hooks_.progress(s, solver_->time() - t0, stage_steps);
}

FillResult UniaxialTest::fill() {
  Solver& S = *solver_;
  const auto& st = p_.stages;
  const double dt = layout_.dt.dt, t0 = S.time();
  const std::uint64_t check =
      std::max<std::uint64_t>(1, std::llround(st.settle_check_interval / dt));
  std::deque<std::array<double, 3>> window;  // (t, Z, KE/PE)
  double settled_since = kNaN;               // fill time of the first settled check in a row
  rows_.clear();
  FillResult f;
  std::uint64_t n = 0;
  for (;;) {
    advance(Stage::fill, n, t0);
    if (n % check) continue;
    CurveRow r = sample(Stage::fill, kNaN, 0);
    emit(r);
    const double t = S.time() - t0;
    f.ke_pe = r.pe > 0 ? r.ke / r.pe : kNaN;
    window.push_back({t, r.Z, f.ke_pe});
    while (window.front()[0] < t - st.settle_window - 0.5 * dt)
      window.pop_front();
    double zmin = r.Z, zmax = r.Z, ke_pe_max = 0;
    for (const auto& w : window) {
      zmin = std::min(zmin, w[1]);
      zmax = std::max(zmax, w[1]);
      ke_pe_max = std::max(ke_pe_max, w[2]);  // NaN-free: pe > 0 once anything is above z = 0
    }
    f.z_change = r.Z > 0 ? (zmax - zmin) / r.Z : kNaN;
    f.Z = r.Z;
    // [choice] KE/PE must stay below the limit at every check of the window, not only now: a
    // cohesive fill lands as one plug that bounces on the bottom for several periods with its
    // contacts (Z) frozen, and KE passes near zero at every turning point (seen: KE/PE = 1e-5 at
    // t = 0.18 s while the floor load still swung between 0.9 and 1.4 W).
    const bool settled = t >= st.settle_window && r.Z > 0 && ke_pe_max < st.settle_ke_pe &&
                         f.z_change < st.settle_z_change;
    if (!settled) {
      settled_since = kNaN;
    } else {
      if (std::isnan(settled_since)) settled_since = t;
      // The force balance too (fill_balance_wait, uniaxial_params.hpp), at most that long.
      if (balance_holds() || t - settled_since >= st.fill_balance_wait - 0.5 * dt) break;
    }
    if (t >= st.fill_max_time)
      throw RunFailure("uniaxial fill (seed " + std::to_string(seed_) + "): not settled within " +
                       fmt(st.fill_max_time) + " s (KE/PE = " + fmt(f.ke_pe) + ", Z change over " +
                       fmt(st.settle_window) + " s = " + fmt(f.z_change * 100) +
                       " %, Z = " + fmt(r.Z) + ")");
  }
  f.time = S.time() - t0;
  f.steps = n;
  check_balance("fill");
  // Stage 2 set-up: the top platen goes platen_gap above the highest sphere (it waited above the
  // mould, touching nothing; the solver relists the wall's candidates when it has moved).
  const double top = highest_sphere_top();
  f.highest = top;
  if (!(top + p_.geometry.platen_gap < layout_.mould_top))
    throw RunFailure("uniaxial fill: the settled bed reaches the mould top");
  S.system().walls.geometry[layout_.top].point = V3(0, 0, top + p_.geometry.platen_gap);
  load_.platen_placed = 1;
  if (hooks_.stage_end) hooks_.stage_end(Stage::fill, S);
  return f;
}

void UniaxialTest::load_to(double sigma1) {
  if (!load_.platen_placed) throw std::logic_error("UniaxialTest::load_to before fill()");
  if (sigma1 < load_.sigma1)
    throw std::invalid_argument("UniaxialTest::load_to: levels must ascend");
  Solver& S = *solver_;
  auto& W = S.system().walls;
  const auto& st = p_.stages;
  const double v = st.consolidation_speed;
  const std::vector<MotionSegment> down = {MotionSegment::forever(V3(0, 0, -v))};
  if (load_.sigma1 == 0) {
    W.set_program(layout_.top, down);
    rows_.clear();
  } else if (W.program[layout_.top] != down) {
    // Continuing after restore(): the checkpoint holds the platen's motion state (segment, its
    // start, velocity), not its program, which is the loading's; setting the program again would
    // restart the segment.
    W.program[layout_.top] = down;
  }
  load_.sigma1 = sigma1;
  const double t0 = S.time();
  std::uint64_t n = 0;
  for (;;) {
    advance(Stage::loading, n, t0);
    const double s = sigma_a(), H = platen_z();
    observe_loading(load_, rules_, s, H);
    const double I = inertial_number(v);
    load_.inertial_max = std::max(load_.inertial_max, I);
    const double eps = loading_strain(load_, H);
    const bool cross = crossed(load_, s, H, S.time());
    if (cross || S.steps() % every_ == 0) emit(sample(Stage::loading, eps, I));
    if (cross) break;
    if (load_.contact && H < 0.3 * load_.H_contact)
      throw RunFailure("uniaxial loading (seed " + std::to_string(seed_) +
                       "): sigma_a = " + fmt(s) + " Pa after 70 % strain; sigma1 = " + fmt(sigma1) +
                       " Pa not reached");
  }
  if (load_.inertial_max > st.inertial_limit)
    throw RunFailure("uniaxial self-check: inertial number " + fmt(load_.inertial_max) + " > " +
                     fmt(st.inertial_limit) + " during loading (seed " + std::to_string(seed_) +
                     ")");
  check_balance("sigma1");
  if (hooks_.stage_end) hooks_.stage_end(Stage::loading, S);
}

BranchResult UniaxialTest::branch() {
  if (load_.sigma1 == 0) throw std::logic_error("UniaxialTest::branch before load_to()");
  Solver& S = *solver_;
  auto& W = S.system().walls;
  const auto& st = p_.stages;
  BranchResult b;
  start_branch(b, load_);
  unconfined_ = PeakTracker{};
  double I_max = load_.inertial_max;
  const std::uint64_t step0 = S.steps();
  rows_.clear();

  // Stage 2, unloading: up until no sphere touches the platen.
  const double v = st.consolidation_speed;
  W.set_program(layout_.top, {MotionSegment::until_free(V3(0, 0, v))});
  double t0 = S.time();
  std::uint64_t n = 0;
  while (!W.program_done(layout_.top)) {
    advance(Stage::unloading, n, t0);
    const double I = inertial_number(v);
    I_max = std::max(I_max, I);
    if (S.steps() % every_ == 0)
      emit(sample(Stage::unloading, (load_.H_contact - platen_z()) / load_.H_contact, I));
    if (platen_z() > 2 * load_.H_sigma1)
      throw RunFailure("uniaxial unloading: the platen never left the sample");
  }
  end_unloading(b, rules_, platen_z());
  emit_stage_end(Stage::unloading, (load_.H_contact - b.H_c) / load_.H_contact);
  if (hooks_.stage_end) hooks_.stage_end(Stage::unloading, S);

  // Stage 3: the mould goes, the sample relaxes with the platen held, then unconfined compression.
  W.remove(layout_.mould);
  const std::uint64_t relax =
      static_cast<std::uint64_t>(std::llround(st.relax_time / layout_.dt.dt));
  // The relaxation's own balance window: its last relax_balance_window (at most the whole
  // relaxation), summed here; the ring keeps balance_window for the other moments.
  const std::uint64_t relax_window = std::min<std::uint64_t>(
      relax, static_cast<std::uint64_t>(std::llround(st.relax_balance_window / layout_.dt.dt)));
  double relax_num = 0, relax_scale = 0;
  t0 = S.time();
  n = 0;
  for (std::uint64_t k = 0; k < relax; ++k) {
    advance(Stage::relax, n, t0);
    if (k >= relax - relax_window) {
      const auto x = balance_terms();
      relax_num += x.first;
      relax_scale += x.second;
    }
    if (S.steps() % every_ == 0) emit(sample(Stage::relax, kNaN, 0));
  }
  emit_stage_end(Stage::relax, kNaN);
  check_balance("relax", relax_num, relax_scale, relax_window, S.time(), /*moving_allowed=*/true);
  if (hooks_.stage_end) hooks_.stage_end(Stage::relax, S);

  const double vu = st.unconfined_speed;
  W.set_program(layout_.top, {MotionSegment::forever(V3(0, 0, -vu))});
  t0 = S.time();
  n = 0;
  // The measurement (PeakTracker: contact, eps_a, the running peak) keeps the one peak; the stop
  // rules (UnconfinedStop) read it on every step in contact.
  PeakTracker& u = unconfined_;
  u.H0 = b.H_c;
  const bool& contact = u.contact;
  const double& eps = u.eps;
  UnconfinedStop rules({st.drop_fraction, st.post_peak_strain, st.max_strain, st.arm_strain});
  double peak_num = 0, peak_scale = 0;
  std::size_t peak_n = 0;
  // A sample whose top has fallen below half its consolidated height in the relaxation can only
  // end by the collapse rule below (the platen would travel half the height without a touch; a
  // resting heap does not rise): decided now, not after driving the platen through the gap
  // (about 1e6 steps per level for the paper-size cohesionless case).
  if (highest_sphere_top() < 0.5 * b.H_c) b.stop_reason = "collapsed";  // its state: relax's row
  while (b.stop_reason.empty()) {
    advance(Stage::unconfined, n, t0);
    const double s = sigma_a(), H = platen_z();
    const bool new_peak = u.observe(S.time(), H, s);
    const double I = inertial_number(vu);
    I_max = std::max(I_max, I);
    bool stop = false;
    if (contact) {
      b.stop_reason = rules.step(u, s);
      stop = !b.stop_reason.empty();
      if (new_peak) {
        peak_num = bal_num_;
        peak_scale = bal_scale_;
        peak_n = bal_count_;
      }
    } else if (b.H_c - H > 0.5 * b.H_c) {
      // half the sample height travelled without a touch: the unconfined sample has slumped
      // (a cohesionless powder): its unconfined strength is 0, no peak
      b.stop_reason = "collapsed";
      stop = true;
    }
    if (stop || S.steps() % every_ == 0) emit(sample(Stage::unconfined, eps, I));
    if (stop) break;
  }
  finish_branch(b, load_, u, rules_);
  b.inertial_number_max = I_max;
  b.steps = S.steps() - step0;
  check_balance("peak", peak_num, peak_scale, peak_n, b.t_peak);
  if (I_max > st.inertial_limit)
    throw RunFailure("uniaxial self-check: inertial number " + fmt(I_max) + " > " +
                     fmt(st.inertial_limit) + " (seed " + std::to_string(seed_) +
                     ", sigma1 = " + fmt(b.sigma1) + " Pa)");
  if (hooks_.stage_end) hooks_.stage_end(Stage::unconfined, S);
  return b;
}

void UniaxialTest::save(std::ostream& o) const {
  static_assert(std::is_trivially_copyable_v<LoadingState>);
  solver_->save_checkpoint(o);
  auto put = [&o](const auto& x) { o.write(reinterpret_cast<const char*>(&x), sizeof x); };
  put(kStateMagic);
  put(load_);
  // The balance window (ring, position, running sums): a run continued from the checkpoint makes
  // the same balance checks, to the bit, as the run that saved it.
  const std::uint64_t ring = bal_ring_.size(), next = bal_next_, count = bal_count_;
  put(ring);
  put(next);
  put(count);
  put(bal_num_);
  put(bal_scale_);
  o.write(reinterpret_cast<const char*>(bal_ring_.data()),
          static_cast<std::streamsize>(ring * sizeof(bal_ring_[0])));
  if (!o) throw std::runtime_error("uniaxial checkpoint: write failed");
}

void UniaxialTest::restore(std::istream& in) {
  solver_->load_checkpoint(in);
  auto get = [&in](auto& x) { in.read(reinterpret_cast<char*>(&x), sizeof x); };
  std::uint64_t magic = 0, ring = 0, next = 0, count = 0;
  LoadingState load{};
  double num = 0, scale = 0;
  get(magic);
  if (!in || magic != kStateMagic)
    throw std::runtime_error("uniaxial checkpoint: no protocol state (format UIAX2) after the "
                             "solver's");
  get(load);
  get(ring);
  get(next);
  get(count);
  get(num);
  get(scale);
  if (!in || ring != bal_ring_.size() || next >= ring || count > ring)
    throw std::runtime_error("uniaxial checkpoint: truncated protocol state, or a balance window "
                             "of another length (" +
                             std::to_string(ring) + " steps, this case has " +
                             std::to_string(bal_ring_.size()) + ")");
  std::vector<std::pair<double, double>> data(ring);
  in.read(reinterpret_cast<char*>(data.data()),
          static_cast<std::streamsize>(ring * sizeof(data[0])));
  if (!in) throw std::runtime_error("uniaxial checkpoint: truncated balance window");
  load_ = load;
  bal_ring_ = std::move(data);
  bal_next_ = next;
  bal_count_ = count;
  bal_num_ = num;
  bal_scale_ = scale;
  checks_.clear();
}

}  // namespace demkit::ref::protocol
