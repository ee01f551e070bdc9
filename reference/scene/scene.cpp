#include "reference/scene/scene.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>

#include "reference/body/clump.hpp"
#include "reference/solver/builder.hpp"
#include "input/json_reader.hpp"
#include "input/law_block.hpp"

namespace demkit::ref::scene {
namespace {

using nlohmann::json;
using input::InputError;
using input::ObjectReader;
using V3 = Eigen::Vector3d;
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string num(double x) {
  std::ostringstream o;
  o.precision(6);
  o << x;
  return o.str();
}

V3 vec3(const json& v, const std::string& field) {
  if (!v.is_array() || v.size() != 3) throw InputError(field + ": must be an array of 3 numbers");
  V3 x;
  for (int i = 0; i < 3; ++i) {
    if (!v[i].is_number()) throw InputError(field + ": must be an array of 3 numbers");
    x[i] = v[i].get<double>();
    if (!std::isfinite(x[i])) throw InputError(field + ": must be finite");
  }
  return x;
}
V3 vec3(ObjectReader& r, const char* key) { return vec3(r.value(key), r.field(key)); }
V3 vec3_or(ObjectReader& r, const char* key, const V3& fallback) {
  return r.has(key) ? vec3(r, key) : fallback;
}
V3 unit3(ObjectReader& r, const char* key) {
  const V3 v = vec3(r, key);
  if (!(v.norm() > 0)) r.fail(key, "must be a non-zero vector");
  return v.normalized();
}
double positive(ObjectReader& r, const char* key) {
  const double x = r.number(key);
  if (!(x > 0)) r.fail(key, "must be > 0 (got " + num(x) + ")");
  return x;
}
double nonnegative(ObjectReader& r, const char* key) {
  const double x = r.number(key);
  if (!(x >= 0)) r.fail(key, "must be >= 0 (got " + num(x) + ")");
  return x;
}
std::uint64_t positive_int(ObjectReader& r, const char* key, std::uint64_t max = 1'000'000'000'000ull) {
  const auto& v = r.value(key);
  if (!v.is_number_integer() || v.get<long long>() <= 0 || static_cast<std::uint64_t>(v.get<long long>()) > max)
    r.fail(key, "must be a positive integer (<= " + std::to_string(max) + ")");
  return static_cast<std::uint64_t>(v.get<long long>());
}


EepaParams read_law_object(const json& j, const std::string& where) {
  ObjectReader r(j, where);
  const auto b = input::read_law(r);
  r.finish();
  return eepa_params(b);
}

// ---- shapes -------------------------------------------------------------------------------
struct Shape {
  bool sphere = false;
  bool paired = false;
  double d = 0, c = 0;           // paired particle
  std::vector<V3> centres;       // input frame
  std::vector<double> radii;
  std::string key;               // identity for the mass-property cache
};

Shape read_clump_object(const json& j, const std::string& where) {
  ObjectReader r(j, where);
  Shape s;
  if (r.has("spheres") == r.has("paired_particle"))
    r.fail("spheres", "give exactly one of \"spheres\" and \"paired_particle\"");
  if (r.has("paired_particle")) {
    ObjectReader p(r.value("paired_particle"), r.field("paired_particle"));
    s.paired = true;
    s.d = positive(p, "diameter");
    s.c = nonnegative(p, "centre_distance");
    if (s.c > s.d) p.fail("centre_distance", "must be <= diameter");
    p.finish();
    s.centres = {V3(0, 0, -0.5 * s.c), V3(0, 0, 0.5 * s.c)};
    s.radii = {0.5 * s.d, 0.5 * s.d};
  } else {
    const auto& a = r.value("spheres");
    if (!a.is_array() || a.empty()) r.fail("spheres", "must be a non-empty array of {centre, radius}");
    for (std::size_t i = 0; i < a.size(); ++i) {
      ObjectReader q(a[i], r.field("spheres") + "[" + std::to_string(i) + "]");
      s.centres.push_back(vec3(q, "centre"));
      s.radii.push_back(positive(q, "radius"));
      q.finish();
    }
  }
  r.finish();
  std::ostringstream k;
  k.precision(17);
  for (std::size_t i = 0; i < s.radii.size(); ++i)
    k << s.centres[i].transpose() << ' ' << s.radii[i] << ';';
  s.key = (s.paired ? "P" : "S") + k.str();
  return s;
}

Shape read_shape(ObjectReader& r, const std::map<std::string, Shape>& templates) {
  if (r.has("sphere") == r.has("clump")) r.fail("sphere", "give exactly one of \"sphere\" and \"clump\"");
  if (r.has("sphere")) {
    ObjectReader q(r.value("sphere"), r.field("sphere"));
    Shape s;
    s.sphere = true;
    s.radii = {positive(q, "radius")};
    s.centres = {V3::Zero()};
    q.finish();
    std::ostringstream k;
    k.precision(17);
    k << "R" << s.radii[0];
    s.key = k.str();
    return s;
  }
  const auto& c = r.value("clump");
  if (c.is_string()) {
    const auto it = templates.find(c.get<std::string>());
    if (it == templates.end()) r.fail("clump", "no template \"" + c.get<std::string>() + "\" in scene.templates");
    return it->second;
  }
  return read_clump_object(c, r.field("clump"));
}

Eigen::Quaterniond read_orientation(ObjectReader& r) {
  if (!r.has("orientation")) return Eigen::Quaterniond::Identity();
  ObjectReader o(r.value("orientation"), r.field("orientation"));
  Eigen::Quaterniond q;
  if (o.has("quaternion") == (o.has("axis") || o.has("angle")))
    o.fail("quaternion", "give either \"quaternion\" [w, x, y, z] or \"axis\" and \"angle\"");
  if (o.has("quaternion")) {
    const auto& a = o.value("quaternion");
    if (!a.is_array() || a.size() != 4) o.fail("quaternion", "must be [w, x, y, z]");
    double c[4];
    for (int i = 0; i < 4; ++i) {
      if (!a[i].is_number()) o.fail("quaternion", "must be [w, x, y, z]");
      c[i] = a[i].get<double>();
    }
    q = Eigen::Quaterniond(c[0], c[1], c[2], c[3]);
    if (!(q.norm() > 0) || !std::isfinite(q.norm())) o.fail("quaternion", "must be finite and non-zero");
    q.normalize();
  } else {
    const V3 axis = unit3(o, "axis");
    q = Eigen::Quaterniond(Eigen::AngleAxisd(o.number("angle"), axis));
  }
  o.finish();
  return q;
}

Eigen::Quaterniond random_orientation(SceneRandom& rng) {
  // Shoemake (1992): uniform on SO(3).
  const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1), t = 2 * std::numbers::pi;
  return Eigen::Quaterniond(b * std::cos(t * u3), a * std::sin(t * u2), a * std::cos(t * u2), b * std::sin(t * u3));
}

// ---- building --------------------------------------------------------------------------------
struct Bound {
  V3 centre;
  double radius;
};

class Builder {
 public:
  Builder(Scene& s, std::string where) : s_(s), where_(std::move(where)) {}

  const Clump& clump_of(const Shape& sh, double density) {
    std::ostringstream k;
    k.precision(17);
    k << sh.key << '|' << density;
    auto it = cache_.find(k.str());
    if (it != cache_.end()) return it->second;
    Clump c = sh.paired ? paired_particle(sh.d, sh.c, density)
                        : Clump::from_spheres(sh.centres, sh.radii, density);
    return cache_.emplace(k.str(), std::move(c)).first->second;
  }

  static double bounding_radius(const Shape& sh, const Clump* c) {
    if (sh.sphere) return sh.radii[0];
    if (c) return c->bounding_radius();
    double r = 0;
    for (std::size_t i = 0; i < sh.radii.size(); ++i) r = std::max(r, sh.centres[i].norm() + sh.radii[i]);
    return r;
  }

  std::uint32_t add_free(const Shape& sh, double density, std::uint8_t type, const V3& x,
                         const Eigen::Quaterniond& q, const V3& v, const V3& w) {
    DemSystem& S = s_.system;
    if (sh.sphere) return add_sphere_body(S, x, sh.radii[0], density, type, v, w);
    return add_clump_body(S, clump_of(sh, density), x, q, type, v, w);
  }

  std::uint32_t add_fixed(const Shape& sh, std::uint8_t type, const V3& x, const Eigen::Quaterniond& q,
                          const V3& v) {
    DemSystem& S = s_.system;
    const std::uint32_t b = S.bodies.add(kInf, V3::Zero(), x, q, v, V3::Zero());
    // Offsets are in the body frame, which is the input frame rotated by q.
    for (std::size_t i = 0; i < sh.radii.size(); ++i) S.spheres.add(b, sh.centres[i], sh.radii[i], type);
    if (sh.radii.size() > 1 || sh.centres[0].squaredNorm() > 0) S.rotation = RotationMode::rigid;
    return b;
  }

  Scene& s_;
  std::string where_;
  std::map<std::string, Clump> cache_;
};

MotionSegment read_wall_segment(const json& j, const std::string& where) {
  if (j.is_string()) {
    if (j.get<std::string>() == "remove") return MotionSegment::remove();
    throw InputError(where + ": a segment is {\"move\": [..], \"until\": ..}, {\"hold\": T} or \"remove\"");
  }
  ObjectReader r(j, where);
  if (r.has("hold")) {
    const double T = nonnegative(r, "hold");
    r.finish();
    return MotionSegment::hold_for(T);
  }
  if (!r.has("move")) r.fail("move", "a segment is {\"move\": [..], \"until\": ..}, {\"hold\": T} or \"remove\"");
  const V3 v = vec3(r, "move");
  const auto& u = r.value("until");
  MotionSegment m;
  if (u.is_string()) {
    const std::string s = u.get<std::string>();
    if (s == "leaves_sample") m = MotionSegment::until_free(v);
    else if (s == "never") m = MotionSegment::forever(v);
    else r.fail("until", "must be \"leaves_sample\", \"never\" or an object {time|travel|force|stress|force_falls_to|stress_falls_to: x}");
  } else {
    ObjectReader q(u, r.field("until"));
    if (q.has("time")) m = MotionSegment::move_for(v, nonnegative(q, "time"));
    else if (q.has("travel")) m = MotionSegment::move_by(v, nonnegative(q, "travel"));
    else if (q.has("force")) m = MotionSegment::until_force(v, q.number("force"));
    else if (q.has("stress")) m = MotionSegment::until_stress(v, q.number("stress"));
    else if (q.has("force_falls_to")) m = MotionSegment::until_force_falls(v, q.number("force_falls_to"));
    else if (q.has("stress_falls_to")) m = MotionSegment::until_stress_falls(v, q.number("stress_falls_to"));
    else q.fail("time", "give one of time, travel, force, stress, force_falls_to, stress_falls_to");
    q.finish();
  }
  r.finish();
  return m;
}

std::vector<BodySegment> read_body_program(const json& a, const std::string& where) {
  if (!a.is_array() || a.empty()) throw InputError(where + ": must be a non-empty array of segments");
  std::vector<BodySegment> segs;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string w = where + "[" + std::to_string(i) + "]";
    ObjectReader r(a[i], w);
    BodySegment s;
    if (r.has("hold")) {
      s.duration = nonnegative(r, "hold");
    } else {
      s.velocity = vec3(r, "move");
      if (r.has("for")) s.duration = nonnegative(r, "for");
      else if (i + 1 == a.size()) s.duration = kInf;
      else r.fail("for", "missing (only the last segment may run forever)");
    }
    r.finish();
    segs.push_back(s);
  }
  return segs;
}

OutputColumn read_column(const std::string& c, const Scene& s, const std::string& where) {
  using K = OutputColumn::Kind;
  OutputColumn col;
  col.name = c;
  static const std::map<std::string, K> plain = {
      {"t", K::time}, {"step", K::step}, {"kinetic_energy", K::kinetic_energy},
      {"potential_energy", K::potential_energy}, {"coordination", K::coordination},
      {"sphere_contacts", K::sphere_contacts}, {"body_contacts", K::body_contacts},
      {"tensile_contacts", K::tensile_contacts}, {"mean_tensile_force", K::mean_tensile_force}};
  if (auto it = plain.find(c); it != plain.end()) {
    col.kind = it->second;
    return col;
  }
  const auto dot = c.rfind('.');
  const bool wall = c.rfind("wall:", 0) == 0, body = c.rfind("body:", 0) == 0;
  if ((wall || body) && dot != std::string::npos && dot > 5) {
    const std::string name = c.substr(5, dot - 5);
    col.field = c.substr(dot + 1);
    if (wall) {
      static const std::set<std::string> f = {"load", "stress", "contacts", "x", "y", "z", "fx", "fy", "fz"};
      const auto w = s.find_wall(name);
      if (!w) throw InputError(where + ": \"" + c + "\": no wall named \"" + name + "\"");
      if (!f.contains(col.field))
        throw InputError(where + ": \"" + c + "\": wall fields are load, stress, contacts, x, y, z, fx, fy, fz");
      col.kind = K::wall;
      col.index = static_cast<std::uint32_t>(*w);
      return col;
    }
    static const std::set<std::string> f = {"x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz", "fx", "fy", "fz"};
    const auto b = s.find_body(name);
    if (!b) throw InputError(where + ": \"" + c + "\": no body named \"" + name + "\"");
    if (!f.contains(col.field))
      throw InputError(where + ": \"" + c + "\": body fields are x, y, z, vx, vy, vz, wx, wy, wz, fx, fy, fz");
    col.kind = K::body;
    col.index = *b;
    return col;
  }
  throw InputError(where + ": unknown column \"" + c +
                   "\" (t, step, kinetic_energy, potential_energy, coordination, sphere_contacts, body_contacts, "
                   "tensile_contacts, mean_tensile_force, wall:NAME.FIELD, body:NAME.FIELD)");
}

void read_outputs(ObjectReader& top, Scene& s) {
  if (!top.has("outputs")) return;
  ObjectReader o(top.value("outputs"), top.field("outputs"));
  auto relative_path = [](ObjectReader& r, const char* key) {
    const std::string p = r.string(key);
    if (p.empty() || p.front() == '/' || p.find("..") != std::string::npos)
      r.fail(key, "must be a relative path inside the output directory");
    return p;
  };
  if (o.has("csv")) {
    ObjectReader c(o.value("csv"), o.field("csv"));
    s.outputs.csv_file = relative_path(c, "file");
    s.outputs.csv_every = positive_int(c, "every");
    const auto& cols = c.value("columns");
    if (!cols.is_array() || cols.empty()) c.fail("columns", "must be a non-empty array of column names");
    for (std::size_t i = 0; i < cols.size(); ++i) {
      const std::string w = c.field("columns") + "[" + std::to_string(i) + "]";
      if (!cols[i].is_string()) throw InputError(w + ": must be a string");
      s.outputs.columns.push_back(read_column(cols[i].get<std::string>(), s, w));
    }
    c.finish();
  }
  if (o.has("vtk")) {
    ObjectReader v(o.value("vtk"), o.field("vtk"));
    s.outputs.vtk_prefix = relative_path(v, "prefix");
    s.outputs.vtk_every = positive_int(v, "every");
    v.finish();
  }
  o.finish();
}

// ---- time step rules --------------------------------------------------------------------------
struct LawStiffness {
  double k_normal, k_max, mass_star, mass;
  std::string name;
};

double reference_speed(const Scene& s) {
  const auto& B = s.system.bodies;
  const auto& S = s.system.spheres;
  std::vector<double> reach(B.size(), 0.0);
  for (std::size_t i = 0; i < S.size(); ++i) {
    const std::uint32_t b = S.body[i];
    reach[b] = std::max(reach[b], (S.position[i] - B.position[b]).norm() + S.radius[i]);
  }
  double v = 1e-3;
  for (std::size_t b = 0; b < B.size(); ++b)
    v = std::max(v, B.velocity[b].norm() + B.omega[b].norm() * reach[b]);
  for (const auto& p : s.programs)
    for (const auto& seg : p.segments) v = std::max(v, seg.velocity.norm());
  for (const auto& prog : s.system.walls.program)
    for (const auto& seg : prog) v = std::max(v, seg.velocity.norm());
  const double g = s.system.gravity.norm();
  if (g > 0 && S.size() > 0) {
    const V3 down = s.system.gravity / g;
    double lo = kInf, hi = -kInf;
    for (const auto& x : S.position) {
      lo = std::min(lo, x.dot(down));
      hi = std::max(hi, x.dot(down));
    }
    for (const auto& w : s.system.walls.geometry) {
      lo = std::min(lo, w.point.dot(down));
      hi = std::max(hi, w.point.dot(down));
    }
    v = std::max(v, std::sqrt(2 * g * (hi - lo)));
  }
  return v;
}

std::vector<LawStiffness> law_stiffnesses(const Scene& s, const std::vector<std::string>& pair_names,
                                          const std::vector<std::string>& wall_names, double v) {
  std::vector<LawStiffness> out;
  const auto& B = s.system.bodies;
  double m_min = kInf;
  std::size_t free = 0;
  for (std::size_t b = 0; b < B.size(); ++b) {
    if (s.body_fixed[b]) continue;
    ++free;
    m_min = std::min(m_min, B.mass[b]);
  }
  // Two free bodies of mass m_min give the smallest m* (a free body on a fixed one has m* = m).
  const double mstar_pair = free >= 2 ? 0.5 * m_min : m_min;
  const int T = s.system.types;
  if (s.has_pair_law)
    for (int a = 0; a < T; ++a)
      for (int b = a; b < T; ++b) {
        if (s.system.pair_is_hertz_mindlin(static_cast<std::uint8_t>(a), static_cast<std::uint8_t>(b))) {
          // Hertz–Mindlin pair: stiffnesses at the Hertz peak overlap of the largest R* of the
          // two types (the stiffest contact) with the smallest m*.
          const HertzMindlinCoeffs& c = s.system.pair_law[static_cast<std::size_t>(a * T + b)].hm;
          const auto& SP = s.system.spheres;
          double ra = 0, rb = 0;
          for (std::size_t i = 0; i < SP.size(); ++i) {
            if (SP.type[i] == a) ra = std::max(ra, SP.radius[i]);
            if (SP.type[i] == b) rb = std::max(rb, SP.radius[i]);
          }
          if (!(ra > 0 && rb > 0)) continue;  // a type without spheres: never in contact
          const double Rs = ra * rb / (ra + rb);
          const double d = hertz_peak_overlap(c.E_star, Rs, mstar_pair, v);
          const double kn = 2 * c.E_star * std::sqrt(Rs * d), kt = 8 * c.G_star * std::sqrt(Rs * d);
          out.push_back({kn, std::max(kn, kt), mstar_pair, m_min, pair_names[static_cast<std::size_t>(a * T + b)]});
          continue;
        }
        const EepaCoeffs& l = s.system.law(static_cast<std::uint8_t>(a), static_cast<std::uint8_t>(b)).eepa;
        const double d = std::pow((l.n + 1) * mstar_pair * v * v / (2 * l.k1), 1.0 / (l.n + 1));
        const double kn = l.n == 1.0 ? l.k2 : l.n * l.k2 * std::pow(d, l.n - 1);
        const double ka = l.kadh > 0 ? (l.chi == 1.0 ? l.kadh : l.chi * l.kadh * std::pow(d, l.chi - 1)) : 0.0;
        out.push_back({kn, std::max({kn, ka, l.kt}), mstar_pair, m_min,
                       pair_names[static_cast<std::size_t>(a * T + b)]});
      }
  const auto& W = s.system.walls;
  const auto& S = s.system.spheres;
  for (std::size_t w = 0; w < W.size(); ++w) {
    if (W.law[w].kind == LawKind::eepa) {  // linear spring–dashpot
      const EepaCoeffs& l = W.law[w].eepa;
      out.push_back({l.k2, std::max(l.k2, l.kt), m_min, m_min, wall_names[w]});
      continue;
    }
    const HertzMindlinCoeffs& c = W.law[w].hm;
    std::set<std::pair<double, double>> seen;
    for (std::size_t i = 0; i < S.size(); ++i) {
      const std::uint32_t b = S.body[i];
      if (s.body_fixed[b]) continue;
      const double m = B.mass[b], r = S.radius[i];
      if (!seen.insert({m, r}).second) continue;
      const double d = hertz_peak_overlap(c.E_star, r, m, v);
      const double kn = 2 * c.E_star * std::sqrt(r * d), kt = 8 * c.G_star * std::sqrt(r * d);
      out.push_back({kn, std::max(kn, kt), m, m, wall_names[w] + " with a body of mass " + num(m) + " kg, sphere radius " + num(r) + " m"});
    }
  }
  return out;
}

void apply_time_step(ObjectReader& r, Scene& s, const std::vector<std::string>& pair_names,
                     const std::vector<std::string>& wall_names, const LoadOptions& opt) {
  const double v = reference_speed(s);
  const auto laws = law_stiffnesses(s, pair_names, wall_names, v);
  DtReport& d = s.dt_info;
  d.v_ref = v;
  d.dt_unstable = kInf;
  d.dt_warn = kInf;
  d.m_min = kInf;
  for (std::size_t b = 0; b < s.system.bodies.size(); ++b)
    if (!s.body_fixed[b]) d.m_min = std::min(d.m_min, s.system.bodies.mass[b]);
  std::string limit_text, warn_text;
  for (const auto& l : laws) {
    const double lim = std::sqrt(2 * l.mass_star / l.k_max);
    if (lim < d.dt_unstable) {
      d.dt_unstable = lim;
      d.limiting = l.name;
      limit_text = "sqrt(2 m*_min / k_max) = " + num(lim) + " s (m*_min = " + num(l.mass_star) + " kg, k_max = " +
                   num(l.k_max) + " N/m from " + l.name + ")";
    }
    const double w = 0.3 * std::sqrt(l.mass / l.k_max);
    if (w < d.dt_warn) {
      d.dt_warn = w;
      warn_text = "0.3 sqrt(m_min / k_max) = " + num(w) + " s (m_min = " + num(l.mass) + " kg, k_max = " +
                  num(l.k_max) + " N/m from " + l.name + ")";
    }
    d.k_ref = std::max(d.k_ref, l.k_normal);
  }
  if (r.has("dt") && r.has("dt_factor")) r.fail("dt", "give either dt (s) or dt_factor, not both");
  const char* field = r.has("dt") ? "dt" : "dt_factor";
  if (r.has("dt")) {
    d.dt = positive(r, "dt");
  } else {
    const double f = r.has("dt_factor") ? positive(r, "dt_factor") : 0.1;
    if (!(d.k_ref > 0) || !std::isfinite(d.m_min))
      r.fail("dt_factor", "needs a contact law and a body of finite mass (or give dt in s)");
    d.dt = f * std::sqrt(d.m_min / d.k_ref);
  }
  d.dt *= opt.dt_scale;
  const std::string scaled = opt.dt_scale != 1.0 ? " (after the dt study's scale " + num(opt.dt_scale) + ")" : "";
  if (d.dt > d.dt_unstable)
    r.fail(field, "dt = " + num(d.dt) + " s" + scaled + " is unstable: the rule is dt <= " + limit_text +
                      "; reduce " + field);
  if (d.dt > d.dt_warn)
    s.warnings.push_back(r.field(field) + ": dt = " + num(d.dt) + " s" + scaled + " exceeds " + warn_text +
                         " (accuracy, SPEC §5)");
  s.system.dt = d.dt;
  if (r.has("duration") == r.has("steps")) r.fail("duration", "give exactly one of duration (s) and steps");
  if (r.has("duration")) {
    const double T = positive(r, "duration");
    s.steps = static_cast<std::uint64_t>(std::ceil(T / d.dt - 1e-9));
  } else {
    const double n = static_cast<double>(positive_int(r, "steps")) / opt.dt_scale;
    s.steps = static_cast<std::uint64_t>(std::llround(n));
  }
  if (s.steps == 0 || s.steps > 2'000'000'000ull) r.fail(r.has("steps") ? "steps" : "duration", "gives " + std::to_string(s.steps) + " steps (must be 1 ... 2e9)");
}

}  // namespace

double hertz_peak_overlap(double E_star, double R, double m, double v) {
  return std::pow(15 * m * v * v / (16 * E_star * std::sqrt(R)), 0.4);
}

std::optional<std::uint32_t> Scene::find_body(std::string_view name) const {
  for (std::size_t b = 0; b < body_name.size(); ++b)
    if (!body_name[b].empty() && body_name[b] == name) return static_cast<std::uint32_t>(b);
  if (!name.empty() && std::all_of(name.begin(), name.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    const auto i = std::stoull(std::string(name));
    if (i < body_name.size()) return static_cast<std::uint32_t>(i);
  }
  return std::nullopt;
}

std::optional<std::size_t> Scene::find_wall(std::string_view name) const {
  const std::size_t w = system.walls.find(name);
  if (w < system.walls.size()) return w;
  return std::nullopt;
}

std::size_t Scene::free_bodies() const {
  return static_cast<std::size_t>(std::count(body_fixed.begin(), body_fixed.end(), 0));
}

Scene load_scene(const json& j, const std::string& where, const LoadOptions& opt) {
  ObjectReader r(j, where);
  Scene s;
  s.where = where;
  DemSystem& S = s.system;
  s.seed = r.has("seed") ? positive_int(r, "seed") : 1;
  if (opt.seed) s.seed = *opt.seed;
  S.gravity = vec3_or(r, "gravity", V3::Zero());
  if (r.has("threads")) s.solver.threads = static_cast<int>(positive_int(r, "threads", 256));
  if (r.has("skin")) s.solver.skin = nonnegative(r, "skin");

  // templates
  std::map<std::string, Shape> templates;
  if (const auto* t = r.find("templates")) {
    if (!t->is_object()) r.fail("templates", "must be an object of named clump shapes");
    for (auto it = t->begin(); it != t->end(); ++it)
      templates.emplace(it.key(), read_clump_object(it.value(), r.field("templates") + "." + it.key()));
  }

  // bodies: first the explicit ones' bounds (generators keep clear of all of them), then in order
  Builder build(s, where);
  const auto& bodies = r.value("bodies");
  if (!bodies.is_array() || bodies.empty()) r.fail("bodies", "must be a non-empty array");
  struct Pending {
    bool generator = false;
    json j;
    std::string where;
  };
  std::vector<Pending> items;
  std::vector<Bound> bounds;
  int max_type = 0;
  std::size_t generators = 0;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const std::string w = r.field("bodies") + "[" + std::to_string(i) + "]";
    if (bodies[i].is_object() && bodies[i].contains("generate")) {
      ObjectReader g(bodies[i], w);
      items.push_back({true, g.value("generate"), g.field("generate")});
      g.finish();
    } else {
      items.push_back({false, bodies[i], w});
    }
  }
  // Pass 1: explicit bodies (added in order below; their bounds known up front).
  struct Explicit {
    Shape shape;
    bool fixed;
    double density;
    std::uint8_t type;
    V3 x, v, w;
    Eigen::Quaterniond q;
    std::string name;
    std::vector<BodySegment> program;
  };
  std::vector<std::optional<Explicit>> explicit_bodies(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].generator) continue;
    ObjectReader b(items[i].j, items[i].where);
    Explicit e;
    e.name = b.string_or("name", "");
    e.shape = read_shape(b, templates);
    e.fixed = b.boolean_or("fixed", false);
    const int type = b.has("type") ? static_cast<int>(b.number("type")) : 0;
    if (b.has("type") && (!b.value("type").is_number_integer() || type < 0 || type > 63))
      b.fail("type", "must be an integer in 0 ... 63");
    e.type = static_cast<std::uint8_t>(type);
    max_type = std::max(max_type, type);
    e.x = vec3(b, "position");
    e.q = read_orientation(b);
    e.w = vec3_or(b, "omega", V3::Zero());
    if (e.fixed) {
      if (b.has("density")) b.fail("density", "a fixed body has infinite mass: no density");
      if (b.has("omega")) b.fail("omega", "a fixed body does not rotate");
      if (b.has("program") && b.has("velocity")) b.fail("velocity", "a fixed body with a program takes its velocity from it");
      if (b.has("program")) e.program = read_body_program(b.value("program"), b.field("program"));
      e.v = e.program.empty() ? vec3_or(b, "velocity", V3::Zero()) : e.program.front().velocity;
      e.density = 0;
    } else {
      if (b.has("program")) b.fail("program", "only fixed bodies follow a velocity program");
      e.density = positive(b, "density");
      e.v = vec3_or(b, "velocity", V3::Zero());
    }
    b.finish();
    // Generators keep clear of every sphere of the explicit bodies (world positions).
    if (e.fixed || e.shape.sphere) {
      for (std::size_t k = 0; k < e.shape.radii.size(); ++k) bounds.push_back({e.x + e.q * e.shape.centres[k], e.shape.radii[k]});
    } else {
      const Clump& c = build.clump_of(e.shape, e.density);
      const Eigen::Quaterniond qb = e.q * c.body_to_input;
      for (std::size_t k = 0; k < c.size(); ++k) bounds.push_back({e.x + qb * c.offsets[k], c.radii[k]});
    }
    explicit_bodies[i] = std::move(e);
  }
  std::set<std::string> names;
  auto add_name = [&](const std::string& n, const std::string& w) {
    if (n.empty()) return;
    if (!names.insert(n).second) throw InputError(w + ".name: duplicate body name \"" + n + "\"");
    if (std::all_of(n.begin(), n.end(), [](char ch) { return ch >= '0' && ch <= '9'; }))
      throw InputError(w + ".name: \"" + n + "\" is all digits (reserved for body indices)");
  };
  // walls first (generators must avoid them); they do not depend on the bodies
  std::vector<std::string> wall_names;
  if (const auto* wl = r.find("walls")) {
    if (!wl->is_array()) r.fail("walls", "must be an array");
    std::set<std::string> wnames;
    for (std::size_t i = 0; i < wl->size(); ++i) {
      const std::string w = r.field("walls") + "[" + std::to_string(i) + "]";
      ObjectReader q((*wl)[i], w);
      const std::string name = q.string_or("name", "");
      if (!name.empty() && !wnames.insert(name).second) q.fail("name", "duplicate wall name \"" + name + "\"");
      const int kinds = q.has("plane") + q.has("disk") + q.has("cylinder_inside");
      if (kinds != 1) q.fail("plane", "give exactly one of plane, disk, cylinder_inside");
      WallGeometry g;
      if (q.has("plane")) {
        ObjectReader p(q.value("plane"), q.field("plane"));
        g = WallGeometry::plane(vec3(p, "point"), unit3(p, "normal"));
        p.finish();
      } else if (q.has("disk")) {
        ObjectReader p(q.value("disk"), q.field("disk"));
        const V3 c = vec3(p, "centre");
        const V3 n = unit3(p, "normal");
        g = WallGeometry::disk(c, n, positive(p, "radius"));
        p.finish();
      } else {
        ObjectReader p(q.value("cylinder_inside"), q.field("cylinder_inside"));
        const V3 a = vec3(p, "point");
        const V3 k = unit3(p, "axis");
        const double R = positive(p, "radius");
        const double z0 = p.number_or("zmin", -kInf), z1 = p.number_or("zmax", kInf);
        if (!(z0 < z1)) p.fail("zmax", "must be > zmin");
        g = WallGeometry::cylinder_inside(a, k, R, z0, z1);
        p.finish();
      }
      ObjectReader law(q.value("law"), q.field("law"));
      const bool hm = law.has("hertz_mindlin"), lin = law.has("linear");
      if (hm == lin) law.fail("hertz_mindlin", "give exactly one of hertz_mindlin and linear");
      std::size_t idx;
      std::string label = "walls[" + std::to_string(i) + "]" + (name.empty() ? "" : " (" + name + ")");
      if (hm) {
        ObjectReader h(law.value("hertz_mindlin"), law.field("hertz_mindlin"));
        const auto b = input::read_hertz_mindlin(h);
        h.finish();
        const double mu_r = q.has("mu_r") ? nonnegative(q, "mu_r") : 0.0;
        idx = add_wall(S, g, make_wall_law(hertz_mindlin_params(b), q.boolean_or("clamp_tension", false), mu_r),
                       name);
        label += " hertz_mindlin";
      } else {
        const EepaParams p = read_law_object(law.value("linear"), law.field("linear"));
        if (p.k1 != p.k2 || p.f0 != 0 || p.kadh != 0)
          law.fail("linear", "a linear wall law is elastic without adhesion: k1 = k2, f0 = kadh = 0");
        if (q.has("mu_r")) q.fail("mu_r", "rolling friction on walls: hertz_mindlin walls only");
        if (q.has("clamp_tension")) q.fail("clamp_tension", "hertz_mindlin walls only (linear walls: law.limit_force)");
        idx = add_linear_wall(S, g, p, name);
        label += " linear";
      }
      law.finish();
      if (q.has("area")) S.walls.set_area(idx, positive(q, "area"));
      if (q.has("program")) {
        const auto& pa = q.value("program");
        if (!pa.is_array()) q.fail("program", "must be an array of segments");
        std::vector<MotionSegment> segs;
        for (std::size_t k = 0; k < pa.size(); ++k)
          segs.push_back(read_wall_segment(pa[k], q.field("program") + "[" + std::to_string(k) + "]"));
        try {
          S.walls.set_program(idx, std::move(segs));
        } catch (const std::invalid_argument& e) {
          q.fail("program", e.what());
        }
      }
      q.finish();
      wall_names.push_back(label);
    }
  }
  // Pass 2: bodies in order.
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (!items[i].generator) {
      const Explicit& e = *explicit_bodies[i];
      add_name(e.name, items[i].where);
      const std::uint32_t b = e.fixed ? build.add_fixed(e.shape, e.type, e.x, e.q, e.v)
                                      : build.add_free(e.shape, e.density, e.type, e.x, e.q, e.v, e.w);
      s.body_name.push_back(e.name);
      s.body_fixed.push_back(e.fixed ? 1 : 0);
      if (!e.program.empty()) s.programs.push_back({b, e.program});
      continue;
    }
    ObjectReader g(items[i].j, items[i].where);
    const std::uint64_t count = positive_int(g, "count", 10'000'000);
    const Shape shape = read_shape(g, templates);
    const double density = positive(g, "density");
    const int type = g.has("type") ? static_cast<int>(g.number("type")) : 0;
    if (g.has("type") && (!g.value("type").is_number_integer() || type < 0 || type > 63))
      g.fail("type", "must be an integer in 0 ... 63");
    max_type = std::max(max_type, type);
    const V3 v = vec3_or(g, "velocity", V3::Zero());
    const std::string orient = g.string_or("orientation", "random");
    if (orient != "random" && orient != "fixed") g.fail("orientation", "must be \"random\" or \"fixed\"");
    const double gap = g.has("gap") ? nonnegative(g, "gap") : 0.0;
    const std::string prefix = g.string_or("name_prefix", "");
    const std::uint64_t attempts = g.has("max_attempts") ? positive_int(g, "max_attempts") : 1000 * count + 100000;
    const Clump* c = shape.sphere ? nullptr : &build.clump_of(shape, density);
    const double rb = Builder::bounding_radius(shape, c);
    // region
    ObjectReader reg(g.value("region"), g.field("region"));
    const bool box = reg.has("box"), cyl = reg.has("cylinder");
    if (box == cyl) reg.fail("box", "give exactly one of box and cylinder");
    V3 lo = V3::Zero(), hi = V3::Zero(), base = V3::Zero(), axis = V3::UnitZ(), e1 = V3::UnitX(), e2 = V3::UnitY();
    double R = 0, H = 0;
    if (box) {
      ObjectReader q(reg.value("box"), reg.field("box"));
      lo = vec3(q, "min");
      hi = vec3(q, "max");
      q.finish();
      if (!((hi - lo).minCoeff() > 2 * rb))
        reg.fail("box", "every side must exceed the bounding diameter " + num(2 * rb) + " m of the shape");
    } else {
      ObjectReader q(reg.value("cylinder"), reg.field("cylinder"));
      base = vec3(q, "base");
      axis = unit3(q, "axis");
      R = positive(q, "radius");
      H = positive(q, "height");
      q.finish();
      if (!(R > rb && H > 2 * rb)) reg.fail("cylinder", "radius and height/2 must exceed the shape's bounding radius " + num(rb) + " m");
      e1 = axis.unitOrthogonal();
      e2 = axis.cross(e1);
    }
    reg.finish();
    g.finish();
    SceneRandom rng(s.seed * 1000003ull + generators++);
    std::uint64_t tries = 0;
    for (std::uint64_t k = 0; k < count; ++k) {
      bool placed = false;
      while (!placed) {
        if (++tries > attempts)
          throw InputError(items[i].where + ": placed only " + std::to_string(k) + " of " + std::to_string(count) +
                           " bodies in " + std::to_string(attempts) +
                           " attempts (region too small for non-overlapping placement; enlarge it or raise max_attempts)");
        V3 x;
        if (box) {
          for (int d = 0; d < 3; ++d) x[d] = rng.uniform(lo[d] + rb, hi[d] - rb);
        } else {
          const double rr = (R - rb) * std::sqrt(rng.uniform()), ph = 2 * std::numbers::pi * rng.uniform();
          x = base + rng.uniform(rb, H - rb) * axis + rr * (std::cos(ph) * e1 + std::sin(ph) * e2);
        }
        bool ok = true;
        for (const auto& bd : bounds) {
          const double m = bd.radius + rb + gap;
          if ((bd.centre - x).squaredNorm() < m * m) {
            ok = false;
            break;
          }
        }
        for (std::size_t w = 0; ok && w < S.walls.size(); ++w)
          if (wall_contact(S.walls.geometry[w], V3::Zero(), x, rb + gap).touching) ok = false;
        if (!ok) continue;
        const Eigen::Quaterniond q = orient == "random" ? random_orientation(rng) : Eigen::Quaterniond::Identity();
        build.add_free(shape, density, static_cast<std::uint8_t>(type), x, q, v, V3::Zero());
        const std::string name = prefix.empty() ? "" : prefix + std::to_string(k);
        add_name(name, items[i].where);
        s.body_name.push_back(name);
        s.body_fixed.push_back(0);
        bounds.push_back({x, rb});
        placed = true;
      }
    }
  }

  // materials
  std::vector<std::string> pair_names;
  if (const auto* m = r.find("materials")) {
    ObjectReader mr(*m, r.field("materials"));
    int T = max_type + 1;
    if (mr.has("types")) {
      const auto t = positive_int(mr, "types", 64);
      if (static_cast<int>(t) < T) mr.fail("types", "must cover every body type (the bodies use type " + std::to_string(max_type) + ")");
      T = static_cast<int>(t);
    }
    std::vector<std::optional<EepaParams>> laws(static_cast<std::size_t>(T * T));
    std::vector<std::optional<input::HertzMindlinPairBlock>> hms(static_cast<std::size_t>(T * T));
    pair_names.assign(static_cast<std::size_t>(T * T), "");
    if (const auto* pa = mr.find("pairs")) {
      if (!pa->is_array()) mr.fail("pairs", "must be an array of {types: [a, b], law: {..}} or {types: [a, b], hertz_mindlin: {..}}");
      for (std::size_t i = 0; i < pa->size(); ++i) {
        const std::string w = mr.field("pairs") + "[" + std::to_string(i) + "]";
        ObjectReader p((*pa)[i], w);
        const auto& t = p.value("types");
        if (!t.is_array() || t.size() != 2 || !t[0].is_number_integer() || !t[1].is_number_integer())
          p.fail("types", "must be [a, b] (two type indices)");
        const int a = t[0].get<int>(), b = t[1].get<int>();
        if (a < 0 || b < 0 || a >= T || b >= T) p.fail("types", "type index outside 0 ... " + std::to_string(T - 1));
        const std::size_t ab = static_cast<std::size_t>(a * T + b), ba = static_cast<std::size_t>(b * T + a);
        if (laws[ab] || hms[ab]) p.fail("types", "types (" + std::to_string(a) + ", " + std::to_string(b) + ") already have a law");
        if (p.has("law") == p.has("hertz_mindlin")) p.fail("law", "give exactly one of law (EEPA) and hertz_mindlin");
        if (p.has("law")) {
          laws[ab] = laws[ba] = read_law_object(p.value("law"), p.field("law"));
          pair_names[ab] = pair_names[ba] = "materials.pairs[" + std::to_string(i) + "].law";
        } else {
          ObjectReader h(p.value("hertz_mindlin"), p.field("hertz_mindlin"));
          hms[ab] = hms[ba] = input::read_hertz_mindlin_pair(h);
          h.finish();
          pair_names[ab] = pair_names[ba] = "materials.pairs[" + std::to_string(i) + "].hertz_mindlin";
        }
        p.finish();
      }
    }
    std::optional<EepaParams> def;
    if (mr.has("default")) def = read_law_object(mr.value("default"), mr.field("default"));
    mr.finish();
    S.types = T;
    S.pair_law.resize(static_cast<std::size_t>(T * T));
    for (int a = 0; a < T; ++a)
      for (int b = 0; b < T; ++b) {
        const std::size_t ab = static_cast<std::size_t>(a * T + b);
        if (hms[ab]) continue;  // set below
        if (!laws[ab] && !def)
          mr.fail("pairs", "no law for types (" + std::to_string(std::min(a, b)) + ", " + std::to_string(std::max(a, b)) +
                               "): add a pairs entry or a default");
        if (!laws[ab]) pair_names[ab] = "materials.default";
        S.pair_law[ab] = make_pair_law(laws[ab] ? *laws[ab] : *def);
      }
    for (int a = 0; a < T; ++a)
      for (int b = a; b < T; ++b)
        if (const auto& h = hms[static_cast<std::size_t>(a * T + b)])
          set_hertz_mindlin_pair(S, a, b, h->G, h->nu, h->mu, h->e);
  } else {
    // No pair law: the bodies must never touch (the runner checks). An inert placeholder.
    EepaParams inert;
    inert.k1 = inert.k2 = 1;
    inert.e = 1;
    set_uniform_law(S, inert, max_type + 1);
    s.has_pair_law = false;
    pair_names.assign(static_cast<std::size_t>(S.types * S.types), "(none)");
  }

  // sphere world positions (for the dt rules and the outputs before the first step)
  sphere_world_positions(S.bodies, S.spheres.body, S.spheres.offset, S.spheres.position,
                         S.rotation == RotationMode::rigid ? RotationMode::rigid : RotationMode::isotropic);
  if (s.free_bodies() == 0) r.fail("bodies", "the scene needs at least one body that is not fixed");
  apply_time_step(r, s, pair_names, wall_names, opt);
  read_outputs(r, s);
  r.finish();
  return s;
}

Scene load_scene_file(const std::string& path, const LoadOptions& opt) {
  return load_scene(input::load_json_file(path), path, opt);
}

}  // namespace demkit::ref::scene
