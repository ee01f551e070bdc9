// Scene cases (kind "scene", cases/assembly/*.json): a multi-body scene run by the reference
// solver (reference/scene), and a "measure" block naming, for every reported quantity, what is
// read from the run (probe), where its expected value comes from (truth) and how its tolerance
// is set (tolerance). The truth never comes from the solver under test, except a seed ensemble,
// which the golden labels as a regression value with its scatter.
//
//   { "case": "assembly/<name>", "description": "...", "labels": ["assembly"], "kind": "scene",
//     "scene": { ...reference/scene/scene.hpp format... },
//     "measure": { "<quantity>": { "probe": PROBE, "truth": TRUTH, "tolerance": TOLERANCE,
//                                  "note": "optional text for the golden's why" }, ... } }
//
// Bodies are named by "name" or index; "between": [A, B] names a body pair or a body and
// "wall:NAME" (plane or disk). n is the unit normal from B to A at t = 0 (the wall normal), v0
// the initial approach speed -(v_A - v_B).n.
//
// PROBE (one key):
//   restitution {between}        (v_A - v_B).n at the end / -v0
//   contact_time {between}       steps with A and B touching x dt
//   max_overlap {between}        largest sphere overlap between A and B (geometric)
//   max_normal_force {between}   largest contact force on A along n
//   final {body, of: velocity|omega|position, along: [..]}      value at the end, projected
//   final_ratio {body, of: velocity|omega, along}              end / start, projected
//   rebound_angle {body, normal, tangent}   atan2(v_c.t, v_c.n) in degrees at the end, v_c the
//                                velocity of the sphere's point -R normal (one-sphere bodies)
//   overlap {body, wall}         overlap of the body's spheres with the wall at the end (max)
//   acceleration {body, along, from, to}   (v(to) - v(from)).along / (to - from)
//   energy_drift {}              max over steps |E(t) - E(0)| / |E(0)|, E = kinetic + gravity
//   angular_momentum_drift {}    max over steps |L(t) - L(0)| / |L(0)|, L about the origin
//   quaternion_norm_drift {}     max over steps and bodies ||q| - 1|
//   mean_wall_load {wall, from, to}   mean normal load over the steps in [from, to]
//   wall_load {wall}             normal load at the end
//   max_force_on {body, along}   largest contact force on the body along `along` (fixed bodies too)
//   time_of_max_force_on {body, along}
//   coordination {at}            Z = 2 N_pairs / N over the free bodies at time `at` (end if
//   omitted) kinetic_to_potential {}      KE / PE at the end (PE datum z = 0 along -g)
// TRUTH (one key):
//   oracle_collision {between, output: restitution|contact_time|max_overlap|max_force, contacts: 1}
//        oracles::collide with the pair's law block and m* of the two bodies (k identical
//        contacts in parallel: the same ODE as one contact with m*/k and the e that keeps the
//        dashpot of m*); a Hertz–Mindlin wall: oracles::hertz_mindlin_collision with E* from
//        the wall block (R = sphere radius, m* = body mass); a linear wall: collide, m* = mass
//   hertz_impact {between, output: max_overlap|max_force|contact_time}  undamped Hertz closed
//        form (walls: E* from the block; pairs: an elastic n = 1.5 law, E* sqrt(R*) = 3 k1 / 4)
//   sliding_impact {body, against, of: velocity|omega|rebound_angle|tangential_restitution,
//        along | normal+tangent}  rigid-body impulses of a collision that slides throughout:
//        J_n = m* (1 + e_n) v0 (e_n from the oracle above), friction impulse mu J_n against the
//        initial slip, angular impulse with the lever R - lambda delta(t) (lambda = 1 on a wall,
//        1/2 between spheres, integrated along the oracle's trajectory); refuses a case whose
//        slip would stop (then the answer depends on the tangential stiffness)
//   static_overlap {body, wall}  Hertz (3 m g_n / (4 E* sqrt(R)))^(2/3), linear m g_n / k
//   rolling_incline {body, wall, along}   a = (g_t - mu_r g_n) / (1 + I / (m rho^2)), rho = R -
//   delta initial {body, of: velocity|omega, along}   the value at t = 0 (a quantity that must not
//   change) weight {}                    sum of m |g| over the free bodies zero {} 0 (a
//   conservation law) published {value, source}    a number from the literature ensemble {seeds:
//   [..]}       regression: mean of the probe over the seeds (golden only)
// TOLERANCE:
//   {abs_tol | rel_tol, why}     stated
//   {dt_study: {scale: 2, safety: 10, floor_rel: 1e-8, floor_abs: 0, expected_order: 1}}
//        the case is also run at scale x dt; tolerance = safety x max(e(dt), e(scale dt) /
//        scale^expected_order), e = |reference - truth| (a contact starting and ending inside a
//        step makes e depend on the phase: the coarse run guards against a lucky one)
//   {ensemble: {k: 3, floor_abs: 0, floor_rel: 0}}   k x the sample standard deviation
// Code: probes.cpp (one type per probe kind, a registry), truths.cpp and truth_collision.cpp
// (likewise for truths), scene_golden.cpp (tolerances, the golden), scene_case.cpp (read, run).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "input/json_reader.hpp"

namespace demkit::cases {

struct Case;
struct CaseResult;
struct RunOptions;

struct SceneSpec {
  nlohmann::json scene;    // the scene object
  std::string where;       // "<file>: scene"
  nlohmann::json measure;  // the measure object (validated by read_scene_spec)
};

// Reads "scene" and "measure" from the case object and validates both (loads the scene once).
SceneSpec read_scene_spec(input::ObjectReader& top, const std::string& file);

CaseResult run_scene_case(const Case& c, const SceneSpec& s, const RunOptions& opt);

// The golden: truths, tolerances (running the dt studies and seed ensembles it needs).
nlohmann::json make_scene_golden(const Case& c, const SceneSpec& s);

}  // namespace demkit::cases
