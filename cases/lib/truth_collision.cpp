#include "cases/lib/truth_collision.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "demkit/oracles/closed_forms.hpp"
#include "input/oracle_law.hpp"

namespace demkit::cases::scene_view {

using input::InputError;

const input::HertzMindlinPairBlock* pair_hm_block(const Scene& s, int ta, int tb) {
  if (s.pair_blocks.empty()) return nullptr;
  const auto& h = s.pair_block(ta, tb, s.where).hertz_mindlin;
  return h ? &*h : nullptr;
}

const input::LawBlock& pair_law_block(const Scene& s, int ta, int tb, const std::string& where) {
  return *s.pair_block(ta, tb, where).eepa;
}

double e_star_of_pair(const input::HertzMindlinPairBlock& h) {
  const double E = oracles::youngs_modulus(h.G, h.nu);
  return oracles::effective_youngs_modulus(E, h.nu, E, h.nu);
}

double e_star_of(const input::HertzMindlinBlock& h) {
  return oracles::effective_youngs_modulus(oracles::youngs_modulus(h.G, h.nu), h.nu,
                                           oracles::youngs_modulus(h.G_wall, h.nu_wall), h.nu_wall);
}

namespace {

// The e of one contact with mass m*/k whose dashpot equals the dashpot of m* (k parallel contacts).
double equivalent_e(double e, int k, const std::string& where) {
  if (k == 1 || e >= 1) return e;
  const double r = std::numbers::pi / std::log(e);
  const double q = (1 + r * r) / k - 1;
  if (!(q > 0))
    throw InputError(where + ": " + std::to_string(k) + " parallel contacts with e = " + num(e) +
                     " are overdamped; no equivalent single contact");
  return std::exp(-std::numbers::pi / std::sqrt(q));
}

}  // namespace

CollisionTruth collision_truth(const Scene& s, const Between& t, int contacts, bool trajectory,
                               const std::string& where) {
  const auto& sys = s.system;
  const auto& B = sys.bodies;
  const Approach ap = approach(sys, t);
  if (!(ap.v0 > 0))
    throw InputError(where + ": the bodies do not approach at t = 0 (v0 = " + num(ap.v0) + " m/s)");
  CollisionTruth c;
  c.contacts = contacts;
  c.v0 = ap.v0;
  oracles::CollisionOptions oo;
  oo.want_trajectory = trajectory;
  oo.samples = 2000;
  const auto sa = spheres_of(sys, t.a);
  if (t.wall) {
    const ref::scene::WallLawBlock& w = s.wall_blocks[t.w];
    c.mass_star = B.mass[t.a];
    c.lambda = 1;
    if (contacts != 1) throw InputError(where + ": contacts > 1 only between two bodies");
    if (w.hertz_mindlin) {
      const double E = e_star_of(*w.hertz_mindlin), R = sys.spheres.radius[sa[0]];
      c.result = oracles::hertz_mindlin_collision(E, R, c.mass_star, w.hertz_mindlin->e, ap.v0, oo);
      const double K = 4.0 / 3.0 * E * std::sqrt(R);
      c.elastic = [K](double d) { return d > 0 ? K * d * std::sqrt(d) : 0.0; };
      c.mu = w.hertz_mindlin->mu_wall;
      c.hertz = true;
      c.law_text = "Hertz–Mindlin wall, E* = " + num(E) + " Pa, R = " + num(R) +
                   " m, m = " + num(c.mass_star) + " kg, e = " + num(w.hertz_mindlin->e);
    } else {
      c.result = oracles::collide(input::to_oracle_law(*w.linear, c.mass_star), ap.v0, oo);
      const double k = w.linear->k1;
      c.elastic = [k](double d) { return k * d; };
      c.mu = w.linear->mu;
      c.law_text = "linear wall, k = " + num(k) + " N/m, m = " + num(c.mass_star) + " kg";
    }
    return c;
  }
  const auto sb = spheres_of(sys, t.b);
  const int ta = sys.spheres.type[sa[0]], tb = sys.spheres.type[sb[0]];
  c.mass_star = reduced_mass(B, t.a, t.b);
  if (const auto* hm = pair_hm_block(s, ta, tb)) {
    if (contacts != 1 || sa.size() != 1 || sb.size() != 1)
      throw InputError(where +
                       ": a Hertz–Mindlin pair truth needs two one-sphere bodies (one contact)");
    const double E = e_star_of_pair(*hm), Ra = sys.spheres.radius[sa[0]],
                 Rb = sys.spheres.radius[sb[0]];
    const double R = Ra * Rb / (Ra + Rb);
    c.result = oracles::hertz_mindlin_collision(E, R, c.mass_star, hm->e, ap.v0, oo);
    const double K = 4.0 / 3.0 * E * std::sqrt(R);
    c.elastic = [K](double d) { return d > 0 ? K * d * std::sqrt(d) : 0.0; };
    c.lambda = 0.5;
    c.mu = hm->mu;
    c.hertz = true;
    c.law_text = "Hertz–Mindlin pair law, E* = " + num(E) + " Pa, R* = " + num(R) +
                 " m, m* = " + num(c.mass_star) + " kg, e = " + num(hm->e);
    return c;
  }
  const input::LawBlock& l = pair_law_block(s, ta, tb, where);
  oracles::Law law = input::to_oracle_law(l, c.mass_star / contacts);
  law.e = equivalent_e(l.e, contacts, where);
  c.result = oracles::collide(law, ap.v0, oo);
  c.lambda = 0.5;
  c.mu = l.mu;
  if (l.k1 == l.k2 && l.f0 == 0 && l.kadh == 0) {
    const double k = l.k1, n = l.n;
    c.elastic = [k, n](double d) { return d > 0 ? k * std::pow(d, n) : 0.0; };
  }
  c.law_text =
      "pair law k1 = " + num(l.k1) + ", k2 = " + num(l.k2) + ", f0 = " + num(l.f0) +
      ", kadh = " + num(l.kadh) + ", n = " + num(l.n) + ", e = " + num(l.e) +
      ", m* = " + num(c.mass_star) + " kg" +
      (contacts > 1 ? " over " + std::to_string(contacts) + " parallel contacts (m*/" +
                          std::to_string(contacts) + ", equivalent e = " + num(law.e, 6) + ")"
                    : "");
  return c;
}

SlidingAnswer sliding_impact(const Scene& s, const Between& bt, const SlidingQuery& q,
                             const std::string& where) {
  const auto& sys = s.system;
  const auto& B = sys.bodies;
  const auto c = collision_truth(s, bt, 1, true, where);
  if (c.result.stuck) throw InputError(where + ": the oracle says the bodies stick");
  if (!c.elastic)
    throw InputError(
        where + ": sliding_impact needs an elastic law without adhesion (k1 = k2, f0 = kadh = 0)");
  const Approach ap = approach(sys, bt);
  const V3 n = ap.n;  // from B to A
  const std::uint32_t a = bt.a;
  const double Ra = sys.spheres.radius[spheres_of(sys, a)[0]];
  const double ma = B.mass[a], Ia = B.inertia[a].x();
  double Rb = 0, mb = std::numeric_limits<double>::infinity(), Ib = 0;
  V3 vb = V3::Zero(), wb = V3::Zero();
  const bool b_moves = !bt.wall && std::isfinite(B.mass[bt.b]);
  if (!bt.wall) {
    Rb = sys.spheres.radius[spheres_of(sys, bt.b)[0]];
    mb = B.mass[bt.b];
    Ib = B.inertia[bt.b].x();
    vb = B.velocity[bt.b];
    wb = B.omega[bt.b];
  } else {
    vb = sys.walls.velocity[bt.w];
  }
  if (spheres_of(sys, a).size() != 1 || (!bt.wall && spheres_of(sys, bt.b).size() != 1))
    throw InputError(where + ": sliding_impact needs one-sphere bodies");
  // contact-point slip of A relative to B at the start
  const V3 vca = B.velocity[a] + B.omega[a].cross(-Ra * n);
  const V3 vcb = vb + wb.cross(Rb * n);
  V3 slip = vca - vcb;
  slip -= slip.dot(n) * n;
  if (!(slip.norm() > 0)) throw InputError(where + ": no initial slip (use oracle_collision)");
  const V3 sh = slip.normalized();
  const double e_n = c.result.restitution;
  const double Jn = c.mass_star * (1 + e_n) *
                    c.v0;  // = integral of the elastic force (the dashpot integrates to 0)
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
  const double Ha = c.mu * (Ra * Jn - c.lambda * dF),
               Hb = c.mu * (Rb * Jn - c.lambda * dF);  // angular impulses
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
    throw InputError(
        where + ": the slip stops during the contact (final slip " + num(slip2.dot(sh)) +
        " m/s): not a gross-sliding impact, its outcome depends on the tangential stiffness");
  SlidingAnswer t;
  if (q.of == "velocity")
    t.value = va.dot(q.along);
  else if (q.of == "omega")
    t.value = wa.dot(q.along);
  else if (q.of == "tangential_restitution")
    t.value = va.dot(q.along) / B.velocity[a].dot(q.along);
  else {
    const V3 vc = va + wa.cross(-Ra * q.normal);
    t.value = std::atan2(vc.dot(q.tangent), vc.dot(q.normal)) * 180 / std::numbers::pi;
  }
  t.why = "closed form: rigid-body impulses of a collision sliding throughout (J_n = m* (1 + e_n) "
          "v0 with e_n = " +
          num(e_n, 6) + " from the oracle, friction impulse mu J_n, lever R - " + num(c.lambda) +
          " delta(t) integrated along the oracle's trajectory; " + c.law_text +
          ", mu = " + num(c.mu) + ", v0 = " + num(c.v0) + " m/s, final slip " + num(slip2.dot(sh)) +
          " m/s > 0; check "
          "|int F_el dt - J_n| / J_n = " +
          num(std::abs(F - Jn) / Jn, 2) + ")";
  return t;
}

}  // namespace demkit::cases::scene_view
