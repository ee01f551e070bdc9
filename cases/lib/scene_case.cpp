#include "cases/lib/scene_case.hpp"
#include "cases/lib/oblique_truth.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <functional>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>

#include "input/oracle_law.hpp"
#include "reference/scene/scene.hpp"
#include "cases/lib/case_file.hpp"
#include "cases/lib/runner.hpp"
#include "demkit/oracles/closed_forms.hpp"
#include "demkit/oracles/collision.hpp"
#include "reference/scene/scene.hpp"
#include "reference/scene/scene_run.hpp"
#include "input/law_block.hpp"

namespace demkit::cases {
namespace {

using nlohmann::json;
using input::InputError;
using input::ObjectReader;
using V3 = Eigen::Vector3d;
using ref::scene::Scene;
using ref::scene::SceneRun;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string num(double x, int digits = 4) {
  std::ostringstream o;
  o.precision(digits);
  o << x;
  return o.str();
}

V3 vec3(ObjectReader& r, const char* key) {
  const auto& v = r.value(key);
  if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
    r.fail(key, "must be an array of 3 numbers");
  const V3 x(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
  if (!(x.norm() > 0) || !x.allFinite()) r.fail(key, "must be a finite non-zero vector");
  return x.normalized();
}

// ---- the scene's bodies and walls, as the probes and truths see them -----------------------

struct Between {
  std::uint32_t a = 0;
  bool wall = false;
  std::uint32_t b = 0;  // body, when !wall
  std::size_t w = 0;    // wall, when wall
};

std::uint32_t body_ref(const json& j, const Scene& s, const std::string& where) {
  std::string name;
  if (j.is_string()) name = j.get<std::string>();
  else if (j.is_number_integer()) name = std::to_string(j.get<long long>());
  else throw InputError(where + ": must name a body (its name or index)");
  const auto b = s.find_body(name);
  if (!b) throw InputError(where + ": no body \"" + name + "\" in the scene");
  return *b;
}

std::uint32_t body_of(ObjectReader& r, const char* key, const Scene& s) {
  return body_ref(r.value(key), s, r.field(key));
}

std::size_t wall_of(ObjectReader& r, const char* key, const Scene& s) {
  const std::string n = r.string(key);
  const auto w = s.find_wall(n);
  if (!w) r.fail(key, "no wall \"" + n + "\" in the scene");
  return *w;
}

Between between_of(ObjectReader& r, const Scene& s, const char* key = "between") {
  const auto& a = r.value(key);
  if (!a.is_array() || a.size() != 2) r.fail(key, "must be [A, B] (bodies, or a body and \"wall:NAME\")");
  Between t;
  t.a = body_ref(a[0], s, r.field(key) + "[0]");
  if (a[1].is_string() && a[1].get<std::string>().rfind("wall:", 0) == 0) {
    const std::string n = a[1].get<std::string>().substr(5);
    const auto w = s.find_wall(n);
    if (!w) r.fail(key, "no wall \"" + n + "\" in the scene");
    const auto k = s.system.walls.geometry[*w].kind;
    if (k == ref::WallKind::cylinder_inside) r.fail(key, "collision probes need a plane or disk wall");
    t.wall = true;
    t.w = *w;
  } else {
    t.b = body_ref(a[1], s, r.field(key) + "[1]");
    if (t.b == t.a) r.fail(key, "A and B must differ");
  }
  return t;
}

std::vector<std::uint32_t> spheres_of(const ref::DemSystem& sys, std::uint32_t b) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t i = 0; i < sys.spheres.size(); ++i)
    if (sys.spheres.body[i] == b) out.push_back(i);
  return out;
}

// Unit normal from B to A at the start, and the approach speed -(vA - vB).n.
struct Approach {
  V3 n;
  double v0;
};
Approach approach(const ref::DemSystem& sys, const Between& t) {
  const auto& B = sys.bodies;
  Approach a;
  if (t.wall) {
    a.n = sys.walls.geometry[t.w].normal;
    a.v0 = -(B.velocity[t.a] - sys.walls.velocity[t.w]).dot(a.n);
  } else {
    a.n = (B.position[t.a] - B.position[t.b]).normalized();
    a.v0 = -(B.velocity[t.a] - B.velocity[t.b]).dot(a.n);
  }
  return a;
}

// ---- probes ---------------------------------------------------------------------------------

class Probe {
 public:
  enum class Kind {
    restitution, contact_time, max_overlap, max_normal_force, final_value, final_ratio, rebound_angle,
    slip_beta, overlap, acceleration, energy_drift, angular_momentum_drift, quaternion_norm_drift, mean_wall_load,
    wall_load, max_force_on, time_of_max_force_on, coordination, kinetic_to_potential
  };

  Probe(const json& j, const Scene& s, const std::string& where) {
    if (!j.is_object() || j.size() != 1) throw InputError(where + ": must be an object with exactly one probe kind");
    const std::string k = j.begin().key();
    ObjectReader r(j.begin().value(), where + "." + k);
    static const std::vector<std::pair<std::string, Kind>> kinds = {
        {"restitution", Kind::restitution}, {"contact_time", Kind::contact_time}, {"max_overlap", Kind::max_overlap},
        {"max_normal_force", Kind::max_normal_force}, {"final", Kind::final_value}, {"final_ratio", Kind::final_ratio},
        {"rebound_angle", Kind::rebound_angle}, {"slip_beta", Kind::slip_beta}, {"overlap", Kind::overlap}, {"acceleration", Kind::acceleration},
        {"energy_drift", Kind::energy_drift}, {"angular_momentum_drift", Kind::angular_momentum_drift},
        {"quaternion_norm_drift", Kind::quaternion_norm_drift}, {"mean_wall_load", Kind::mean_wall_load},
        {"wall_load", Kind::wall_load}, {"max_force_on", Kind::max_force_on},
        {"time_of_max_force_on", Kind::time_of_max_force_on}, {"coordination", Kind::coordination},
        {"kinetic_to_potential", Kind::kinetic_to_potential}};
    bool found = false;
    for (const auto& [n, kk] : kinds)
      if (n == k) {
        kind_ = kk;
        found = true;
      }
    if (!found) throw InputError(where + ": unknown probe \"" + k + "\"");
    switch (kind_) {
      case Kind::restitution:
      case Kind::contact_time:
      case Kind::max_overlap:
      case Kind::max_normal_force: between_ = between_of(r, s); break;
      case Kind::final_value:
      case Kind::final_ratio: {
        body_ = body_of(r, "body", s);
        of_ = r.string("of");
        if (of_ != "velocity" && of_ != "omega" && (of_ != "position" || kind_ == Kind::final_ratio))
          r.fail("of", kind_ == Kind::final_value ? "must be velocity, omega or position" : "must be velocity or omega");
        along_ = vec3(r, "along");
        break;
      }
      case Kind::rebound_angle:
      case Kind::slip_beta:
        body_ = body_of(r, "body", s);
        normal_ = vec3(r, "normal");
        tangent_ = vec3(r, "tangent");
        if (spheres_of(s.system, body_).size() != 1) r.fail("body", "rebound_angle and slip_beta need a one-sphere body");
        break;
      case Kind::overlap:
        body_ = body_of(r, "body", s);
        wall_ = wall_of(r, "wall", s);
        break;
      case Kind::acceleration:
        body_ = body_of(r, "body", s);
        along_ = vec3(r, "along");
        from_ = r.number("from");
        to_ = r.number("to");
        if (!(to_ > from_ && from_ >= 0)) r.fail("to", "must be > from >= 0");
        break;
      case Kind::mean_wall_load:
        wall_ = wall_of(r, "wall", s);
        from_ = r.number("from");
        to_ = r.number("to");
        if (!(to_ > from_ && from_ >= 0)) r.fail("to", "must be > from >= 0");
        break;
      case Kind::wall_load: wall_ = wall_of(r, "wall", s); break;
      case Kind::max_force_on:
      case Kind::time_of_max_force_on:
        body_ = body_of(r, "body", s);
        along_ = vec3(r, "along");
        break;
      case Kind::coordination:
        at_ = r.number_or("at", -1);
        break;
      default: break;
    }
    r.finish();
    if ((kind_ == Kind::acceleration || kind_ == Kind::mean_wall_load) && to_ > s.dt_info.dt * static_cast<double>(s.steps) * (1 + 1e-9))
      throw InputError(where + ": the window ends after the run (" + num(s.dt_info.dt * static_cast<double>(s.steps)) + " s)");
  }

  void start(const SceneRun& run) {
    const auto& sys = run.system();
    if (between_.a != between_.b || between_.wall) {
      sa_ = spheres_of(sys, between_.a);
      if (!between_.wall) sb_ = spheres_of(sys, between_.b);
      ap_ = approach(sys, between_);
    }
    const auto& B = sys.bodies;
    if (kind_ == Kind::final_ratio) init_ = (of_ == "velocity" ? B.velocity[body_] : B.omega[body_]).dot(along_);
    if (kind_ == Kind::energy_drift) e0_ = energy(run);
    if (kind_ == Kind::angular_momentum_drift) L0_ = angular_momentum(run);
    if (kind_ == Kind::overlap || kind_ == Kind::rebound_angle || kind_ == Kind::slip_beta) sa_ = spheres_of(sys, body_);
    if (kind_ == Kind::slip_beta) {
      init_ = contact_slip(sys);
      if (!(std::abs(init_) > 0)) throw InputError("slip_beta: the contact point of the body has no initial tangential velocity");
    }
    best_ = -std::numeric_limits<double>::infinity();
    observe(run);
  }

  void observe(const SceneRun& run) {
    const auto& sys = run.system();
    const double t = run.solver().time(), dt = sys.dt;
    switch (kind_) {
      case Kind::contact_time:
      case Kind::max_overlap: {
        const double d = overlap_between(sys);
        if (d > 0) {
          ++touching_;
          best_ = std::max(best_, d);
        }
        break;
      }
      case Kind::max_normal_force: best_ = std::max(best_, run.contact_force(between_.a).dot(ap_.n)); break;
      case Kind::acceleration: {
        const double v = sys.bodies.velocity[body_].dot(along_);
        if (!have_from_ && t >= from_ - 0.5 * dt) {
          have_from_ = true;
          t_from_ = t;
          v_from_ = v;
        }
        if (!have_to_ && t >= to_ - 0.5 * dt) {
          have_to_ = true;
          t_to_ = t;
          v_to_ = v;
        }
        break;
      }
      case Kind::energy_drift: best_ = std::max(best_, std::abs(energy(run) - e0_) / std::abs(e0_)); break;
      case Kind::angular_momentum_drift: best_ = std::max(best_, (angular_momentum(run) - L0_).norm() / L0_.norm()); break;
      case Kind::quaternion_norm_drift:
        for (std::size_t b = 0; b < sys.bodies.size(); ++b)
          if (std::isfinite(sys.bodies.mass[b])) best_ = std::max(best_, std::abs(sys.bodies.orientation[b].norm() - 1));
        break;
      case Kind::mean_wall_load:
        if (t >= from_ - 0.5 * dt && t <= to_ + 0.5 * dt) {
          sum_ += sys.walls.normal_load(wall_);
          ++count_;
        }
        break;
      case Kind::max_force_on:
      case Kind::time_of_max_force_on: {
        const double f = run.contact_force(body_).dot(along_);
        if (f > best_) {
          best_ = f;
          t_best_ = t;
        }
        break;
      }
      case Kind::coordination:
        if (at_ >= 0 && !have_from_ && t >= at_ - 0.5 * dt) {
          have_from_ = true;
          v_from_ = run.coordination().z();
        }
        break;
      default: break;
    }
  }

  double value(const SceneRun& run) const {
    const auto& sys = run.system();
    const auto& B = sys.bodies;
    switch (kind_) {
      case Kind::restitution: {
        const V3 vb = between_.wall ? V3(sys.walls.velocity[between_.w]) : V3(B.velocity[between_.b]);
        return (B.velocity[between_.a] - vb).dot(ap_.n) / ap_.v0;
      }
      case Kind::contact_time: return static_cast<double>(touching_) * sys.dt;
      case Kind::max_overlap:
      case Kind::max_normal_force:
      case Kind::energy_drift:
      case Kind::angular_momentum_drift:
      case Kind::quaternion_norm_drift:
      case Kind::max_force_on: return best_;
      case Kind::time_of_max_force_on: return t_best_;
      case Kind::final_value: {
        const V3& x = of_ == "velocity" ? B.velocity[body_] : of_ == "omega" ? B.omega[body_] : B.position[body_];
        return x.dot(along_);
      }
      case Kind::final_ratio: return (of_ == "velocity" ? B.velocity[body_] : B.omega[body_]).dot(along_) / init_;
      case Kind::rebound_angle: {
        const double R = sys.spheres.radius[sa_[0]];
        const V3 vc = B.velocity[body_] + B.omega[body_].cross(-R * normal_);
        return std::atan2(vc.dot(tangent_), vc.dot(normal_)) * 180 / std::numbers::pi;
      }
      case Kind::slip_beta: return -contact_slip(sys) / init_;
      case Kind::overlap: {
        double d = 0;
        for (auto i : sa_) {
          const auto c = sys.walls.contact(wall_, sys.spheres.position[i], sys.spheres.radius[i]);
          if (c.touching) d = std::max(d, c.delta);
        }
        return d;
      }
      case Kind::acceleration: return have_from_ && have_to_ ? (v_to_ - v_from_) / (t_to_ - t_from_) : kNaN;
      case Kind::mean_wall_load: return count_ ? sum_ / static_cast<double>(count_) : kNaN;
      case Kind::wall_load: return sys.walls.normal_load(wall_);
      case Kind::coordination: return at_ >= 0 ? (have_from_ ? v_from_ : kNaN) : run.coordination().z();
      case Kind::kinetic_to_potential: return run.solver().kinetic_energy() / run.solver().potential_energy();
    }
    return kNaN;
  }

 private:
  double overlap_between(const ref::DemSystem& sys) const {
    const auto& S = sys.spheres;
    double best = 0;
    for (auto i : sa_) {
      if (between_.wall) {
        const auto c = sys.walls.contact(between_.w, S.position[i], S.radius[i]);
        if (c.touching) best = std::max(best, c.delta);
      } else {
        for (auto j : sb_) best = std::max(best, S.radius[i] + S.radius[j] - (S.position[i] - S.position[j]).norm());
      }
    }
    return best;
  }
  // Tangential velocity (along tangent_) of the body's surface point at -R normal_ (the contact
  // point on a fixed plane or a fixed sphere in the direction -normal_).
  double contact_slip(const ref::DemSystem& sys) const {
    const double R = sys.spheres.radius[sa_[0]];
    return (sys.bodies.velocity[body_] + sys.bodies.omega[body_].cross(-R * normal_)).dot(tangent_);
  }
  static double energy(const SceneRun& run) { return run.solver().kinetic_energy() + run.solver().potential_energy(); }
  static V3 angular_momentum(const SceneRun& run) {
    const auto& sys = run.system();
    const auto& B = sys.bodies;
    V3 L = V3::Zero();
    for (std::size_t b = 0; b < B.size(); ++b) {
      if (!std::isfinite(B.mass[b])) continue;
      L += B.mass[b] * B.position[b].cross(B.velocity[b]) + ref::angular_momentum_world(B, b, sys.rotation);
    }
    return L;
  }

  Kind kind_ = Kind::restitution;
  Between between_;
  std::uint32_t body_ = 0;
  std::size_t wall_ = 0;
  std::string of_;
  V3 along_ = V3::UnitX(), normal_ = V3::UnitZ(), tangent_ = V3::UnitX();
  double from_ = 0, to_ = 0, at_ = -1;
  // state
  std::vector<std::uint32_t> sa_, sb_;
  Approach ap_{V3::UnitX(), 0};
  double init_ = 0, e0_ = 0, best_ = 0, t_best_ = 0, sum_ = 0;
  V3 L0_ = V3::Zero();
  std::uint64_t touching_ = 0, count_ = 0;
  bool have_from_ = false, have_to_ = false;
  double t_from_ = 0, v_from_ = 0, t_to_ = 0, v_to_ = 0;
};

// ---- truths ---------------------------------------------------------------------------------

// The raw law blocks of the scene JSON (the truth side reads them itself, never the reference's
// derived coefficients).
input::LawBlock pair_law_block(const json& scene, int ta, int tb, const std::string& where) {
  if (!scene.contains("materials")) throw InputError(where + ": the scene has no materials (no pair law)");
  const json& m = scene["materials"];
  if (m.contains("pairs"))
    for (const auto& p : m["pairs"]) {
      const int a = p["types"][0].get<int>(), b = p["types"][1].get<int>();
      if (((a == ta && b == tb) || (a == tb && b == ta)) && p.contains("law")) {
        ObjectReader r(p["law"], where + " (pair law)");
        return input::read_law(r);
      }
    }
  ObjectReader r(m["default"], where + " (default law)");
  return input::read_law(r);
}

// The Hertz–Mindlin pair block of types (ta, tb), if that pair has one.
std::optional<input::HertzMindlinPairBlock> pair_hm_block(const json& scene, int ta, int tb, const std::string& where) {
  if (!scene.contains("materials")) return std::nullopt;
  const json& m = scene["materials"];
  if (m.contains("pairs"))
    for (const auto& p : m["pairs"]) {
      const int a = p["types"][0].get<int>(), b = p["types"][1].get<int>();
      if (((a == ta && b == tb) || (a == tb && b == ta)) && p.contains("hertz_mindlin")) {
        ObjectReader r(p["hertz_mindlin"], where + " (Hertz–Mindlin pair law)");
        return input::read_hertz_mindlin_pair(r);
      }
    }
  return std::nullopt;
}

// E* of two particles of one material (G, nu): 1/E* = 2 (1 - nu^2)/E.
double e_star_of_pair(const input::HertzMindlinPairBlock& h) {
  const double E = oracles::youngs_modulus(h.G, h.nu);
  return oracles::effective_youngs_modulus(E, h.nu, E, h.nu);
}

struct WallBlock {
  bool hertz = false;
  input::HertzMindlinBlock hm;
  input::LawBlock linear;
};
WallBlock wall_block(const json& scene, std::size_t w, const std::string& where) {
  const json& l = scene["walls"][w]["law"];
  WallBlock b;
  if (l.contains("hertz_mindlin")) {
    ObjectReader r(l["hertz_mindlin"], where + " (wall law)");
    b.hertz = true;
    b.hm = input::read_hertz_mindlin(r);
  } else {
    ObjectReader r(l["linear"], where + " (wall law)");
    b.linear = input::read_law(r);
  }
  return b;
}

double e_star_of(const input::HertzMindlinBlock& h) {
  return oracles::effective_youngs_modulus(oracles::youngs_modulus(h.G, h.nu), h.nu, oracles::youngs_modulus(h.G_wall, h.nu_wall),
                                           h.nu_wall);
}

// The e of one contact with mass m*/k whose dashpot equals the dashpot of m* (k parallel contacts).
double equivalent_e(double e, int k, const std::string& where) {
  if (k == 1 || e >= 1) return e;
  const double r = std::numbers::pi / std::log(e);
  const double q = (1 + r * r) / k - 1;
  if (!(q > 0)) throw InputError(where + ": " + std::to_string(k) + " parallel contacts with e = " + num(e) + " are overdamped; no equivalent single contact");
  return std::exp(-std::numbers::pi / std::sqrt(q));
}

struct CollisionTruth {
  oracles::CollisionResult result;
  int contacts = 1;
  double mass_star = 0;
  double v0 = 0;
  // elastic force of one contact as a function of the overlap, and the lever factor lambda
  std::function<double(double)> elastic;
  double lambda = 0.5;
  double mu = 0;
  bool hertz = false;  // the oracle is oracles::hertz_mindlin_collision
  std::string law_text;
};

CollisionTruth collision_truth(const Scene& s, const json& scene, const Between& t, int contacts, bool trajectory,
                               const std::string& where) {
  const auto& sys = s.system;
  const auto& B = sys.bodies;
  const Approach ap = approach(sys, t);
  if (!(ap.v0 > 0)) throw InputError(where + ": the bodies do not approach at t = 0 (v0 = " + num(ap.v0) + " m/s)");
  CollisionTruth c;
  c.contacts = contacts;
  c.v0 = ap.v0;
  oracles::CollisionOptions oo;
  oo.want_trajectory = trajectory;
  oo.samples = 2000;
  const auto sa = spheres_of(sys, t.a);
  if (t.wall) {
    const WallBlock w = wall_block(scene, t.w, where);
    c.mass_star = B.mass[t.a];
    c.lambda = 1;
    if (contacts != 1) throw InputError(where + ": contacts > 1 only between two bodies");
    if (w.hertz) {
      const double E = e_star_of(w.hm), R = sys.spheres.radius[sa[0]];
      c.result = oracles::hertz_mindlin_collision(E, R, c.mass_star, w.hm.e, ap.v0, oo);
      const double K = 4.0 / 3.0 * E * std::sqrt(R);
      c.elastic = [K](double d) { return d > 0 ? K * d * std::sqrt(d) : 0.0; };
      c.mu = w.hm.mu_wall;
      c.hertz = true;
      c.law_text = "Hertz–Mindlin wall, E* = " + num(E) + " Pa, R = " + num(R) + " m, m = " + num(c.mass_star) + " kg, e = " + num(w.hm.e);
    } else {
      c.result = oracles::collide(input::to_oracle_law(w.linear, c.mass_star), ap.v0, oo);
      const double k = w.linear.k1;
      c.elastic = [k](double d) { return k * d; };
      c.mu = w.linear.mu;
      c.law_text = "linear wall, k = " + num(k) + " N/m, m = " + num(c.mass_star) + " kg";
    }
    return c;
  }
  const auto sb = spheres_of(sys, t.b);
  const int ta = sys.spheres.type[sa[0]], tb = sys.spheres.type[sb[0]];
  c.mass_star = B.mass[t.a] * B.mass[t.b] / (B.mass[t.a] + B.mass[t.b]);
  if (!std::isfinite(B.mass[t.b])) c.mass_star = B.mass[t.a];
  if (const auto hm = pair_hm_block(scene, ta, tb, where)) {
    if (contacts != 1 || sa.size() != 1 || sb.size() != 1)
      throw InputError(where + ": a Hertz–Mindlin pair truth needs two one-sphere bodies (one contact)");
    const double E = e_star_of_pair(*hm), Ra = sys.spheres.radius[sa[0]], Rb = sys.spheres.radius[sb[0]];
    const double R = Ra * Rb / (Ra + Rb);
    c.result = oracles::hertz_mindlin_collision(E, R, c.mass_star, hm->e, ap.v0, oo);
    const double K = 4.0 / 3.0 * E * std::sqrt(R);
    c.elastic = [K](double d) { return d > 0 ? K * d * std::sqrt(d) : 0.0; };
    c.lambda = 0.5;
    c.mu = hm->mu;
    c.hertz = true;
    c.law_text = "Hertz–Mindlin pair law, E* = " + num(E) + " Pa, R* = " + num(R) + " m, m* = " + num(c.mass_star) +
                 " kg, e = " + num(hm->e);
    return c;
  }
  const input::LawBlock l = pair_law_block(scene, ta, tb, where);
  oracles::Law law = input::to_oracle_law(l, c.mass_star / contacts);
  law.e = equivalent_e(l.e, contacts, where);
  c.result = oracles::collide(law, ap.v0, oo);
  c.lambda = 0.5;
  c.mu = l.mu;
  if (l.k1 == l.k2 && l.f0 == 0 && l.kadh == 0) {
    const double k = l.k1, n = l.n;
    c.elastic = [k, n](double d) { return d > 0 ? k * std::pow(d, n) : 0.0; };
  }
  c.law_text = "pair law k1 = " + num(l.k1) + ", k2 = " + num(l.k2) + ", f0 = " + num(l.f0) + ", kadh = " + num(l.kadh) +
               ", n = " + num(l.n) + ", e = " + num(l.e) + ", m* = " + num(c.mass_star) + " kg" +
               (contacts > 1 ? " over " + std::to_string(contacts) + " parallel contacts (m*/" + std::to_string(contacts) +
                                   ", equivalent e = " + num(law.e, 6) + ")"
                             : "");
  return c;
}

struct TruthValue {
  double value = kNaN;
  bool live = true;  // false: ensemble (a regression value, not recomputed by check)
  std::string why;
};

class Truth {
 public:
  Truth(const json& j, const Scene& s, const std::string& where) : where_(where) {
    if (!j.is_object() || j.size() != 1) throw InputError(where + ": must be an object with exactly one truth kind");
    kind_ = j.begin().key();
    spec_ = j.begin().value();
    ObjectReader r(spec_, where + "." + kind_);
    if (kind_ == "oracle_collision" || kind_ == "hertz_impact") {
      between_ = between_of(r, s);
      output_ = r.string("output");
      const bool ok = output_ == "restitution" || output_ == "contact_time" || output_ == "max_overlap" || output_ == "max_force";
      if (!ok || (kind_ == "hertz_impact" && output_ == "restitution"))
        r.fail("output", kind_ == "hertz_impact" ? "must be contact_time, max_overlap or max_force" : "must be restitution, contact_time, max_overlap or max_force");
      if (r.has("contacts")) {
        const auto& c = r.value("contacts");
        if (!c.is_number_integer() || c.get<int>() < 1 || c.get<int>() > 8) r.fail("contacts", "must be an integer 1 ... 8");
        contacts_ = c.get<int>();
      }
    } else if (kind_ == "sliding_impact" || kind_ == "oblique_impact") {
      body_ = body_of(r, "body", s);
      const json against = r.value("against");
      json pair = json::array({r.value("body"), against});
      ObjectReader tmp(json{{"between", pair}}, r.where());
      between_ = between_of(tmp, s);
      if (between_.a != body_) between_.a = body_;
      output_ = r.string("of");
      if (output_ == "velocity" || output_ == "omega" || output_ == "tangential_restitution") along_ = vec3(r, "along");
      else if (output_ == "rebound_angle" || (kind_ == "oblique_impact" && output_ == "slip_beta")) {
        normal_ = vec3(r, "normal");
        tangent_ = vec3(r, "tangent");
      } else r.fail("of", kind_ == "oblique_impact" ? "must be velocity, omega, tangential_restitution, rebound_angle or slip_beta"
                                                     : "must be velocity, omega, tangential_restitution or rebound_angle");
    } else if (kind_ == "static_overlap" || kind_ == "rolling_incline") {
      body_ = body_of(r, "body", s);
      wall_ = wall_of(r, "wall", s);
      if (kind_ == "rolling_incline") along_ = vec3(r, "along");
      if (spheres_of(s.system, body_).size() != 1) r.fail("body", "needs a one-sphere body");
    } else if (kind_ == "initial") {
      body_ = body_of(r, "body", s);
      output_ = r.string("of");
      if (output_ != "velocity" && output_ != "omega") r.fail("of", "must be velocity or omega");
      along_ = vec3(r, "along");
    } else if (kind_ == "weight" || kind_ == "zero") {
    } else if (kind_ == "published") {
      published_ = r.number("value");
      source_ = r.string("source");
    } else if (kind_ == "ensemble") {
      const auto& a = r.value("seeds");
      if (!a.is_array() || a.size() < 3) r.fail("seeds", "must be an array of >= 3 positive integers");
      for (const auto& x : a) {
        if (!x.is_number_integer() || x.get<long long>() <= 0) r.fail("seeds", "must be positive integers");
        seeds_.push_back(x.get<std::uint64_t>());
      }
    } else {
      throw InputError(where + ": unknown truth \"" + kind_ + "\" (oracle_collision, hertz_impact, sliding_impact, oblique_impact, static_overlap, rolling_incline, initial, weight, zero, published, ensemble)");
    }
    r.finish();
  }

  bool ensemble() const { return kind_ == "ensemble"; }
  const std::vector<std::uint64_t>& seeds() const { return seeds_; }
  const std::string& kind() const { return kind_; }

  // Evaluated on the scene at t = 0 (before the run), from the case's own blocks.
  TruthValue evaluate(const Scene& s, const json& scene) const {
    TruthValue t;
    const auto& sys = s.system;
    const auto& B = sys.bodies;
    if (kind_ == "oracle_collision") {
      const auto c = collision_truth(s, scene, between_, contacts_, false, where_);
      const auto& r = c.result;
      if (r.stuck) throw InputError(where_ + ": the oracle says the bodies stick (no " + output_ + ")");
      t.value = output_ == "restitution" ? r.restitution : output_ == "contact_time" ? r.contact_time
              : output_ == "max_overlap" ? r.max_overlap : c.contacts * r.max_force;
      t.why = "oracle: " + std::string(c.hertz ? "oracles::hertz_mindlin_collision" : "oracles::collide") +
              " (" + c.law_text + ", v0 = " + num(c.v0) + " m/s)";
    } else if (kind_ == "hertz_impact") {
      const Approach ap = approach(sys, between_);
      double E = 0, R = 1, m = 0;
      if (between_.wall) {
        const WallBlock w = wall_block(scene, between_.w, where_);
        if (!w.hertz || w.hm.e != 1) throw InputError(where_ + ": hertz_impact needs an elastic (e = 1) Hertz–Mindlin wall");
        E = e_star_of(w.hm);
        R = sys.spheres.radius[spheres_of(sys, between_.a)[0]];
        m = B.mass[between_.a];
      } else {
        const int ta = sys.spheres.type[spheres_of(sys, between_.a)[0]], tb = sys.spheres.type[spheres_of(sys, between_.b)[0]];
        m = B.mass[between_.a] * B.mass[between_.b] / (B.mass[between_.a] + B.mass[between_.b]);
        if (!std::isfinite(B.mass[between_.b])) m = B.mass[between_.a];
        if (const auto hm = pair_hm_block(scene, ta, tb, where_)) {
          if (hm->e != 1) throw InputError(where_ + ": hertz_impact needs an elastic (e = 1) Hertz–Mindlin pair law");
          const double Ra = sys.spheres.radius[spheres_of(sys, between_.a)[0]], Rb = sys.spheres.radius[spheres_of(sys, between_.b)[0]];
          E = e_star_of_pair(*hm);
          R = Ra * Rb / (Ra + Rb);
          const auto h = oracles::hertz_impact(E, R, m, ap.v0);
          t.value = output_ == "contact_time" ? h.contact_time : output_ == "max_overlap" ? h.max_overlap : h.max_force;
          t.why = "closed form: undamped Hertz impact (oracles::hertz_impact, delta_max = (15 m* v^2/(16 E* sqrt(R*)))^(2/5), "
                  "F_max = (4/3) E* sqrt(R*) delta_max^1.5, t_c = 2.868 (m*^2/(R* E*^2 v))^(1/5)); Hertz–Mindlin pair law, E* = " +
                  num(E) + " Pa, R* = " + num(R) + " m, m* = " + num(m) + " kg, v0 = " + num(ap.v0) + " m/s";
          return t;
        }
        const auto l = pair_law_block(scene, ta, tb, where_);
        if (l.n != 1.5 || l.k1 != l.k2 || l.f0 != 0 || l.kadh != 0 || l.e != 1)
          throw InputError(where_ + ": hertz_impact between bodies needs an elastic Hertz pair law (n = 1.5, k1 = k2, f0 = kadh = 0, e = 1)");
        E = 0.75 * l.k1;  // k1 = (4/3) E* sqrt(R*): pass E* sqrt(R*) with R* = 1
        m = B.mass[between_.a] * B.mass[between_.b] / (B.mass[between_.a] + B.mass[between_.b]);
      }
      const auto h = oracles::hertz_impact(E, R, m, ap.v0);
      t.value = output_ == "contact_time" ? h.contact_time : output_ == "max_overlap" ? h.max_overlap : h.max_force;
      t.why = "closed form: undamped Hertz impact (oracles::hertz_impact, delta_max = (15 m* v^2/(16 E* sqrt(R*)))^(2/5), "
              "F_max = (4/3) E* sqrt(R*) delta_max^1.5, t_c = 2.868 (m*^2/(R* E*^2 v))^(1/5)), v0 = " + num(ap.v0) + " m/s";
    } else if (kind_ == "sliding_impact") {
      t = sliding(s, scene);
    } else if (kind_ == "oblique_impact") {
      t = oblique(s, scene);
    } else if (kind_ == "static_overlap" || kind_ == "rolling_incline") {
      const WallBlock w = wall_block(scene, wall_, where_);
      const auto& g = sys.walls.geometry[wall_];
      if (g.kind == ref::WallKind::cylinder_inside) throw InputError(where_ + ": needs a plane or disk wall");
      const double m = B.mass[body_], R = sys.spheres.radius[spheres_of(sys, body_)[0]];
      const double gn = -sys.gravity.dot(g.normal);
      if (!(gn > 0)) throw InputError(where_ + ": gravity does not press the body on the wall");
      double delta;
      if (w.hertz) {
        const double E = e_star_of(w.hm);
        delta = std::pow(3 * m * gn / (4 * E * std::sqrt(R)), 2.0 / 3.0);
        t.why = "closed form: Hertz static overlap (3 m g_n / (4 E* sqrt(R)))^(2/3), E* = " + num(E) + " Pa";
      } else {
        delta = m * gn / w.linear.k1;
        t.why = "closed form: linear static overlap m g_n / k";
      }
      t.value = delta;
      if (kind_ == "rolling_incline") {
        if (!w.hertz) throw InputError(where_ + ": rolling_incline needs a Hertz–Mindlin wall");
        const double mu_r = scene["walls"][wall_].value("mu_r", 0.0);
        const double gt = sys.gravity.dot(along_);
        const double rho = R - delta;
        const double I = B.inertia[body_].x();
        t.value = (gt - mu_r * gn) / (1 + I / (m * rho * rho));
        const double F = I * t.value / (rho * rho) + mu_r * m * gn;  // friction the contact must carry
        if (F > w.hm.mu_wall * m * gn)
          throw InputError(where_ + ": the sphere would slide (needs friction " + num(F) + " N > mu_wall m g_n); the closed form is for rolling");
        t.why = "closed form: sphere rolling without slip under a constant resisting torque mu_r N rho (SPEC §3): "
                "a = (g_t - mu_r g_n) / (1 + I/(m rho^2)), rho = R - delta_static = " + num(rho, 8) + " m, mu_r = " + num(mu_r);
      }
    } else if (kind_ == "initial") {
      t.value = (output_ == "velocity" ? B.velocity[body_] : B.omega[body_]).dot(along_);
      t.why = "closed form: unchanged from the initial " + output_;
    } else if (kind_ == "weight") {
      double W = 0;
      for (std::size_t b = 0; b < B.size(); ++b)
        if (std::isfinite(B.mass[b])) W += B.mass[b];
      t.value = W * sys.gravity.norm();
      t.why = "closed form: total weight sum m |g| of the free bodies (static equilibrium)";
    } else if (kind_ == "zero") {
      t.value = 0;
      t.why = "conservation law: the exact value is 0";
    } else if (kind_ == "published") {
      t.value = published_;
      t.why = "published: " + source_;
    } else {
      t.live = false;
      t.why = "regression: seed ensemble";
    }
    return t;
  }

 private:
  TruthValue oblique(const Scene& s, const json& scene) const {
    const auto& sys = s.system;
    const auto& B = sys.bodies;
    const std::uint32_t a = between_.a;
    const auto sa = spheres_of(sys, a);
    if (sa.size() != 1) throw InputError(where_ + ": oblique_impact needs a one-sphere body");
    ObliqueSetupIn in;
    in.radius = sys.spheres.radius[sa[0]];
    in.mass = B.mass[a];
    in.inertia = B.inertia[a].x();
    in.position = B.position[a];
    in.velocity = B.velocity[a];
    in.omega = B.omega[a];
    if (between_.wall) {
      const WallBlock w = wall_block(scene, between_.w, where_);
      const auto& g = sys.walls.geometry[between_.w];
      if (!w.hertz || g.kind == ref::WallKind::cylinder_inside || sys.walls.velocity[between_.w].norm() != 0)
        throw InputError(where_ + ": oblique_impact needs a stationary plane or disk wall with a Hertz–Mindlin law");
      in.wall = true;
      in.wall_normal = g.normal;
      in.E_star = e_star_of(w.hm);
      in.G_star = oracles::effective_shear_modulus(w.hm.G, w.hm.nu, w.hm.G_wall, w.hm.nu_wall);
      in.e = w.hm.e;
      in.mu = w.hm.mu_wall;
    } else {
      const std::uint32_t b = between_.b;
      const auto sb = spheres_of(sys, b);
      if (sb.size() != 1 || std::isfinite(B.mass[b]))
        throw InputError(where_ + ": oblique_impact needs a fixed one-sphere target body");
      const auto hm = pair_hm_block(scene, sys.spheres.type[sa[0]], sys.spheres.type[sb[0]], where_);
      if (!hm) throw InputError(where_ + ": oblique_impact between bodies needs a Hertz–Mindlin pair law");
      in.wall = false;
      in.target_position = B.position[b];
      in.target_radius = sys.spheres.radius[sb[0]];
      in.E_star = e_star_of_pair(*hm);
      in.G_star = oracles::effective_shear_modulus(hm->G, hm->nu, hm->G, hm->nu);
      in.e = hm->e;
      in.mu = hm->mu;
    }
    ObliqueQuery q;
    q.of = output_;
    q.along = along_;
    q.normal = normal_;
    q.tangent = tangent_;
    const ObliqueAnswer ans = oblique_truth(in, q, where_);
    TruthValue t;
    t.value = ans.value;
    t.why = ans.why;
    return t;
  }

  TruthValue sliding(const Scene& s, const json& scene) const {
    const auto& sys = s.system;
    const auto& B = sys.bodies;
    const auto c = collision_truth(s, scene, between_, 1, true, where_);
    if (c.result.stuck) throw InputError(where_ + ": the oracle says the bodies stick");
    if (!c.elastic) throw InputError(where_ + ": sliding_impact needs an elastic law without adhesion (k1 = k2, f0 = kadh = 0)");
    const Approach ap = approach(sys, between_);
    const V3 n = ap.n;  // from B to A
    const std::uint32_t a = between_.a;
    const double Ra = sys.spheres.radius[spheres_of(sys, a)[0]];
    const double ma = B.mass[a], Ia = B.inertia[a].x();
    double Rb = 0, mb = std::numeric_limits<double>::infinity(), Ib = 0;
    V3 vb = V3::Zero(), wb = V3::Zero();
    const bool b_moves = !between_.wall && std::isfinite(B.mass[between_.b]);
    if (!between_.wall) {
      Rb = sys.spheres.radius[spheres_of(sys, between_.b)[0]];
      mb = B.mass[between_.b];
      Ib = B.inertia[between_.b].x();
      vb = B.velocity[between_.b];
      wb = B.omega[between_.b];
    } else {
      vb = sys.walls.velocity[between_.w];
    }
    if (spheres_of(sys, a).size() != 1 || (!between_.wall && spheres_of(sys, between_.b).size() != 1))
      throw InputError(where_ + ": sliding_impact needs one-sphere bodies");
    // contact-point slip of A relative to B at the start
    const V3 vca = B.velocity[a] + B.omega[a].cross(-Ra * n);
    const V3 vcb = vb + wb.cross(Rb * n);
    V3 slip = vca - vcb;
    slip -= slip.dot(n) * n;
    if (!(slip.norm() > 0)) throw InputError(where_ + ": no initial slip (use oracle_collision)");
    const V3 sh = slip.normalized();
    const double e_n = c.result.restitution;
    const double Jn = c.mass_star * (1 + e_n) * c.v0;  // = integral of the elastic force (the dashpot integrates to 0)
    // integral of delta * F_el(delta) dt along the oracle's trajectory (trapezoid)
    const auto& tr = c.result.trajectory;
    const auto& tt = c.result.trajectory_time;
    double dF = 0, F = 0;
    for (std::size_t i = 1; i < tr.size(); ++i) {
      const double h = tt[i] - tt[i - 1];
      dF += 0.5 * h * (tr[i][0] * c.elastic(tr[i][0]) + tr[i - 1][0] * c.elastic(tr[i - 1][0]));
      F += 0.5 * h * (c.elastic(tr[i][0]) + c.elastic(tr[i - 1][0]));
    }
    const double Jt = c.mu * Jn;
    const double Ha = c.mu * (Ra * Jn - c.lambda * dF), Hb = c.mu * (Rb * Jn - c.lambda * dF);  // angular impulses
    const V3 va = B.velocity[a] + (Jn * n - Jt * sh) / ma;
    const V3 wa = B.omega[a] + Ha * (-n).cross(-sh) / Ia;
    V3 vb2 = vb, wb2 = wb;
    if (b_moves) {
      vb2 = vb - (Jn * n - Jt * sh) / mb;
      wb2 = wb + Hb * n.cross(sh) / Ib;
    }
    V3 slip2 = (va + wa.cross(-Ra * n)) - (vb2 + wb2.cross(Rb * n));
    slip2 -= slip2.dot(n) * n;
    if (!(slip2.dot(sh) > 0))
      throw InputError(where_ + ": the slip stops during the contact (final slip " + num(slip2.dot(sh)) +
                       " m/s): not a gross-sliding impact, its outcome depends on the tangential stiffness");
    TruthValue t;
    if (output_ == "velocity") t.value = va.dot(along_);
    else if (output_ == "omega") t.value = wa.dot(along_);
    else if (output_ == "tangential_restitution") t.value = va.dot(along_) / B.velocity[a].dot(along_);
    else {
      const V3 vc = va + wa.cross(-Ra * normal_);
      t.value = std::atan2(vc.dot(tangent_), vc.dot(normal_)) * 180 / std::numbers::pi;
    }
    t.why = "closed form: rigid-body impulses of a collision sliding throughout (J_n = m* (1 + e_n) v0 with e_n = " + num(e_n, 6) +
            " from the oracle, friction impulse mu J_n, lever R - " + num(c.lambda) + " delta(t) integrated along the oracle's trajectory; " +
            c.law_text + ", mu = " + num(c.mu) + ", v0 = " + num(c.v0) + " m/s, final slip " + num(slip2.dot(sh)) + " m/s > 0; check "
            "|int F_el dt - J_n| / J_n = " + num(std::abs(F - Jn) / Jn, 2) + ")";
    return t;
  }

  std::string where_, kind_;
  json spec_;
  Between between_;
  std::string output_;
  int contacts_ = 1;
  std::uint32_t body_ = 0;
  std::size_t wall_ = 0;
  V3 along_ = V3::UnitX(), normal_ = V3::UnitZ(), tangent_ = V3::UnitX();
  double published_ = 0;
  std::string source_;
  std::vector<std::uint64_t> seeds_;
};

// ---- tolerance policies ---------------------------------------------------------------------

struct Tolerance {
  enum class Kind { stated, dt_study, ensemble } kind = Kind::stated;
  double abs_tol = 0, rel_tol = 0;
  std::string why;
  double scale = 2, safety = 10, floor_rel = 1e-8, floor_abs = 0, expected_order = 1, k = 3;
};

Tolerance read_tolerance(const json& j, const std::string& where) {
  ObjectReader r(j, where);
  Tolerance t;
  if (r.has("dt_study")) {
    t.kind = Tolerance::Kind::dt_study;
    ObjectReader d(r.value("dt_study"), r.field("dt_study"));
    t.scale = d.number_or("scale", 2);
    if (!(t.scale > 1 && t.scale <= 10)) d.fail("scale", "must be in (1, 10]");
    t.safety = d.number_or("safety", 10);
    if (!(t.safety >= 1)) d.fail("safety", "must be >= 1");
    t.floor_rel = d.number_or("floor_rel", 1e-8);
    t.floor_abs = d.number_or("floor_abs", 0);
    t.expected_order = d.number_or("expected_order", 1);
    d.finish();
  } else if (r.has("ensemble")) {
    t.kind = Tolerance::Kind::ensemble;
    ObjectReader d(r.value("ensemble"), r.field("ensemble"));
    t.k = d.number_or("k", 3);
    t.floor_abs = d.number_or("floor_abs", 0);
    t.floor_rel = d.number_or("floor_rel", 0);
    d.finish();
  } else {
    if (!r.has("abs_tol") && !r.has("rel_tol")) r.fail("abs_tol", "give abs_tol and/or rel_tol with why, or dt_study, or ensemble");
    t.abs_tol = r.number_or("abs_tol", 0);
    t.rel_tol = r.number_or("rel_tol", 0);
    if (!(t.abs_tol >= 0 && t.rel_tol >= 0)) r.fail("abs_tol", "tolerances must be >= 0");
    t.why = r.string("why");
  }
  r.finish();
  return t;
}

struct Measure {
  std::string name;
  json probe, truth, tolerance;
  std::string note;
};

std::vector<Measure> measures_of(const json& m) {
  std::vector<Measure> out;
  for (auto it = m.begin(); it != m.end(); ++it)
    out.push_back({it.key(), it.value()["probe"], it.value()["truth"], it.value()["tolerance"], it.value().value("note", "")});
  return out;
}

// One run of the case: the probes' values and (for the nominal run) the truths.
struct RunOutput {
  std::vector<double> values;
  std::vector<TruthValue> truths;
  double dt = 0;
  std::uint64_t steps = 0;
  double seconds = 0;
  std::vector<std::string> warnings, files;
  std::string features;
};

RunOutput run_once(const SceneSpec& sp, const ref::scene::LoadOptions& lo, bool with_truth, const std::string& out_dir) {
  Scene scene = ref::scene::load_scene(sp.scene, sp.where, lo);
  const auto ms = measures_of(sp.measure);
  RunOutput out;
  out.warnings = scene.warnings;
  out.dt = scene.system.dt;
  out.steps = scene.steps;
  std::vector<Truth> truths;
  for (const auto& m : ms) truths.emplace_back(m.truth, scene, sp.where + ": measure." + m.name + ".truth");
  if (with_truth)
    for (const auto& t : truths) out.truths.push_back(t.evaluate(scene, sp.scene));
  std::vector<Probe> probes;
  for (const auto& m : ms) probes.emplace_back(m.probe, scene, sp.where + ": measure." + m.name + ".probe");
  const auto t0 = std::chrono::steady_clock::now();
  SceneRun run(std::move(scene), out_dir);
  out.features = run.solver().features().name();
  for (auto& p : probes) p.start(run);
  run.run([&](const SceneRun& r) {
    for (auto& p : probes) p.observe(r);
  });
  run.finish();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const auto& p : probes) out.values.push_back(p.value(run));
  out.files = run.written();
  return out;
}

json number_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

}  // namespace

SceneSpec read_scene_spec(ObjectReader& top, const std::string& file) {
  SceneSpec s;
  s.scene = top.value("scene");
  s.where = file + ": scene";
  s.measure = top.value("measure");
  if (!s.measure.is_object() || s.measure.empty()) top.fail("measure", "must be a non-empty object of quantities");
  // Validate: the scene loads, every probe / truth / tolerance parses against it.
  const Scene scene = ref::scene::load_scene(s.scene, s.where);
  for (auto it = s.measure.begin(); it != s.measure.end(); ++it) {
    const std::string w = file + ": measure." + it.key();
    ObjectReader m(it.value(), w);
    Probe(m.value("probe"), scene, w + ".probe");
    const Truth t(m.value("truth"), scene, w + ".truth");
    const Tolerance tol = read_tolerance(m.value("tolerance"), w + ".tolerance");
    if (t.ensemble() != (tol.kind == Tolerance::Kind::ensemble))
      m.fail("tolerance", "an ensemble truth takes an ensemble tolerance, and only it");
    m.string_or("note", "");
    m.finish();
  }
  return s;
}

CaseResult run_scene_case(const Case& c, const SceneSpec& s, const RunOptions& opt) {
  ref::scene::LoadOptions lo;
  lo.dt_scale = opt.dt_scale;
  lo.seed = opt.seed;
  const RunOutput o = run_once(s, lo, true, opt.out_dir);
  CaseResult r;
  r.id = c.id;
  r.kind = c.kind;
  r.dt = o.dt;
  r.warnings = o.warnings;
  r.steps = o.steps;
  r.seconds = o.seconds;
  r.files = o.files;
  r.features = o.features;
  const auto ms = measures_of(s.measure);
  for (std::size_t i = 0; i < ms.size(); ++i)
    r.quantities.push_back({ms[i].name, number_or_null(o.values[i]), o.truths[i].live ? number_or_null(o.truths[i].value) : json(nullptr)});
  return r;
}

json make_scene_golden(const Case& c, const SceneSpec& s) {
  const auto ms = measures_of(s.measure);
  const Scene scene = ref::scene::load_scene(s.scene, s.where);
  std::vector<Tolerance> tols;
  std::vector<Truth> truths;
  double scale = 0;
  std::vector<std::uint64_t> seeds;
  for (const auto& m : ms) {
    tols.push_back(read_tolerance(m.tolerance, s.where + ": measure." + m.name + ".tolerance"));
    truths.emplace_back(m.truth, scene, s.where + ": measure." + m.name + ".truth");
    if (tols.back().kind == Tolerance::Kind::dt_study) {
      if (scale != 0 && scale != tols.back().scale)
        throw InputError(s.where + ": measure." + m.name + ": all dt studies of a case use the same scale");
      scale = tols.back().scale;
    }
    if (truths.back().ensemble()) {
      if (!seeds.empty() && seeds != truths.back().seeds())
        throw InputError(s.where + ": measure." + m.name + ": all ensembles of a case use the same seeds");
      seeds = truths.back().seeds();
    }
  }
  const RunOutput nominal = run_once(s, {}, true, "");
  std::optional<RunOutput> coarse;
  if (scale > 0) {
    ref::scene::LoadOptions lo;
    lo.dt_scale = scale;
    coarse = run_once(s, lo, false, "");
  }
  std::vector<RunOutput> ens;
  for (auto seed : seeds) {
    ref::scene::LoadOptions lo;
    lo.seed = seed;
    ens.push_back(run_once(s, lo, false, ""));
  }
  json qs = json::object();
  for (std::size_t i = 0; i < ms.size(); ++i) {
    const Tolerance& t = tols[i];
    const TruthValue& tv = nominal.truths[i];
    json e;
    std::ostringstream why;
    why.precision(3);
    if (t.kind == Tolerance::Kind::ensemble) {
      double mean = 0, var = 0;
      for (const auto& r : ens) mean += r.values[i];
      mean /= static_cast<double>(ens.size());
      for (const auto& r : ens) var += (r.values[i] - mean) * (r.values[i] - mean);
      const double sd = std::sqrt(var / static_cast<double>(ens.size() - 1));
      const double tol = std::max({t.k * sd, t.floor_abs, t.floor_rel * std::abs(mean)});
      e["value"] = mean;
      e["abs_tol"] = tol;
      why << "regression value (the solver's own output, not an independent truth): mean over seeds [";
      for (std::size_t k = 0; k < seeds.size(); ++k) why << (k ? ", " : "") << seeds[k];
      why << "] = " << mean << ", sample standard deviation " << sd << " (values";
      for (const auto& r : ens) why << ' ' << r.values[i];
      why << "); tolerance " << t.k << " sd";
      if (tol > t.k * sd) why << " (floor " << tol << ")";
    } else {
      e["value"] = number_or_null(tv.value);
      why << tv.why << "; ";
      if (t.kind == Tolerance::Kind::stated) {
        if (t.abs_tol > 0) e["abs_tol"] = t.abs_tol;
        if (t.rel_tol > 0) e["rel_tol"] = t.rel_tol;
        why << "tolerance: " << t.why;
      } else {
        const double err = std::abs(nominal.values[i] - tv.value), err_c = std::abs(coarse->values[i] - tv.value);
        const double order = (err > 0 && err_c > 0) ? std::log(err_c / err) / std::log(t.scale) : kNaN;
        // The error of a contact that starts and ends inside a step depends on where in the step
        // it does; a lucky phase can make the error at dt small. So the bound at dt is the larger
        // of the measured error and the coarse error scaled down by the expected order.
        const double bound = std::max(err, err_c / std::pow(t.scale, t.expected_order));
        const double tol = std::max({t.safety * bound, t.floor_abs, t.floor_rel * std::abs(tv.value)});
        e["abs_tol"] = tol;
        why << "dt study: |reference - truth| = " << err << " at dt = " << nominal.dt << " s and " << err_c << " at "
            << t.scale << " dt";
        if (std::isfinite(order)) why << ", observed order " << order;
        why << " (expected " << t.expected_order
            << (t.expected_order == 1 ? ": the solver has no event handling, the contact starts and ends inside a step, "
                                        "and where in the step it does changes with dt, so a two-point order is noisy" : "")
            << "); tolerance " << t.safety << "x max(error at dt, error at " << t.scale << " dt / " << t.scale << "^"
            << t.expected_order << ")";
        if (tol > t.safety * bound) why << " (floor " << tol << ")";
      }
    }
    if (!ms[i].note.empty()) why << ". " << ms[i].note;
    e["why"] = why.str();
    qs[ms[i].name] = e;
  }
  json g;
  g["case"] = c.id;
  g["quantities"] = qs;
  g["oracle_rel_tol"] = 1e-9;
  g["produced_by"] = "./kit goldens --regenerate " + c.id;
  return g;
}

}  // namespace demkit::cases
