// The golden of a scene case: each quantity's truth with its tolerance policy (stated, dt
// study, seed ensemble), running the extra runs the policies need.
#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "cases/lib/build_id.hpp"
#include "cases/lib/case_file.hpp"
#include "cases/lib/golden.hpp"
#include "cases/lib/scene_runs.hpp"
#include "cases/lib/scene_view.hpp"
#include "cases/lib/truths.hpp"

namespace demkit::cases {

using input::InputError;
using input::ObjectReader;
using nlohmann::json;
using ref::scene::Scene;
using scene_view::kNaN;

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
    if (!r.has("abs_tol") && !r.has("rel_tol"))
      r.fail("abs_tol", "give abs_tol and/or rel_tol with why, or dt_study, or ensemble");
    t.abs_tol = r.number_or("abs_tol", 0);
    t.rel_tol = r.number_or("rel_tol", 0);
    if (!(t.abs_tol >= 0 && t.rel_tol >= 0)) r.fail("abs_tol", "tolerances must be >= 0");
    t.why = r.string("why");
  }
  r.finish();
  return t;
}

json make_scene_golden(const Case& c, const SceneSpec& s) {
  const auto ms = measures_of(s.measure);
  const Scene scene = ref::scene::load_scene(s.scene, s.where);
  std::vector<Tolerance> tols;
  std::vector<std::unique_ptr<Truth>> truths;
  double scale = 0;
  std::vector<std::uint64_t> seeds;
  for (const auto& m : ms) {
    tols.push_back(read_tolerance(m.tolerance, s.where + ": measure." + m.name + ".tolerance"));
    truths.push_back(make_truth(m.truth, scene, s.where + ": measure." + m.name + ".truth"));
    if (tols.back().kind == Tolerance::Kind::dt_study) {
      if (scale != 0 && scale != tols.back().scale)
        throw InputError(s.where + ": measure." + m.name +
                         ": all dt studies of a case use the same scale");
      scale = tols.back().scale;
    }
    if (const auto* ts = truths.back()->ensemble_seeds()) {
      if (!seeds.empty() && seeds != *ts)
        throw InputError(s.where + ": measure." + m.name +
                         ": all ensembles of a case use the same seeds");
      seeds = *ts;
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
      for (const auto& r : ens)
        mean += r.values[i];
      mean /= static_cast<double>(ens.size());
      for (const auto& r : ens)
        var += (r.values[i] - mean) * (r.values[i] - mean);
      const double sd = std::sqrt(var / static_cast<double>(ens.size() - 1));
      const double tol = std::max({t.k * sd, t.floor_abs, t.floor_rel * std::abs(mean)});
      e["value"] = mean;
      e["abs_tol"] = tol;
      why << "regression value (the solver's own output, not an independent truth): mean over "
             "seeds [";
      for (std::size_t k = 0; k < seeds.size(); ++k)
        why << (k ? ", " : "") << seeds[k];
      why << "] = " << mean << ", sample standard deviation " << sd << " (values";
      for (const auto& r : ens)
        why << ' ' << r.values[i];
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
        const double err = std::abs(nominal.values[i] - tv.value),
                     err_c = std::abs(coarse->values[i] - tv.value);
        const double order =
            (err > 0 && err_c > 0) ? std::log(err_c / err) / std::log(t.scale) : kNaN;
        // The error of a contact that starts and ends inside a step depends on where in the step
        // it does; a lucky phase can make the error at dt small. So the bound at dt is the larger
        // of the measured error and the coarse error scaled down by the expected order.
        const double bound = std::max(err, err_c / std::pow(t.scale, t.expected_order));
        const double tol =
            std::max({t.safety * bound, t.floor_abs, t.floor_rel * std::abs(tv.value)});
        e["abs_tol"] = tol;
        why << "dt study: |reference - truth| = " << err << " at dt = " << nominal.dt << " s and "
            << err_c << " at " << t.scale << " dt";
        if (std::isfinite(order)) why << ", observed order " << order;
        why << " (expected " << t.expected_order
            << (t.expected_order == 1
                    ? ": the solver has no event handling, the contact starts and ends inside a "
                      "step, "
                      "and where in the step it does changes with dt, so a two-point order is noisy"
                    : "")
            << "); tolerance " << t.safety << "x max(error at dt, error at " << t.scale << " dt / "
            << t.scale << "^" << t.expected_order << ")";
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
  g["oracle_rel_tol"] = kOracleRelTol;
  g["produced_by"] = "./kit goldens --regenerate " + c.id;
  g["binary"] = std::string("demkit ") + build_id();
  return g;
}

}  // namespace demkit::cases
