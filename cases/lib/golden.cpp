#include "cases/lib/golden.hpp"

#include <cmath>
#include <sstream>

#include "cases/lib/build_id.hpp"
#include "input/input_error.hpp"

namespace demkit::cases {
namespace {

using nlohmann::json;

std::string fmt(const json& v) {
  if (v.is_number_float()) {
    std::ostringstream o;
    o.precision(12);
    o << v.get<double>();
    return o.str();
  }
  return v.dump();
}

double abs_err(const Quantity& q) {
  if (!q.reference.is_number() || !q.oracle.is_number()) return NAN;
  return std::abs(q.reference.get<double>() - q.oracle.get<double>());
}

// Per-quantity tolerance policy for time-stepped kinds: 10x the reference error measured at the
// case's dt (floor 1e-9 relative), restitution capped at the acceptance bound 1e-3 absolute.
json stepped_tolerance(const std::string& name, const Quantity& q, double err, double order,
                       double factor) {
  json t;
  const double v = std::abs(q.oracle.get<double>());
  std::ostringstream why;
  why.precision(3);
  why << "dt convergence: |reference - oracle| = " << err << " at dt = " << factor
      << " sqrt(m*/k2_eff)";
  if (std::isfinite(order)) why << ", observed order " << order << " from dt x3";
  if (name == "restitution") {
    t["abs_tol"] = std::min(1e-3, std::max(10 * err, 1e-9));
    why << "; tolerance 10x that (floor 1e-9), capped at the 1e-3 acceptance bound";
  } else {
    t["rel_tol"] = std::max(10 * err / std::max(v, 1e-300), 1e-9);
    why << "; tolerance 10x that relative (floor 1e-9)";
  }
  t["why"] = why.str();
  return t;
}

// A hand-edited or truncated golden is bad input (exit 2), not an internal error: the keys read
// below must have the types they are read as.
void check_golden_types(const Case& c, const json& golden) {
  const std::string where = c.golden_file();
  const auto fail = [&](const std::string& field, const char* rule) {
    throw input::InputError(where + ": " + field + ": " + rule);
  };
  if (!golden.is_object()) fail("(top level)", "must be a JSON object");
  if (golden.contains("oracle_rel_tol") && !golden["oracle_rel_tol"].is_number())
    fail("oracle_rel_tol", "must be a number");
  if (!golden.contains("quantities") || !golden["quantities"].is_object()) return;
  for (auto it = golden["quantities"].begin(); it != golden["quantities"].end(); ++it) {
    const std::string f = "quantities." + it.key();
    const auto& g = it.value();
    if (!g.is_object()) fail(f, "must be a JSON object");
    if (!g.contains("value")) fail(f + ".value", "missing (required)");
    if (g.contains("why") && !g["why"].is_string()) fail(f + ".why", "must be a string");
    for (const char* k : {"abs_tol", "rel_tol"})
      if (g.contains(k) && !(g[k].is_number() && g[k].get<double>() >= 0))
        fail(f + "." + k, "must be a number >= 0");
  }
}
}  // namespace

CheckReport compare_with_golden(const Case& c, const CaseResult& r, const json& golden) {
  CheckReport rep;
  auto add = [&](bool pass, const std::string& text) {
    rep.lines.push_back({pass, text});
    rep.pass = rep.pass && pass;
  };
  check_golden_types(c, golden);
  if (!golden.is_object() || !golden.contains("quantities") || !golden["quantities"].is_object()) {
    add(false, c.id + ": golden has no \"quantities\" object");
    return rep;
  }
  const double orc_rel = golden.value("oracle_rel_tol", kOracleRelTol);
  const auto& gq = golden["quantities"];
  for (auto it = gq.begin(); it != gq.end(); ++it) {
    const auto& g = it.value();
    const Quantity* q = find_quantity(r, it.key());
    const std::string why = g.value("why", "");
    if (!q) {
      add(false, c.id + " " + it.key() + ": in the golden but not produced by the case");
      continue;
    }
    const json& want = g.at("value");
    bool ok_ref, ok_orc;
    std::string tol_text = "exact";
    // A scene case's regression value (seed ensemble) has no live truth: its oracle is null.
    const bool regression = q->oracle.is_null() && (std::holds_alternative<SceneSpec>(c.spec) ||
                                                    std::holds_alternative<UniaxialSpec>(c.spec));
    if (want.is_number() && q->reference.is_number() && (q->oracle.is_number() || regression) &&
        !want.is_boolean()) {
      const double w = want.get<double>(), got = q->reference.get<double>();
      const double tol = std::max(g.value("abs_tol", 0.0), g.value("rel_tol", 0.0) * std::abs(w));
      ok_ref = std::abs(got - w) <= tol;
      if (regression) {
        ok_orc = true;
      } else {
        const double o = q->oracle.get<double>();
        ok_orc = w == 0 ? o == 0 : std::abs(o - w) <= orc_rel * std::abs(w);
      }
      std::ostringstream t;
      t.precision(3);
      t << tol;
      tol_text = t.str();
    } else {
      ok_ref = q->reference == want;
      ok_orc = q->oracle == want;
    }
    add(ok_ref && ok_orc, c.id + " " + it.key() + ": expected " + fmt(want) + ", reference " +
                              fmt(q->reference) + ", oracle " + fmt(q->oracle) + ", tol " +
                              tol_text + (ok_orc ? "" : " (ORACLE DRIFT)") +
                              (why.empty() ? "" : " [" + why + "]"));
  }
  for (const auto& q : r.quantities)
    if (!gq.contains(q.name))
      add(false, c.id + " " + q.name + ": produced but not in the golden (regenerate it)");
  return rep;
}

std::vector<ConvergencePoint> convergence_study(const Case& c, const std::vector<double>& factors) {
  std::vector<ConvergencePoint> pts;
  for (double f : factors) {
    RunOptions o;
    o.dt_factor = f;
    pts.push_back({f, run_case(c, o)});
  }
  return pts;
}

double observed_order(const ConvergencePoint& coarse, const ConvergencePoint& fine,
                      const std::string& q) {
  const Quantity* a = find_quantity(coarse.result, q);
  const Quantity* b = find_quantity(fine.result, q);
  if (!a || !b) return NAN;
  const double ea = abs_err(*a), eb = abs_err(*b);
  if (!(ea > 0) || !(eb > 0)) return NAN;
  return std::log(ea / eb) / std::log(coarse.dt_factor / fine.dt_factor);
}

json make_golden_from_result(const Case& c, const json& result) {
  if (const auto* s = std::get_if<UniaxialSpec>(&c.spec))
    return uniaxial_golden_from_result(c, *s, result);
  throw input::InputError("--from-result: " + c.id + ": only uniaxial cases");
}

json make_golden(const Case& c) {
  if (const auto* s = std::get_if<SceneSpec>(&c.spec)) return make_scene_golden(c, *s);
  if (const auto* s = std::get_if<UniaxialSpec>(&c.spec)) return make_uniaxial_golden(c, *s);
  const CaseResult r = run_case(c);
  json g;
  g["case"] = c.id;
  json qs = json::object();
  std::vector<ConvergencePoint> conv;
  double factor = 0;
  if (has_time_step(c)) {
    factor = std::visit(
        [](const auto& s) -> double {
          if constexpr (requires { s.dt_factor; }) return s.dt_factor;
          return 0.0;
        },
        c.spec);
    conv = convergence_study(c, {3 * factor, factor});
  }
  double fscale = 0;
  if (const auto* f = find_quantity(r, "force_scale")) fscale = f->oracle.get<double>();
  for (const auto& q : r.quantities) {
    json e;
    e["value"] = q.oracle;
    const std::string& n = q.name;
    if (!q.oracle.is_number() || q.oracle.is_boolean() || q.oracle.is_number_integer()) {
      e["why"] = "exact: a discrete outcome";
    } else if (n == "v0") {
      e["rel_tol"] = 1e-12;
      e["why"] = "input echo (capture velocity from the oracle times the case factor)";
    } else if (c.kind == "path") {
      const double tol = 1e-10 * std::max(fscale, 1e-30);
      if (n.rfind("delta_p@", 0) == 0) {
        e["rel_tol"] = 1e-10;
        e["abs_tol"] = 1e-22;
        e["why"] =
            "round-off: the same algebra in double on both sides (pow, roots); 1e-10 relative";
      } else if (n == "force_scale") {
        e["rel_tol"] = 1e-10;
        e["why"] = "round-off; 1e-10 relative";
      } else {
        e["abs_tol"] = tol;
        e["why"] = "round-off: exact law on both sides; 1e-10 of the path's force scale";
      }
    } else if (c.kind == "tangential") {
      const auto& s = std::get<TangentialSpec>(c.spec);
      if (n == "slip_onset_displacement") {
        e["abs_tol"] = s.v_t * s.dt * (1 + 1e-9);
        e["why"] = "quantisation: the reference slides at the first step past the onset, so it can "
                   "be up to one step of displacement v_t dt late";
      } else {
        e["rel_tol"] = 1e-12;
        e["abs_tol"] = 1e-15;
        e["why"] =
            "round-off: the sliding force is the Coulomb limit evaluated exactly (1e-15 N absolute "
            "for the cancellation f_hys + kadh delta^chi - f0 on the adhesive branch)";
      }
    } else if (c.kind == "rolling") {
      const auto& s = std::get<RollingSpec>(c.spec);
      if (n == "time_to_rest") {
        e["abs_tol"] = s.dt * (1 + 1e-9);
        e["why"] =
            "quantisation: the capped last step ends the spin within one step dt of the exact time";
      } else {
        e["abs_tol"] = 0.0;
        e["why"] = "exact: the no-reversal cap leaves the spin at exactly zero";
      }
    } else if (!conv.empty()) {
      const Quantity* fine = find_quantity(conv[1].result, n);
      const double err = fine ? abs_err(*fine) : NAN;
      const double order = observed_order(conv[0], conv[1], n);
      const json t = stepped_tolerance(n, q, std::isfinite(err) ? err : 0.0, order, factor);
      for (auto it = t.begin(); it != t.end(); ++it)
        e[it.key()] = it.value();
    } else {
      e["rel_tol"] = 1e-9;
      e["why"] = "round-off";
    }
    qs[n] = e;
  }
  g["quantities"] = qs;
  g["oracle_rel_tol"] = kOracleRelTol;
  g["produced_by"] = "./kit goldens --regenerate " + c.id;
  g["binary"] = std::string("demkit ") + build_id();
  return g;
}

}  // namespace demkit::cases
