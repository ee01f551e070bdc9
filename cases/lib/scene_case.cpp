// Scene cases: reading and validating the case, and its run (the probes' values beside the
// truths). The probes, truths and golden live in probes.cpp, truths.cpp and scene_golden.cpp.
#include "cases/lib/scene_case.hpp"

#include <chrono>
#include <cmath>
#include <memory>

#include "cases/lib/case_file.hpp"
#include "cases/lib/probes.hpp"
#include "cases/lib/runner.hpp"
#include "cases/lib/scene_runs.hpp"
#include "cases/lib/truths.hpp"
#include "reference/scene/scene_run.hpp"

namespace demkit::cases {

using input::ObjectReader;
using nlohmann::json;
using ref::scene::Scene;
using ref::scene::SceneRun;

std::vector<Measure> measures_of(const json& m) {
  std::vector<Measure> out;
  for (auto it = m.begin(); it != m.end(); ++it)
    out.push_back({it.key(), it.value()["probe"], it.value()["truth"], it.value()["tolerance"],
                   it.value().value("note", "")});
  return out;
}

RunOutput run_once(const SceneSpec& sp, const ref::scene::LoadOptions& lo, bool with_truth,
                   const std::string& out_dir) {
  Scene scene = ref::scene::load_scene(sp.scene, sp.where, lo);
  const auto ms = measures_of(sp.measure);
  RunOutput out;
  out.warnings = scene.warnings;
  out.dt = scene.system.dt;
  out.steps = scene.steps;
  std::vector<std::unique_ptr<Truth>> truths;
  for (const auto& m : ms)
    truths.push_back(make_truth(m.truth, scene, sp.where + ": measure." + m.name + ".truth"));
  if (with_truth)
    for (const auto& t : truths)
      out.truths.push_back(t->evaluate(scene));
  std::vector<std::unique_ptr<Probe>> probes;
  for (const auto& m : ms)
    probes.push_back(make_probe(m.probe, scene, sp.where + ": measure." + m.name + ".probe"));
  const auto t0 = std::chrono::steady_clock::now();
  SceneRun run(std::move(scene), out_dir);
  out.features = run.solver().features().name();
  for (auto& p : probes) {
    p->start(run);
    p->observe(run);  // t = 0
  }
  run.run([&](const SceneRun& r) {
    for (auto& p : probes)
      p->observe(r);
  });
  run.finish();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const auto& p : probes)
    out.values.push_back(p->value(run));
  out.files = run.written();
  return out;
}

json number_or_null(double x) {
  return std::isfinite(x) ? json(x) : json(nullptr);
}

SceneSpec read_scene_spec(ObjectReader& top, const std::string& file) {
  SceneSpec s;
  s.scene = top.value("scene");
  s.where = file + ": scene";
  s.measure = top.value("measure");
  if (!s.measure.is_object() || s.measure.empty())
    top.fail("measure", "must be a non-empty object of quantities");
  // Validate: the scene loads, every probe / truth / tolerance parses against it.
  const Scene scene = ref::scene::load_scene(s.scene, s.where);
  for (auto it = s.measure.begin(); it != s.measure.end(); ++it) {
    const std::string w = file + ": measure." + it.key();
    ObjectReader m(it.value(), w);
    make_probe(m.value("probe"), scene, w + ".probe");
    const auto t = make_truth(m.value("truth"), scene, w + ".truth");
    const Tolerance tol = read_tolerance(m.value("tolerance"), w + ".tolerance");
    if ((t->ensemble_seeds() != nullptr) != (tol.kind == Tolerance::Kind::ensemble))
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
  CaseResult r{.id = c.id,
               .kind = c.kind,
               .dt = o.dt,
               .warnings = o.warnings,
               .steps = o.steps,
               .seconds = o.seconds,
               .files = o.files,
               .features = o.features};
  const auto ms = measures_of(s.measure);
  for (std::size_t i = 0; i < ms.size(); ++i)
    r.quantities.push_back({ms[i].name, number_or_null(o.values[i]),
                            o.truths[i].live ? number_or_null(o.truths[i].value) : json(nullptr)});
  return r;
}

}  // namespace demkit::cases
