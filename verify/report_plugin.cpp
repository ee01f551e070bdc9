#include "verify/report_plugin.hpp"

#include "verify/format.hpp"
#include "verify/report_coverage.hpp"
#include "verify/report_trace.hpp"

namespace demkit::verify {
namespace {

std::string step_name(const Mismatch& m, const DrivePath& p) {
  std::string s = "step " + std::to_string(m.step + 1);
  if (m.on_ramp)
    s += " (tangential ramp step " + std::to_string(m.step - p.steps.size() + 1) + " of " +
         std::to_string(p.ramp_steps) + ")";
  return s;
}

std::string mismatch_text(const Mismatch& m, const DrivePath& p) {
  std::string s = "    " + step_name(m, p) + " fails: ";
  s += m.tangential ? "tangential f_t" : "normal f_n";
  s += " plug-in = " + fmt(m.f_plugin, 9) + " N, oracle = " + fmt(m.f_oracle, 9) + " N (bound " +
       fmt(m.bound, 3) + " N, " +
       (m.tangential ? "T = " + fmt(m.level.tangential, 4) : "F = " + fmt(m.level.normal, 4)) +
       " N)\n";
  s += "      delta = " + fmt(m.delta) + " m, delta_dot = " + fmt(m.delta_dot) +
       " m/s, oracle branch " + oracles::branch_name(m.oracle.branch) + ", delta_p " +
       fmt(m.oracle.delta_p_before) + " -> " + fmt(m.oracle.delta_p) + " m (plug-in's delta_p " +
       fmt(m.delta_p_plugin) + " m)\n";
  if (m.tangential)
    s += "      oracle's Coulomb limit " + fmt(m.limit_oracle, 9) +
         " N; the normal force of this step agreed\n";
  return s;
}

std::string indent(const std::string& csv) {
  std::string out = "      ";
  for (char c : csv) {
    out += c;
    if (c == '\n') out += "      ";
  }
  out.resize(out.size() - 6);
  return out;
}

nlohmann::json mismatch_json(const Mismatch& m) {
  return {{"step", m.step + 1},
          {"force", m.tangential ? "f_t" : "f_n"},
          {"tangential", m.tangential},
          {"on_ramp", m.on_ramp},
          {"delta", m.delta},
          {"delta_dot", m.delta_dot},
          {"f_plugin", m.f_plugin},
          {"f_oracle", m.f_oracle},
          {"bound", m.bound},
          {"force_level_normal", m.level.normal},
          {"force_level_tangential", m.level.tangential},
          {"coulomb_limit_oracle", m.tangential ? nlohmann::json(m.limit_oracle) : nullptr},
          {"branch", oracles::branch_name(m.oracle.branch)},
          {"delta_p_before", m.oracle.delta_p_before},
          {"delta_p_after", m.oracle.delta_p},
          {"delta_p_plugin", m.delta_p_plugin}};
}

std::string tangential_text(const Plugin& plugin, const LawInput& in) {
  if (!plugin.has_tangential()) return "tangential: not declared";
  if (!(in.block.law.kt > 0)) return "tangential: kt = 0";
  return "tangential: yes";
}

std::string ramps_by_phase(const Coverage& c) {
  std::string s;
  for (std::size_t i = 0; i < kPhases; ++i)
    if (c.ramps_in[i] > 0)
      s += (s.empty() ? "" : ", ") + std::string(phase_name(static_cast<Phase>(i))) + " " +
           std::to_string(c.ramps_in[i]);
  return s.empty() ? "none" : s;
}

}  // namespace

std::string plugin_verdict_text(const Plugin& plugin, const LawInput& in, const FuzzOptions& opt,
                                const FuzzReport& r) {
  std::string s = std::string("demkit verify plugin: ") + (r.verdict() ? "PASS" : "FAIL") + "\n";
  s += "  plug-in    " + plugin.path() + " (\"" + plugin.name() + "\", ABI " +
       std::to_string(DEMKIT_PLUGIN_ABI_VERSION) + ", " + tangential_text(plugin, in) + ")\n";
  s += "  law        " + law_summary(in.law) + "\n";
  s += "  tolerance  |f - f_oracle| <= " + fmt(opt.tol.rtol, 3) + " |f_oracle| + " +
       fmt(opt.tol.atol_rel, 3) +
       " L per path: L = F = max(|f_n|, |f_hys|, |f_nd|, |f0|) for f_n, L = T = max(mu "
       "max(F, kadh delta^chi), |f_t|) for f_t\n";
  s += "  paths      " + std::to_string(r.paths_run) + " of " + std::to_string(opt.paths) +
       " random paths run (seed " + std::to_string(opt.seed) + "), " + std::to_string(r.steps_run) +
       " steps (f_n compared on every one), ";
  if (r.ramps_driven)
    s += std::to_string(r.ramps_run) + " tangential ramps";
  else
    s += tangential_text(plugin, in) + ", " + std::to_string(r.ramps_skipped) + " ramps skipped";
  s += "; delta_c = " + fmt(r.scale.delta_c, 4) + " m, dt = " + fmt(r.scale.dt, 4) + " s\n";
  const CoverageGap gap = coverage_gap(r.coverage, r.standard.standard);
  s += coverage_text(r.coverage, r.standard.standard, gap, "steps of the random paths");
  if (!gap.phases.empty() && !r.fails_coverage())
    s += "  note       the random paths miss branches that the standard path, judged too, "
         "exercises (--require-branches asks the random paths for them)\n";
  if (r.fails_coverage())
    s += "  FAIL by --require-branches: the random paths miss " +
         std::to_string(gap.phases.size()) + " of the standard path's branches (more --paths)\n";
  if (r.ramps_driven) s += "  ramps held in " + ramps_by_phase(r.coverage) + "\n";
  if (r.failing_path) {
    const auto& m = *r.minimal;
    s += "  random path " + std::to_string(*r.failing_path + 1) + " fails (" +
         std::to_string(r.original.size()) +
         " steps); minimal counterexample: " + std::to_string(m.path.size()) + " steps (" +
         std::to_string(m.evaluations) + " shrink evaluations)\n";
    s += indent(path_csv(m.path));
    s += mismatch_text(m.mismatch, m.path);
  } else {
    s += "  random paths: no step out of tolerance\n";
  }
  s += "  standard path: " + std::string(r.standard.pass ? "PASS" : "FAIL") + " (" +
       std::to_string(r.standard.bad_rows) + " of " + std::to_string(r.standard.rows) +
       " rows out of tolerance, max error " + fmt(r.standard.max_abs, 3) + " N; branches " +
       phases_text(r.standard.coverage) + ")\n";
  if (!r.standard.pass) {
    if (r.standard.causes.empty()) {
      s += "  likely cause: not recognised (no variant of the fault catalogue explains more rows "
           "of the standard path than the correct law)\n";
    } else {
      const auto& c = r.standard.causes.front();
      s += "  likely cause [" + fault_set_name(c.faults) + "]: " + fault_set_cause(c.faults) +
           "\n      " + explains(c, r.standard.rows) + " of the standard path\n";
    }
  } else if (r.failing_path) {
    s += "  likely cause: the standard path passes, so the trace recogniser has nothing to "
         "explain; see the counterexample\n";
  }
  return s;
}

nlohmann::json plugin_verdict_json(const Plugin& plugin, const LawInput& in, const FuzzOptions& opt,
                                   const FuzzReport& r) {
  nlohmann::json j;
  j["verdict"] = r.verdict() ? "pass" : "fail";
  j["forces_verdict"] = r.pass() ? "pass" : "fail";
  j["require_branches"] = r.require_branches;
  j["plugin"] = {{"path", plugin.path()},
                 {"name", plugin.name()},
                 {"abi", DEMKIT_PLUGIN_ABI_VERSION},
                 {"tangential", plugin.has_tangential()}};
  j["law"] = law_json(in.law);
  j["tolerance"] = {{"rtol", opt.tol.rtol},
                    {"atol_rel", opt.tol.atol_rel},
                    {"normal_scale", "max(|f_n|, |f_hys|, |f_nd|, |f0|) of each path"},
                    {"tangential_scale", "max(mu max(F, kadh delta^chi), |f_t|) of each ramp"}};
  j["paths"] = {{"requested", opt.paths},
                {"run", r.paths_run},
                {"seed", opt.seed},
                {"steps", r.steps_run},
                {"tangential_ramps", r.ramps_run},
                {"tangential_ramps_skipped", r.ramps_skipped},
                {"tangential", r.ramps_driven            ? "driven"
                               : plugin.has_tangential() ? "kt = 0"
                                                         : "not declared"},
                {"delta_c", r.scale.delta_c},
                {"dt", r.scale.dt}};
  j["coverage"] =
      coverage_json(r.coverage, r.standard.standard, coverage_gap(r.coverage, r.standard.standard));
  if (r.failing_path) {
    j["failing_path"] = *r.failing_path + 1;
    j["original_steps"] = r.original.size();
    j["counterexample"] = {{"steps", r.minimal->path.size()},
                           {"csv", path_csv(r.minimal->path)},
                           {"evaluations", r.minimal->evaluations},
                           {"mismatch", mismatch_json(r.minimal->mismatch)}};
  } else {
    j["failing_path"] = nullptr;
    j["counterexample"] = nullptr;
  }
  j["standard_path"] = {
      {"verdict", r.standard.pass ? "pass" : "fail"},
      {"rows", r.standard.rows},
      {"rows_out_of_tolerance", r.standard.bad_rows},
      {"max_abs_error", r.standard.max_abs},
      {"coverage", coverage_json(r.standard.coverage, r.standard.standard, r.standard.gap)}};
  const bool cause = !r.standard.pass && !r.standard.causes.empty();
  const auto* c = cause ? &r.standard.causes.front() : nullptr;
  j["cause"] = c ? nlohmann::json(fault_set_name(c->faults)) : nlohmann::json(nullptr);
  j["cause_text"] = c ? nlohmann::json(fault_set_cause(c->faults)) : nlohmann::json(nullptr);
  j["cause_explains"] =
      c ? nlohmann::json(c->explains_all() ? "every row" : "partly") : nlohmann::json(nullptr);
  j["cause_rows_out_of_tolerance"] = c ? nlohmann::json(c->bad_rows) : nlohmann::json(nullptr);
  return j;
}

}  // namespace demkit::verify
