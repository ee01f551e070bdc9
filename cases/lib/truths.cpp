#include "cases/lib/truths.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

#include "cases/lib/oblique_truth.hpp"
#include "cases/lib/registry.hpp"
#include "cases/lib/scene_view.hpp"
#include "cases/lib/truth_collision.hpp"
#include "demkit/oracles/closed_forms.hpp"

namespace demkit::cases {
namespace {

using input::InputError;
using input::ObjectReader;
using nlohmann::json;
using namespace scene_view;

TruthValue truth(double value, std::string why) {
  TruthValue t;
  t.value = value;
  t.why = std::move(why);
  return t;
}

class Based : public Truth {
public:
  explicit Based(std::string where) : where_(std::move(where)) {}

protected:
  std::string where_;
};

// oracles::collide / oracles::hertz_mindlin_collision of the pair's (or the wall's) law
class OracleCollision : public Based {
public:
  OracleCollision(ObjectReader& r, const Scene& s, std::string where)
      : Based(std::move(where)), between_(between_of(r, s)), output_(r.string("output")) {
    const bool ok = output_ == "restitution" || output_ == "contact_time" ||
                    output_ == "max_overlap" || output_ == "max_force";
    if (!ok) r.fail("output", "must be restitution, contact_time, max_overlap or max_force");
    if (r.has("contacts")) {
      const auto& c = r.value("contacts");
      if (!c.is_number_integer() || c.get<int>() < 1 || c.get<int>() > kMaxParallelContacts)
        r.fail("contacts", "must be an integer 1 ... " + std::to_string(kMaxParallelContacts));
      contacts_ = c.get<int>();
    }
  }
  TruthValue evaluate(const Scene& s) const override {
    const auto c = collision_truth(s, between_, contacts_, false, where_);
    const auto& r = c.result;
    if (r.stuck)
      throw InputError(where_ + ": the oracle says the bodies stick (no " + output_ + ")");
    return truth(
        output_ == "restitution"    ? r.restitution
        : output_ == "contact_time" ? r.contact_time
        : output_ == "max_overlap"  ? r.max_overlap
                                    : c.contacts * r.max_force,
        "oracle: " +
            std::string(c.hertz ? "oracles::hertz_mindlin_collision" : "oracles::collide") + " (" +
            c.law_text + ", v0 = " + num(c.v0) + " m/s)");
  }

private:
  Between between_;
  std::string output_;
  int contacts_ = 1;
};

// undamped Hertz closed form (walls: E* from the block; pairs: Hertz–Mindlin or n = 1.5 EEPA)
class HertzImpact : public Based {
public:
  HertzImpact(ObjectReader& r, const Scene& s, std::string where)
      : Based(std::move(where)), between_(between_of(r, s)), output_(r.string("output")) {
    if (output_ != "contact_time" && output_ != "max_overlap" && output_ != "max_force")
      r.fail("output", "must be contact_time, max_overlap or max_force");
    if (r.has("contacts")) {
      const auto& c = r.value("contacts");
      if (!c.is_number_integer() || c.get<int>() < 1 || c.get<int>() > kMaxParallelContacts)
        r.fail("contacts", "must be an integer 1 ... " + std::to_string(kMaxParallelContacts));
    }
  }
  TruthValue evaluate(const Scene& s) const override {
    static const std::string kForm =
        "closed form: undamped Hertz impact (oracles::hertz_impact, delta_max = (15 m* "
        "v^2/(16 E* sqrt(R*)))^(2/5), F_max = (4/3) E* sqrt(R*) delta_max^1.5, t_c = 2.868 "
        "(m*^2/(R* E*^2 v))^(1/5))";
    const auto& sys = s.system;
    const Approach ap = approach(sys, between_);
    double E = 0, R = 1, m = 0;
    std::string law;
    if (between_.wall) {
      const auto& w = s.wall_blocks[between_.w];
      if (!w.hertz_mindlin || w.hertz_mindlin->e != 1)
        throw InputError(where_ + ": hertz_impact needs an elastic (e = 1) Hertz–Mindlin wall");
      E = e_star_of(*w.hertz_mindlin);
      R = sphere_radius(sys, between_.a);
      m = sys.bodies.mass[between_.a];
    } else {
      const int ta = body_type(sys, between_.a), tb = body_type(sys, between_.b);
      m = reduced_mass(sys.bodies, between_.a, between_.b);
      if (const auto* hm = pair_hm_block(s, ta, tb)) {
        if (hm->e != 1)
          throw InputError(where_ +
                           ": hertz_impact needs an elastic (e = 1) Hertz–Mindlin pair law");
        const double Ra = sphere_radius(sys, between_.a), Rb = sphere_radius(sys, between_.b);
        E = e_star_of_pair(*hm);
        R = Ra * Rb / (Ra + Rb);
        law = "; Hertz–Mindlin pair law, E* = " + num(E) + " Pa, R* = " + num(R) +
              " m, m* = " + num(m) + " kg";
      } else {
        const auto& l = pair_law_block(s, ta, tb, where_);
        if (l.n != 1.5 || l.k1 != l.k2 || l.f0 != 0 || l.kadh != 0 || l.e != 1)
          throw InputError(where_ + ": hertz_impact between bodies needs an elastic Hertz pair "
                                    "law (n = 1.5, k1 = k2, f0 = kadh = 0, e = 1)");
        E = 0.75 * l.k1;  // k1 = (4/3) E* sqrt(R*): pass E* sqrt(R*) with R* = 1
      }
    }
    const auto h = oracles::hertz_impact(E, R, m, ap.v0);
    return truth(output_ == "contact_time"  ? h.contact_time
                 : output_ == "max_overlap" ? h.max_overlap
                                            : h.max_force,
                 kForm + law + ", v0 = " + num(ap.v0) + " m/s");
  }

private:
  Between between_;
  std::string output_;
};

// A body and what it hits ("against": a body or "wall:NAME"), and what is asked about it.
class ImpactOf : public Based {
public:
  ImpactOf(ObjectReader& r, const Scene& s, std::string where, bool oblique)
      : Based(std::move(where)) {
    const std::uint32_t body = body_of(r, "body", s);
    const json against = r.value("against");
    json pair = json::array({r.value("body"), against});
    ObjectReader tmp(json{{"between", pair}}, r.where());
    between_ = between_of(tmp, s);
    between_.a = body;
    q_.of = r.string("of");
    if (q_.of == "velocity" || q_.of == "omega" || q_.of == "tangential_restitution") {
      q_.along = unit_vector(r, "along");
    } else if (q_.of == "rebound_angle" || (oblique && q_.of == "slip_beta")) {
      q_.normal = unit_vector(r, "normal");
      q_.tangent = unit_vector(r, "tangent");
    } else {
      r.fail("of", oblique ? "must be velocity, omega, tangential_restitution, rebound_angle or "
                             "slip_beta"
                           : "must be velocity, omega, tangential_restitution or rebound_angle");
    }
  }

protected:
  Between between_;
  SlidingQuery q_;
};

// rigid-body impulses of a collision that slides throughout
class SlidingImpact : public ImpactOf {
public:
  SlidingImpact(ObjectReader& r, const Scene& s, std::string where)
      : ImpactOf(r, s, std::move(where), false) {}
  TruthValue evaluate(const Scene& s) const override {
    const SlidingAnswer a = sliding_impact(s, between_, q_, where_);
    return truth(a.value, a.why);
  }
};

// oracles::oblique_impact (stick–slip events, spin) on a plane wall or a fixed sphere
class ObliqueImpact : public ImpactOf {
public:
  ObliqueImpact(ObjectReader& r, const Scene& s, std::string where)
      : ImpactOf(r, s, std::move(where), true) {}
  TruthValue evaluate(const Scene& s) const override {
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
    auto law = [&in](double E_star, double G_star, double e, double mu) {  // SPEC §4 contact
      in.E_star = E_star;
      in.G_star = G_star;
      in.e = e;
      in.mu = mu;
    };
    if (between_.wall) {
      const auto& w = s.wall_blocks[between_.w];
      const auto& g = sys.walls.geometry[between_.w];
      if (!w.hertz_mindlin || g.kind == ref::WallKind::cylinder_inside ||
          sys.walls.velocity[between_.w].norm() != 0)
        throw InputError(where_ + ": oblique_impact needs a stationary plane or disk wall with "
                                  "a Hertz–Mindlin law");
      const auto& hm = *w.hertz_mindlin;
      in.wall = true;
      in.wall_normal = g.normal;
      law(e_star_of(hm), oracles::effective_shear_modulus(hm.G, hm.nu, hm.G_wall, hm.nu_wall), hm.e,
          hm.mu_wall);
    } else {
      const std::uint32_t b = between_.b;
      const auto sb = spheres_of(sys, b);
      if (sb.size() != 1 || std::isfinite(B.mass[b]))
        throw InputError(where_ + ": oblique_impact needs a fixed one-sphere target body");
      const auto* hm = pair_hm_block(s, sys.spheres.type[sa[0]], sys.spheres.type[sb[0]]);
      if (!hm)
        throw InputError(where_ + ": oblique_impact between bodies needs a Hertz–Mindlin pair law");
      in.wall = false;
      in.target_position = B.position[b];
      in.target_radius = sys.spheres.radius[sb[0]];
      law(e_star_of_pair(*hm), oracles::effective_shear_modulus(hm->G, hm->nu, hm->G, hm->nu),
          hm->e, hm->mu);
    }
    const ObliqueAnswer ans = oblique_truth(in, {q_.of, q_.along, q_.normal, q_.tangent}, where_);
    return truth(ans.value, ans.why);
  }
};

// static_overlap: Hertz (3 m g_n / (4 E* sqrt(R)))^(2/3), linear m g_n / k; rolling_incline:
// a = (g_t - mu_r g_n) / (1 + I / (m rho^2)), rho = R - delta
class OnWall : public Based {
public:
  OnWall(ObjectReader& r, const Scene& s, std::string where, bool rolling)
      : Based(std::move(where)), rolling_(rolling) {
    body_ = body_of(r, "body", s);
    wall_ = wall_of(r, "wall", s);
    if (rolling_) along_ = unit_vector(r, "along");
    if (spheres_of(s.system, body_).size() != 1) r.fail("body", "needs a one-sphere body");
  }
  TruthValue evaluate(const Scene& s) const override {
    const auto& sys = s.system;
    const auto& B = sys.bodies;
    const auto& w = s.wall_blocks[wall_];
    const auto& g = sys.walls.geometry[wall_];
    if (g.kind == ref::WallKind::cylinder_inside)
      throw InputError(where_ + ": needs a plane or disk wall");
    const double m = B.mass[body_], R = sphere_radius(sys, body_);
    const double gn = -sys.gravity.dot(g.normal);
    if (!(gn > 0)) throw InputError(where_ + ": gravity does not press the body on the wall");
    TruthValue t;
    double delta;
    if (w.hertz_mindlin) {
      const double E = e_star_of(*w.hertz_mindlin);
      delta = std::pow(3 * m * gn / (4 * E * std::sqrt(R)), 2.0 / 3.0);
      t.why = "closed form: Hertz static overlap (3 m g_n / (4 E* sqrt(R)))^(2/3), E* = " + num(E) +
              " Pa";
    } else {
      delta = m * gn / w.linear->k1;
      t.why = "closed form: linear static overlap m g_n / k";
    }
    t.value = delta;
    if (!rolling_) return t;
    if (!w.hertz_mindlin) throw InputError(where_ + ": rolling_incline needs a Hertz–Mindlin wall");
    const double mu_r = w.mu_r;
    const double gt = sys.gravity.dot(along_);
    const double rho = R - delta;
    const double I = B.inertia[body_].x();
    t.value = (gt - mu_r * gn) / (1 + I / (m * rho * rho));
    const double F = I * t.value / (rho * rho) + mu_r * m * gn;  // friction the contact must carry
    if (F > w.hertz_mindlin->mu_wall * m * gn)
      throw InputError(where_ + ": the sphere would slide (needs friction " + num(F) +
                       " N > mu_wall m g_n); the closed form is for rolling");
    t.why = "closed form: sphere rolling without slip under a constant resisting torque mu_r N "
            "rho (SPEC §3): a = (g_t - mu_r g_n) / (1 + I/(m rho^2)), rho = R - delta_static = " +
            num(rho, 8) + " m, mu_r = " + num(mu_r);
    return t;
  }

private:
  bool rolling_;
  std::uint32_t body_ = 0;
  std::size_t wall_ = 0;
  V3 along_ = V3::UnitX();
};

// the value at t = 0 (a quantity that must not change)
class Initial : public Based {
public:
  Initial(ObjectReader& r, const Scene& s, std::string where)
      : Based(std::move(where)), body_(body_of(r, "body", s)), of_(r.string("of")) {
    if (of_ != "velocity" && of_ != "omega") r.fail("of", "must be velocity or omega");
    along_ = unit_vector(r, "along");
  }
  TruthValue evaluate(const Scene& s) const override {
    const auto& B = s.system.bodies;
    return truth((of_ == "velocity" ? B.velocity[body_] : B.omega[body_]).dot(along_),
                 "closed form: unchanged from the initial " + of_);
  }

private:
  std::uint32_t body_;
  std::string of_;
  V3 along_;
};

// sum of m |g| over the free bodies
class Weight : public Truth {
public:
  TruthValue evaluate(const Scene& s) const override {
    const auto& B = s.system.bodies;
    double W = 0;
    for (std::size_t b = 0; b < B.size(); ++b)
      if (std::isfinite(B.mass[b])) W += B.mass[b];
    return truth(W * s.system.gravity.norm(),
                 "closed form: total weight sum m |g| of the free bodies (static equilibrium)");
  }
};

// 0 (a conservation law)
class Zero : public Truth {
public:
  TruthValue evaluate(const Scene&) const override {
    return truth(0, "conservation law: the exact value is 0");
  }
};

// a number from the literature
class Published : public Truth {
public:
  explicit Published(ObjectReader& r) : value_(r.number("value")), source_(r.string("source")) {}
  TruthValue evaluate(const Scene&) const override {
    return truth(value_, "published: " + source_);
  }

private:
  double value_;
  std::string source_;
};

// regression: mean of the probe over the seeds (golden only)
class Ensemble : public Truth {
public:
  explicit Ensemble(ObjectReader& r) {
    const auto& a = r.value("seeds");
    if (!a.is_array() || a.size() < 3)
      r.fail("seeds", "must be an array of >= 3 positive integers");
    for (const auto& x : a) {
      if (!x.is_number_integer() || x.get<long long>() <= 0)
        r.fail("seeds", "must be positive integers");
      seeds_.push_back(x.get<std::uint64_t>());
    }
  }
  TruthValue evaluate(const Scene&) const override {
    TruthValue t;
    t.live = false;
    t.why = "regression: seed ensemble";
    return t;
  }
  const std::vector<std::uint64_t>* ensemble_seeds() const override { return &seeds_; }

private:
  std::vector<std::uint64_t> seeds_;
};

using Factory = Registry<Truth, ObjectReader&, const Scene&, const std::string&>::Factory;

template <class T> Factory located() {
  return [](ObjectReader& r, const Scene& s, const std::string& w) {
    return std::make_unique<T>(r, s, w);
  };
}

const auto& registry() {
  static const Registry<Truth, ObjectReader&, const Scene&, const std::string&> r = {
      {"oracle_collision", located<OracleCollision>()},
      {"hertz_impact", located<HertzImpact>()},
      {"sliding_impact", located<SlidingImpact>()},
      {"oblique_impact", located<ObliqueImpact>()},
      {"static_overlap",
       [](ObjectReader& r, const Scene& s, const std::string& w) {
         return std::make_unique<OnWall>(r, s, w, false);
       }},
      {"rolling_incline",
       [](ObjectReader& r, const Scene& s, const std::string& w) {
         return std::make_unique<OnWall>(r, s, w, true);
       }},
      {"initial", located<Initial>()},
      {"weight",
       [](ObjectReader&, const Scene&, const std::string&) { return std::make_unique<Weight>(); }},
      {"zero",
       [](ObjectReader&, const Scene&, const std::string&) { return std::make_unique<Zero>(); }},
      {"published", [](ObjectReader& r, const Scene&,
                       const std::string&) { return std::make_unique<Published>(r); }},
      {"ensemble", [](ObjectReader& r, const Scene&,
                      const std::string&) { return std::make_unique<Ensemble>(r); }},
  };
  return r;
}

}  // namespace

std::unique_ptr<Truth> make_truth(const json& j, const Scene& s, const std::string& where) {
  if (!j.is_object() || j.size() != 1)
    throw InputError(where + ": must be an object with exactly one truth kind");
  const std::string kind = j.begin().key();
  ObjectReader r(j.begin().value(), where + "." + kind);
  const Factory* make = registry().find(kind);
  if (!make) {
    std::string kinds;
    for (const auto& k : registry().kinds())
      kinds += (kinds.empty() ? "" : ", ") + k;
    throw InputError(where + ": unknown truth \"" + kind + "\" (" + kinds + ")");
  }
  auto t = (*make)(r, s, where);
  r.finish();
  return t;
}

}  // namespace demkit::cases
