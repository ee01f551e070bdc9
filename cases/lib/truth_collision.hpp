// The collision truths of scene cases (internal to cases/lib): the oracle's answer for the
// collision of two bodies or of a body and a wall, from the scene's own law blocks, and the
// rigid-body impulses of a collision that slides throughout (Chung & Ooi's gross-sliding regime).
#pragma once

#include <functional>
#include <string>

#include "cases/lib/scene_view.hpp"
#include "demkit/oracles/collision.hpp"
#include "input/law_block.hpp"

namespace demkit::cases::scene_view {

// The Hertz–Mindlin pair block of types (ta, tb), or nullptr (EEPA pair, or no materials).
const input::HertzMindlinPairBlock* pair_hm_block(const Scene& s, int ta, int tb);
// The EEPA law block of types (ta, tb); throws (naming where) without materials.
const input::LawBlock& pair_law_block(const Scene& s, int ta, int tb, const std::string& where);
// E* of two particles of one material (G, nu): 1/E* = 2 (1 - nu^2)/E.
double e_star_of_pair(const input::HertzMindlinPairBlock& h);
// E* of a particle on a Hertz–Mindlin wall.
double e_star_of(const input::HertzMindlinBlock& h);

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

// `contacts` identical contacts in parallel (pairs only): the same ODE as one contact with m*/k
// and the e that keeps the dashpot of m*.
CollisionTruth collision_truth(const Scene& s, const Between& t, int contacts, bool trajectory,
                               const std::string& where);

// What a sliding-impact truth reports about body A after the collision.
struct SlidingQuery {
  std::string of;  // velocity | omega | tangential_restitution | rebound_angle
  V3 along = V3::UnitX(), normal = V3::UnitZ(), tangent = V3::UnitX();
};
struct SlidingAnswer {
  double value = 0;
  std::string why;
};
SlidingAnswer sliding_impact(const Scene& s, const Between& t, const SlidingQuery& q,
                             const std::string& where);

}  // namespace demkit::cases::scene_view
