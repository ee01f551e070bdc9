// One contact law for every contact of the reference solver: between two particles (PairLaw,
// one per type pair in a types x types table) and between a particle and a wall (WallLaw, one per
// wall). A law is a kind and its coefficients; contact_force() is the one place where the normal
// and tangential forces of a contact are assembled, for the pair kernel, the wall pass and the
// two-body drivers alike. What differs between a pair and a wall contact is kinematics only:
//
//   pair: normal from j to i, v_rel = velocity of i minus that of j at the contact point,
//         m* = mi mj/(mi + mj), R* = Ri Rj/(Ri + Rj);
//   wall: normal from the wall to the sphere, v_rel = sphere velocity at the contact point minus
//         the wall's, m* = the body mass, R* = the sphere radius.
//
// Kinds:
//   eepa           SPEC §1–3: EEPA normal force (plastic history in NormalState), incremental
//                  tangential spring with dashpot and Coulomb limit (eq13, total-normal or
//                  positive-normal). A linear wall is this law with k1 = k2 and f0 = kadh = 0 (no
//                  history).
//   hertz_mindlin  SPEC §4: Hertz normal force with its damping, Mindlin's no-slip tangential
//                  spring capped at mu * F_elastic; no history in NormalState.
//
// Rolling friction (SPEC §3) acts on each body of a contact with its own lever arm (the distance
// from the contact point to that body's centre of mass) and its own no-reversal cap; both are
// per contact and per body, so they are arguments of rolling_couple(), not part of the law.
//
// Specialisation stays compile-time: contact_force<Tangential, Eepa, Hertz> compiles only the
// kinds a scene holds (both true: one predictable branch on law.kind per contact).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>

#include "reference/contact/eepa.hpp"
#include "reference/contact/hertz_mindlin.hpp"
#include "reference/contact/params.hpp"
#include "reference/contact/rolling.hpp"
#include "reference/contact/tangential.hpp"
#include "reference/contact/vec3.hpp"

namespace demkit::ref {

enum class LawKind : std::uint8_t { eepa, hertz_mindlin };

struct ContactLaw {
  LawKind kind = LawKind::eepa;
  EepaCoeffs eepa{};           // kind == eepa
  HertzMindlinCoeffs hm{};     // kind == hertz_mindlin
  bool tangential = false;     // has a tangential force (eepa: mu > 0 and kt > 0; HM: mu > 0)
  bool clamp_tension = false;  // f_n = max(f_n, 0) (eepa: eepa.clamp_tension, limit_force)
  double mu_r = 0.0;           // rolling friction coefficient (SPEC §3); 0: none
};

// The law between two particle types.
struct PairLaw : ContactLaw {};
// The law between a wall and the particles (the wall is an infinite mass).
struct WallLaw : ContactLaw {};

PairLaw make_pair_law(const EepaParams& p);
// SPEC §4 between two particles of shear modulus G and Poisson ratio nu (E* = E/(2 (1 - nu^2)),
// G* = G/(2 (2 - nu))), friction mu, restitution e.
PairLaw make_hertz_mindlin_pair_law(double G, double nu, double mu, double e);
// SPEC §4 wall; clamp_tension: f_n = max(f_n, 0); mu_r: wall rolling friction (default 0).
WallLaw make_wall_law(const HertzMindlinParams& p, bool clamp_tension = false, double mu_r = 0.0);
// A linear spring–dashpot wall: k1 = k2, f0 = kadh = 0 required (std::invalid_argument).
WallLaw make_linear_wall_law(const EepaParams& p);

struct ContactKinematics {
  Eigen::Vector3d normal;    // unit normal, from the other body (or the wall) towards body i
  Eigen::Vector3d v_rel;     // velocity of body i relative to the other at the contact point
  double delta = 0.0;        // overlap, > 0
  double m_star = 0.0;       // effective mass (Hertz–Mindlin dashpots)
  double sqrt_m_star = 0.0;  // sqrt(m*) (EEPA dashpots)
  double R_star = 0.0;       // effective radius (Hertz–Mindlin)
  double dt = 0.0;
};

struct ContactForce {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // on body i (j or the wall takes -force)
  Eigen::Vector3d f_t = Eigen::Vector3d::Zero();    // its tangential part
  double f_n = 0.0;                                 // normal force applied (+ repulsive)
  double f_hys = 0.0;  // EEPA hysteretic force; Hertz–Mindlin elastic force (rolling uses it)
  Branch branch = Branch::free;
  bool sliding = false;
};

// The EEPA force of one contact: eepa_normal_step() (normal spring, dashpot, clamp),
// coulomb_limit() and tangential_step() in the one order every path uses (Lanes = true: across
// SIMD lanes, the batched passes; false: one contact at a time, contact_force()). n: unit normal
// towards body i; v_rel: velocity of body i relative to the other at the contact point; sqrt_m:
// sqrt(m*); dpn: the plastic history delta_p^n; spring: the tangential spring, replaced by the new
// one (not read or written unless Tangential). Linear: n = chi = 1 known at compile time. The
// result holds plain doubles (see PairContact, kinematics.hpp).
struct EepaContact {
  double fx, fy, fz;  // force on body i
  double tx, ty, tz;  // its tangential part (0 unless Tangential)
  NormalStep normal;
  bool sliding;
  Vec3 force() const { return {fx, fy, fz}; }
  Vec3 f_t() const { return {tx, ty, tz}; }
};
template <bool Lanes, bool Tangential, bool Linear = false>
[[gnu::always_inline]] inline EepaContact
eepa_contact(const EepaCoeffs& c, FrictionLimit limit, const Vec3& n, const Vec3& v_rel,
             double delta, double sqrt_m, double dpn, Vec3& spring, double dt) {
  const double vn = dot(v_rel, n);
  // One contact at a time: the powers of a positive overlap only (not read when apart).
  const Powers p = Lanes || delta > 0.0 ? eepa_powers<Linear>(c, delta) : Powers{0.0, 0.0};
  const NormalStep s = eepa_normal_step<Lanes>(c, eepa_beta_n(c, sqrt_m), dpn, delta, p, -vn);
  const Vec3 f_normal = s.f_n * n;
  if constexpr (!Tangential) {
    return {f_normal.x, f_normal.y, f_normal.z, 0, 0, 0, s, false};
  } else {
    const double fct = coulomb_limit(c, limit, s.f_n, s.f_hys, p.dc);
    const Vec3 v_t = v_rel - vn * n;
    Vec3 f_t;
    const bool slide =
        tangential_step<Lanes>(c.kt, eepa_beta_t(c, sqrt_m), fct, spring, n, v_t, dt, f_t);
    const Vec3 f = f_normal + f_t;
    return {f.x, f.y, f.z, f_t.x, f_t.y, f_t.z, s, slide};
  }
}

// Normal + tangential force of one touching contact (delta > 0). `normal` holds the plastic
// history (EEPA), `tangential` the spring; both are updated. Tangential = false: the scene has no
// tangential force anywhere and `tangential` is not touched.
template <bool Tangential, bool Eepa = true, bool Hertz = true>
[[gnu::always_inline]] inline ContactForce
contact_force(const ContactLaw& law, const ContactKinematics& k, NormalState& normal,
              TangentialState& tangential) {
  static_assert(Eepa || Hertz, "contact_force: no law kind compiled");
  ContactForce r;
  const Eigen::Vector3d& n = k.normal;
  const bool hertz = Hertz && (!Eepa || law.kind == LawKind::hertz_mindlin);
  if (hertz) {
    const double vn = k.v_rel.dot(n);
    const HertzNormal hn = hertz_normal(law.hm, k.R_star, k.m_star, k.delta, -vn);
    r.f_hys = hn.f_elastic;
    r.f_n = clamp_tension(law.clamp_tension, hn.f_n);
    r.force = r.f_n * n;
    if constexpr (Tangential) {
      if (law.tangential) {
        const TangentialForce tf =
            hertz_mindlin_tangential(law.hm, hn, k.m_star, tangential, n, k.v_rel - vn * n, k.dt);
        r.f_t = tf.f_t;
        r.sliding = tf.sliding;
        r.force += tf.f_t;
      }
    }
    return r;
  }
  if constexpr (Eepa) {
    const EepaCoeffs& c = law.eepa;
    const FrictionLimit limit = c.friction_limit;
    const auto assign = [&](const EepaContact& e) {
      r.force = e.force().eigen();
      r.f_t = e.f_t().eigen();
      r.f_n = e.normal.f_n;
      r.f_hys = e.normal.f_hys;
      r.branch = e.normal.branch;
      r.sliding = e.sliding;
      normal.delta_p_n = e.normal.delta_p_n;
    };
    const Vec3 n3(n), v3(k.v_rel);
    if (Tangential && law.tangential) {
      Vec3 spring(tangential.f_ts);
      assign(eepa_contact<false, true>(c, limit, n3, v3, k.delta, k.sqrt_m_star, normal.delta_p_n,
                                       spring, k.dt));
      tangential.f_ts = spring.eigen();
    } else {
      Vec3 unused;
      assign(eepa_contact<false, false>(c, limit, n3, v3, k.delta, k.sqrt_m_star, normal.delta_p_n,
                                        unused, k.dt));
    }
  }
  return r;
}

// Rolling couple on one body of a contact (SPEC §3): -mu_r |f_hys| R omega_hat, R = distance from
// the contact point to that body's centre of mass, capped at tau_stop (the torque that stops the
// body's spin in one step: rolling_stop_torque).
[[gnu::always_inline]] inline Eigen::Vector3d rolling_couple(const ContactLaw& law,
                                                             const ContactForce& f, double R,
                                                             const Eigen::Vector3d& omega,
                                                             double tau_stop) {
  return rolling_torque(law.mu_r, f.f_hys, R, omega, tau_stop);
}

}  // namespace demkit::ref
