#include "cases/lib/probes.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <utility>

#include "cases/lib/registry.hpp"
#include "cases/lib/scene_view.hpp"

namespace demkit::cases {
namespace {

using input::InputError;
using input::ObjectReader;
using ref::scene::SceneRun;
using namespace scene_view;
constexpr double kNegInf = -std::numeric_limits<double>::infinity();

// ---- two bodies, or a body and a wall -------------------------------------------------------

class BetweenProbe : public Probe {
public:
  BetweenProbe(ObjectReader& r, const Scene& s) : t_(between_of(r, s)) {}
  void start(const SceneRun& run) override {
    const auto& sys = run.system();
    sa_ = spheres_of(sys, t_.a);
    if (!t_.wall) sb_ = spheres_of(sys, t_.b);
    ap_ = approach(sys, t_);
  }

protected:
  // The largest overlap of a sphere of A with B (0 when apart).
  double overlap(const ref::DemSystem& sys) const {
    const auto& S = sys.spheres;
    double best = 0;
    for (auto i : sa_) {
      if (t_.wall) {
        const auto c = sys.walls.contact(t_.w, S.position[i], S.radius[i]);
        if (c.touching) best = std::max(best, c.delta);
      } else {
        for (auto j : sb_)
          best = std::max(best, S.radius[i] + S.radius[j] - (S.position[i] - S.position[j]).norm());
      }
    }
    return best;
  }

  Between t_;
  std::vector<std::uint32_t> sa_, sb_;
  Approach ap_{V3::UnitX(), 0};
};

// (v_A - v_B).n at the end / -v0
class Restitution : public BetweenProbe {
public:
  using BetweenProbe::BetweenProbe;
  double value(const SceneRun& run) const override {
    const auto& sys = run.system();
    const V3 vb = t_.wall ? V3(sys.walls.velocity[t_.w]) : V3(sys.bodies.velocity[t_.b]);
    return (sys.bodies.velocity[t_.a] - vb).dot(ap_.n) / ap_.v0;
  }
};

// steps with A and B touching x dt
class ContactTime : public BetweenProbe {
public:
  using BetweenProbe::BetweenProbe;
  void observe(const SceneRun& run) override {
    if (overlap(run.system()) > 0) ++touching_;
  }
  double value(const SceneRun& run) const override {
    return static_cast<double>(touching_) * run.system().dt;
  }

private:
  std::uint64_t touching_ = 0;
};

// largest sphere overlap between A and B (geometric)
class MaxOverlap : public BetweenProbe {
public:
  using BetweenProbe::BetweenProbe;
  void observe(const SceneRun& run) override {
    const double d = overlap(run.system());
    if (d > 0) best_ = std::max(best_, d);
  }
  double value(const SceneRun&) const override { return best_; }

private:
  double best_ = kNegInf;
};

// largest contact force on A along n
class MaxNormalForce : public BetweenProbe {
public:
  using BetweenProbe::BetweenProbe;
  void observe(const SceneRun& run) override {
    best_ = std::max(best_, run.contact_force(t_.a).dot(ap_.n));
  }
  double value(const SceneRun&) const override { return best_; }

private:
  double best_ = kNegInf;
};

// ---- one body -------------------------------------------------------------------------------

const V3& body_vector(const ref::BodyArrays& B, std::uint32_t b, const std::string& of) {
  return of == "velocity" ? B.velocity[b] : of == "omega" ? B.omega[b] : B.position[b];
}

// value at the end, projected
class Final : public Probe {
public:
  Final(ObjectReader& r, const Scene& s) : body_(body_of(r, "body", s)), of_(r.string("of")) {
    if (of_ != "velocity" && of_ != "omega" && of_ != "position")
      r.fail("of", "must be velocity, omega or position");
    along_ = unit_vector(r, "along");
  }
  double value(const SceneRun& run) const override {
    return body_vector(run.system().bodies, body_, of_).dot(along_);
  }

private:
  std::uint32_t body_;
  std::string of_;
  V3 along_;
};

// end / start, projected
class FinalRatio : public Probe {
public:
  FinalRatio(ObjectReader& r, const Scene& s) : body_(body_of(r, "body", s)), of_(r.string("of")) {
    if (of_ != "velocity" && of_ != "omega") r.fail("of", "must be velocity or omega");
    along_ = unit_vector(r, "along");
  }
  void start(const SceneRun& run) override {
    init_ = body_vector(run.system().bodies, body_, of_).dot(along_);
  }
  double value(const SceneRun& run) const override {
    return body_vector(run.system().bodies, body_, of_).dot(along_) / init_;
  }

private:
  std::uint32_t body_;
  std::string of_;
  V3 along_;
  double init_ = 0;
};

// A one-sphere body's surface point at -R normal: its velocity v_c.
class SurfacePointProbe : public Probe {
public:
  SurfacePointProbe(ObjectReader& r, const Scene& s) : body_(body_of(r, "body", s)) {
    normal_ = unit_vector(r, "normal");
    tangent_ = unit_vector(r, "tangent");
    if (spheres_of(s.system, body_).size() != 1)
      r.fail("body", "rebound_angle and slip_beta need a one-sphere body");
  }

protected:
  V3 contact_velocity(const ref::DemSystem& sys) const {
    const double R = sphere_radius(sys, body_);
    return sys.bodies.velocity[body_] + sys.bodies.omega[body_].cross(-R * normal_);
  }
  std::uint32_t body_;
  V3 normal_, tangent_;
};

// atan2(v_c.t, v_c.n) in degrees at the end
class ReboundAngle : public SurfacePointProbe {
public:
  using SurfacePointProbe::SurfacePointProbe;
  double value(const SceneRun& run) const override {
    const V3 vc = contact_velocity(run.system());
    return std::atan2(vc.dot(tangent_), vc.dot(normal_)) * 180 / std::numbers::pi;
  }
};

// Chung & Ooi's beta = -final / initial tangential velocity of the surface point
class SlipBeta : public SurfacePointProbe {
public:
  using SurfacePointProbe::SurfacePointProbe;
  void start(const SceneRun& run) override {
    init_ = contact_velocity(run.system()).dot(tangent_);
    if (!(std::abs(init_) > 0))
      throw InputError(
          "slip_beta: the contact point of the body has no initial tangential velocity");
  }
  double value(const SceneRun& run) const override {
    return -contact_velocity(run.system()).dot(tangent_) / init_;
  }

private:
  double init_ = 0;
};

// overlap of the body's spheres with the wall at the end (max)
class Overlap : public Probe {
public:
  Overlap(ObjectReader& r, const Scene& s)
      : body_(body_of(r, "body", s)), wall_(wall_of(r, "wall", s)) {}
  void start(const SceneRun& run) override { spheres_ = spheres_of(run.system(), body_); }
  double value(const SceneRun& run) const override {
    const auto& sys = run.system();
    double d = 0;
    for (auto i : spheres_) {
      const auto c = sys.walls.contact(wall_, sys.spheres.position[i], sys.spheres.radius[i]);
      if (c.touching) d = std::max(d, c.delta);
    }
    return d;
  }

private:
  std::uint32_t body_;
  std::size_t wall_;
  std::vector<std::uint32_t> spheres_;
};

// A window [from, to] of the run.
struct Window {
  double from = 0, to = 0;
  explicit Window(ObjectReader& r) : from(r.number("from")), to(r.number("to")) {
    if (!(to > from && from >= 0)) r.fail("to", "must be > from >= 0");
  }
  void check_end(const Scene& s, const std::string& where) const {
    const double end = s.dt_info.dt * static_cast<double>(s.steps);
    if (to > end * (1 + 1e-9))
      throw InputError(where + ": the window ends after the run (" + num(end) + " s)");
  }
  // The first step at or after time x (within half a step).
  static bool reached(double t, double x, double dt) { return t >= x - 0.5 * dt; }
};

// (v(to) - v(from)).along / (to - from)
class Acceleration : public Probe {
public:
  Acceleration(ObjectReader& r, const Scene& s)
      : body_(body_of(r, "body", s)), along_(unit_vector(r, "along")), w_(r) {}
  void validate(const Scene& s, const std::string& where) const override { w_.check_end(s, where); }
  void observe(const SceneRun& run) override {
    const double t = run.solver().time(), dt = run.system().dt;
    const double v = run.system().bodies.velocity[body_].dot(along_);
    if (!have_from_ && Window::reached(t, w_.from, dt)) {
      have_from_ = true;
      t_from_ = t;
      v_from_ = v;
    }
    if (!have_to_ && Window::reached(t, w_.to, dt)) {
      have_to_ = true;
      t_to_ = t;
      v_to_ = v;
    }
  }
  double value(const SceneRun&) const override {
    return have_from_ && have_to_ ? (v_to_ - v_from_) / (t_to_ - t_from_) : kNaN;
  }

private:
  std::uint32_t body_;
  V3 along_;
  Window w_;
  bool have_from_ = false, have_to_ = false;
  double t_from_ = 0, v_from_ = 0, t_to_ = 0, v_to_ = 0;
};

// mean normal load over the steps in [from, to]
class MeanWallLoad : public Probe {
public:
  MeanWallLoad(ObjectReader& r, const Scene& s) : wall_(wall_of(r, "wall", s)), w_(r) {}
  void validate(const Scene& s, const std::string& where) const override { w_.check_end(s, where); }
  void observe(const SceneRun& run) override {
    const double t = run.solver().time(), dt = run.system().dt;
    if (Window::reached(t, w_.from, dt) && t <= w_.to + 0.5 * dt) {
      sum_ += run.system().walls.normal_load(wall_);
      ++count_;
    }
  }
  double value(const SceneRun&) const override {
    return count_ ? sum_ / static_cast<double>(count_) : kNaN;
  }

private:
  std::size_t wall_;
  Window w_;
  double sum_ = 0;
  std::uint64_t count_ = 0;
};

// normal load at the end
class WallLoad : public Probe {
public:
  WallLoad(ObjectReader& r, const Scene& s) : wall_(wall_of(r, "wall", s)) {}
  double value(const SceneRun& run) const override { return run.system().walls.normal_load(wall_); }

private:
  std::size_t wall_;
};

// The largest contact force on a body along a direction, and when (fixed bodies too).
class MaxForceOn : public Probe {
public:
  MaxForceOn(ObjectReader& r, const Scene& s, bool want_time)
      : body_(body_of(r, "body", s)), along_(unit_vector(r, "along")), want_time_(want_time) {}
  void observe(const SceneRun& run) override {
    const double f = run.contact_force(body_).dot(along_);
    if (f > best_) {
      best_ = f;
      t_best_ = run.solver().time();
    }
  }
  double value(const SceneRun&) const override { return want_time_ ? t_best_ : best_; }

private:
  std::uint32_t body_;
  V3 along_;
  bool want_time_;
  double best_ = kNegInf, t_best_ = 0;
};

// ---- the whole system -----------------------------------------------------------------------

double energy(const SceneRun& run) {
  return run.solver().kinetic_energy() + run.solver().potential_energy();
}

V3 angular_momentum(const SceneRun& run) {
  const auto& sys = run.system();
  const auto& B = sys.bodies;
  V3 L = V3::Zero();
  for (std::size_t b = 0; b < B.size(); ++b) {
    if (!std::isfinite(B.mass[b])) continue;
    L += B.mass[b] * B.position[b].cross(B.velocity[b]) +
         ref::angular_momentum_world(B, b, sys.rotation);
  }
  return L;
}

// max over steps of a drift measure
class Drift : public Probe {
public:
  double value(const SceneRun&) const override { return best_; }

protected:
  double best_ = kNegInf;
};

// max over steps |E(t) - E(0)| / |E(0)|, E = kinetic + gravity
class EnergyDrift : public Drift {
public:
  void start(const SceneRun& run) override { e0_ = energy(run); }
  void observe(const SceneRun& run) override {
    best_ = std::max(best_, std::abs(energy(run) - e0_) / std::abs(e0_));
  }

private:
  double e0_ = 0;
};

// max over steps |L(t) - L(0)| / |L(0)|, L about the origin
class AngularMomentumDrift : public Drift {
public:
  void start(const SceneRun& run) override { L0_ = angular_momentum(run); }
  void observe(const SceneRun& run) override {
    best_ = std::max(best_, (angular_momentum(run) - L0_).norm() / L0_.norm());
  }

private:
  V3 L0_ = V3::Zero();
};

// max over steps and bodies ||q| - 1|
class QuaternionNormDrift : public Drift {
public:
  void observe(const SceneRun& run) override {
    const auto& B = run.system().bodies;
    for (std::size_t b = 0; b < B.size(); ++b)
      if (std::isfinite(B.mass[b])) best_ = std::max(best_, std::abs(B.orientation[b].norm() - 1));
  }
};

// Z = 2 N_pairs / N over the free bodies at time `at` (end if omitted)
class Coordination : public Probe {
public:
  explicit Coordination(ObjectReader& r) : at_(r.number_or("at", -1)) {}
  void observe(const SceneRun& run) override {
    if (at_ >= 0 && !have_ && Window::reached(run.solver().time(), at_, run.system().dt)) {
      have_ = true;
      z_ = run.coordination().z();
    }
  }
  double value(const SceneRun& run) const override {
    return at_ >= 0 ? (have_ ? z_ : kNaN) : run.coordination().z();
  }

private:
  double at_;
  bool have_ = false;
  double z_ = 0;
};

// KE / PE at the end
class KineticToPotential : public Probe {
public:
  double value(const SceneRun& run) const override {
    return run.solver().kinetic_energy() / run.solver().potential_energy();
  }
};

// ---- the registry ---------------------------------------------------------------------------

using Factory = Registry<Probe, ObjectReader&, const Scene&>::Factory;

template <class P> Factory plain() {
  return [](ObjectReader&, const Scene&) { return std::make_unique<P>(); };
}
template <class P> Factory with_scene() {
  return [](ObjectReader& r, const Scene& s) { return std::make_unique<P>(r, s); };
}

const auto& registry() {
  static const Registry<Probe, ObjectReader&, const Scene&> r = {
      {"restitution", with_scene<Restitution>()},
      {"contact_time", with_scene<ContactTime>()},
      {"max_overlap", with_scene<MaxOverlap>()},
      {"max_normal_force", with_scene<MaxNormalForce>()},
      {"final", with_scene<Final>()},
      {"final_ratio", with_scene<FinalRatio>()},
      {"rebound_angle", with_scene<ReboundAngle>()},
      {"slip_beta", with_scene<SlipBeta>()},
      {"overlap", with_scene<Overlap>()},
      {"acceleration", with_scene<Acceleration>()},
      {"energy_drift", plain<EnergyDrift>()},
      {"angular_momentum_drift", plain<AngularMomentumDrift>()},
      {"quaternion_norm_drift", plain<QuaternionNormDrift>()},
      {"mean_wall_load", with_scene<MeanWallLoad>()},
      {"wall_load", with_scene<WallLoad>()},
      {"max_force_on",
       [](ObjectReader& r, const Scene& s) { return std::make_unique<MaxForceOn>(r, s, false); }},
      {"time_of_max_force_on",
       [](ObjectReader& r, const Scene& s) { return std::make_unique<MaxForceOn>(r, s, true); }},
      {"coordination",
       [](ObjectReader& r, const Scene&) { return std::make_unique<Coordination>(r); }},
      {"kinetic_to_potential", plain<KineticToPotential>()},
  };
  return r;
}

}  // namespace

std::unique_ptr<Probe> make_probe(const nlohmann::json& j, const Scene& s,
                                  const std::string& where) {
  if (!j.is_object() || j.size() != 1)
    throw InputError(where + ": must be an object with exactly one probe kind");
  const std::string k = j.begin().key();
  ObjectReader r(j.begin().value(), where + "." + k);
  const Factory* make = registry().find(k);
  if (!make) throw InputError(where + ": unknown probe \"" + k + "\"");
  auto p = (*make)(r, s);
  r.finish();
  p->validate(s, where);
  return p;
}

std::vector<std::string> probe_kinds() {
  return registry().kinds();
}

}  // namespace demkit::cases
