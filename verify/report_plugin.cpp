#include "verify/report_plugin.hpp"

#include "verify/format.hpp"

namespace demkit::verify {
namespace {

std::string mismatch_text(const Mismatch& m) {
  std::string s = "    step " + std::to_string(m.step + 1) + " fails: ";
  s += m.tangential ? "tangential f_t" : "normal f_n";
  s += " plug-in = " + fmt(m.f_plugin, 9) + " N, oracle = " + fmt(m.f_oracle, 9) + " N (bound " +
       fmt(m.bound, 3) + " N)\n";
  s += "      delta = " + fmt(m.delta) + " m, delta_dot = " + fmt(m.delta_dot) +
       " m/s, oracle branch " + oracles::branch_name(m.oracle.branch) + ", delta_p " +
       fmt(m.oracle.delta_p_before) + " -> " + fmt(m.oracle.delta_p) + " m (plug-in's delta_p " +
       fmt(m.delta_p_plugin) + " m)\n";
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
          {"tangential", m.tangential},
          {"delta", m.delta},
          {"delta_dot", m.delta_dot},
          {"f_plugin", m.f_plugin},
          {"f_oracle", m.f_oracle},
          {"bound", m.bound},
          {"branch", oracles::branch_name(m.oracle.branch)},
          {"delta_p_before", m.oracle.delta_p_before},
          {"delta_p_after", m.oracle.delta_p},
          {"delta_p_plugin", m.delta_p_plugin}};
}

std::string cause_of(const TraceVerdict& v) {
  if (v.pass) return "";
  if (v.causes.empty()) return "not recognised";
  std::string s = "[";
  s += fault_set_name(v.causes.front().faults);
  s += "] ";
  s += fault_set_cause(v.causes.front().faults);
  return s;
}

}  // namespace

std::string plugin_verdict_text(const Plugin& plugin, const LawInput& in, const FuzzOptions& opt,
                                const FuzzReport& r) {
  std::string s = std::string("demkit verify plugin: ") + (r.pass() ? "PASS" : "FAIL") + "\n";
  s += "  plug-in    " + plugin.path() + " (\"" + plugin.name() + "\", ABI " +
       std::to_string(DEMKIT_PLUGIN_ABI_VERSION) + ", tangential " +
       (plugin.has_tangential() ? "yes" : "no") + ")\n";
  s += "  law        " + law_summary(in.law) + "\n";
  s += "  tolerance  |f - f_oracle| <= " + fmt(opt.tol.rtol, 3) + " |f_oracle| + " +
       fmt(opt.tol.atol_rel, 3) + " F, F = max|f_oracle| of each path\n";
  s += "  paths      " + std::to_string(r.paths_run) + " of " + std::to_string(opt.paths) +
       " random paths run (seed " + std::to_string(opt.seed) + "), " + std::to_string(r.steps_run) +
       " steps, " + std::to_string(r.ramps_run) +
       " tangential ramps; delta_c = " + fmt(r.scale.delta_c, 4) +
       " m, dt = " + fmt(r.scale.dt, 4) + " s\n";
  if (r.failing_path) {
    const auto& m = *r.minimal;
    s += "  random path " + std::to_string(*r.failing_path + 1) + " fails (" +
         std::to_string(r.original.size()) +
         " steps); minimal counterexample: " + std::to_string(m.path.size()) + " steps (" +
         std::to_string(m.evaluations) + " shrink evaluations)\n";
    s += indent(path_csv(m.path));
    s += mismatch_text(m.mismatch);
  } else {
    s += "  random paths: no step out of tolerance\n";
  }
  s += "  standard path: " + std::string(r.standard.pass ? "PASS" : "FAIL") + " (" +
       std::to_string(r.standard.bad_rows) + " of " + std::to_string(r.standard.rows) +
       " rows out of tolerance, max error " + fmt(r.standard.max_abs, 3) + " N)\n";
  if (!r.standard.pass) s += "  likely cause " + cause_of(r.standard) + "\n";
  return s;
}

nlohmann::json plugin_verdict_json(const Plugin& plugin, const LawInput& in, const FuzzOptions& opt,
                                   const FuzzReport& r) {
  nlohmann::json j;
  j["verdict"] = r.pass() ? "pass" : "fail";
  j["plugin"] = {{"path", plugin.path()},
                 {"name", plugin.name()},
                 {"abi", DEMKIT_PLUGIN_ABI_VERSION},
                 {"tangential", plugin.has_tangential()}};
  j["law"] = law_json(in.law);
  j["tolerance"] = {{"rtol", opt.tol.rtol}, {"atol_rel", opt.tol.atol_rel}};
  j["paths"] = {{"requested", opt.paths},
                {"run", r.paths_run},
                {"seed", opt.seed},
                {"steps", r.steps_run},
                {"tangential_ramps", r.ramps_run},
                {"delta_c", r.scale.delta_c},
                {"dt", r.scale.dt}};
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
  j["standard_path"] = {{"verdict", r.standard.pass ? "pass" : "fail"},
                        {"rows", r.standard.rows},
                        {"rows_out_of_tolerance", r.standard.bad_rows},
                        {"max_abs_error", r.standard.max_abs}};
  j["cause"] = r.standard.causes.empty()
                   ? nlohmann::json(nullptr)
                   : nlohmann::json(fault_set_name(r.standard.causes.front().faults));
  j["cause_text"] = r.standard.causes.empty()
                        ? nlohmann::json(nullptr)
                        : nlohmann::json(fault_set_cause(r.standard.causes.front().faults));
  return j;
}

}  // namespace demkit::verify
