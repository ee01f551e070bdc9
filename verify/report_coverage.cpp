#include "verify/report_coverage.hpp"

namespace demkit::verify {
namespace {

std::string names(const std::vector<Phase>& p) {
  std::string s;
  for (Phase x : p)
    s += (s.empty() ? "" : ", ") + std::string(phase_name(x));
  return s;
}

nlohmann::json transitions_json(const std::vector<std::pair<Phase, Phase>>& t,
                                const Coverage* counts = nullptr) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& [a, b] : t) {
    nlohmann::json e{{"from", phase_name(a)}, {"to", phase_name(b)}};
    if (counts) e["count"] = counts->transitions.at({a, b});
    j.push_back(e);
  }
  return j;
}

}  // namespace

std::string coverage_text(const Coverage& have, const Coverage& standard, const CoverageGap& gap,
                          const std::string& unit) {
  const auto ts = transition_list(standard), th = transition_list(have);
  std::string s = "  branches   " + phases_text(have) + " " + unit + "\n";
  s += "  transitions " + std::to_string(th.size()) + " (" +
       std::to_string(ts.size() - gap.transitions.size()) + " of the standard path's " +
       std::to_string(ts.size()) + "): " + transitions_text(th) + "\n";
  s += "  not exercised ";
  if (gap.phases.empty() && gap.transitions.empty())
    return s + "none of the standard path's " + std::to_string(standard.phases()) +
           " branches and " + std::to_string(ts.size()) + " transitions\n";
  s += gap.phases.empty() ? "no branch of the standard path's " + std::to_string(standard.phases())
                          : names(gap.phases) + " (the standard path has them)";
  if (!gap.transitions.empty()) s += "; transitions " + transitions_text(gap.transitions);
  return s + "\n";
}

std::string partial_note(const Coverage& standard, const CoverageGap& gap) {
  if (gap.complete()) return "";
  const std::size_t n = standard.phases();
  return " (partial: " + std::to_string(n - gap.phases.size()) + " of the standard path's " +
         std::to_string(n) + " branches)";
}

nlohmann::json coverage_json(const Coverage& have, const Coverage& standard,
                             const CoverageGap& gap) {
  nlohmann::json branches = nlohmann::json::object(), std_branches = nlohmann::json::array(),
                 ramps = nlohmann::json::object();
  for (std::size_t i = 0; i < kPhases; ++i) {
    const char* n = phase_name(static_cast<Phase>(i));
    if (have.steps[i] > 0) branches[n] = have.steps[i];
    if (standard.steps[i] > 0) std_branches.push_back(n);
    if (have.ramps_in[i] > 0) ramps[n] = have.ramps_in[i];
  }
  nlohmann::json missing = nlohmann::json::array();
  for (Phase p : gap.phases)
    missing.push_back(phase_name(p));
  return {{"branches", branches},
          {"transitions", transitions_json(transition_list(have), &have)},
          {"ramps", have.ramps},
          {"ramps_by_branch", ramps},
          {"standard_branches", std_branches},
          {"standard_transitions", transitions_json(transition_list(standard))},
          {"missing_branches", missing},
          {"missing_transitions", transitions_json(gap.transitions)},
          {"complete", gap.complete()}};
}

}  // namespace demkit::verify
