#include "verify/coverage.hpp"

#include <algorithm>

#include "verify/model.hpp"

namespace demkit::verify {

const char* phase_name(Phase p) noexcept {
  switch (p) {
  case Phase::virgin:
    return "virgin loading";
  case Phase::unloading:
    return "unloading";
  case Phase::reloading:
    return "reloading";
  case Phase::adhesive:
    return "adhesive";
  case Phase::separation:
    return "separation";
  case Phase::fresh_contact:
    return "fresh contact";
  }
  return "?";
}

std::size_t Coverage::phases() const {
  return static_cast<std::size_t>(
      std::count_if(steps.begin(), steps.end(), [](std::size_t n) { return n > 0; }));
}

void Coverage::merge(const Coverage& o) {
  for (std::size_t i = 0; i < kPhases; ++i) {
    steps[i] += o.steps[i];
    ramps_in[i] += o.ramps_in[i];
  }
  for (const auto& [t, n] : o.transitions)
    transitions[t] += n;
  ramps += o.ramps;
}

void CoverageTracker::enter(Phase p) {
  if (phase_ && *phase_ != p) ++c_.transitions[{*phase_, p}];
  phase_ = p;
  ++c_.steps[static_cast<std::size_t>(p)];
}

void CoverageTracker::step(double delta, oracles::Branch b) {
  const bool in_contact = delta > 0;
  const bool was_in_contact = prev_delta_ && *prev_delta_ > 0;
  if (!in_contact) {
    if (was_in_contact || (phase_ && *phase_ == Phase::separation)) {
      separated_ = true;
      fresh_ = false;
      enter(Phase::separation);
    }
    prev_delta_ = delta;
    return;
  }
  if (!was_in_contact) fresh_ = separated_;  // a contact begins
  Phase p;
  if (was_in_contact && delta == *prev_delta_ && phase_) {
    p = *phase_;  // a hold keeps its phase
  } else if (b == oracles::Branch::load) {
    p = fresh_ ? Phase::fresh_contact : Phase::virgin;
  } else if (b == oracles::Branch::adhesive) {
    p = Phase::adhesive;
  } else {
    p = was_in_contact && delta > *prev_delta_ ? Phase::reloading : Phase::unloading;
  }
  if (p != Phase::fresh_contact) fresh_ = false;
  enter(p);
  prev_delta_ = delta;
}

void CoverageTracker::ramp() {
  ++c_.ramps;
  if (phase_) ++c_.ramps_in[static_cast<std::size_t>(*phase_)];
}

void CoverageTracker::new_contact_path() {
  phase_.reset();
  prev_delta_.reset();
  separated_ = fresh_ = false;
}

Coverage path_coverage(const oracles::Law& law, const DrivePath& p) {
  LawModel m(law);
  CoverageTracker t;
  for (const auto& s : p.steps)
    t.step(s.delta, m.step(s.delta, s.delta_dot).branch);
  if (p.ramp_steps > 0 && !p.steps.empty()) {
    const double d = p.steps.back().delta;
    for (std::size_t k = 0; k < p.ramp_steps; ++k)
      t.step(d, m.step(d, 0.0).branch);
    t.ramp();
  }
  return t.coverage();
}

Coverage standard_coverage(const oracles::Law& law, std::optional<double> delta_scale) {
  return path_coverage(law, standard_path(path_scale(law, delta_scale)));
}

std::vector<std::pair<Phase, Phase>> transition_list(const Coverage& c) {
  std::vector<std::pair<Phase, Phase>> v;
  for (const auto& [t, n] : c.transitions)
    if (n > 0) v.push_back(t);
  return v;
}

CoverageGap coverage_gap(const Coverage& have, const Coverage& standard) {
  CoverageGap g;
  for (std::size_t i = 0; i < kPhases; ++i)
    if (standard.steps[i] > 0 && have.steps[i] == 0) g.phases.push_back(static_cast<Phase>(i));
  for (const auto& t : transition_list(standard))
    if (!have.transitions.count(t)) g.transitions.push_back(t);
  return g;
}

std::string phases_text(const Coverage& c) {
  std::string s;
  for (std::size_t i = 0; i < kPhases; ++i) {
    if (c.steps[i] == 0) continue;
    if (!s.empty()) s += ", ";
    s += std::string(phase_name(static_cast<Phase>(i))) + " " + std::to_string(c.steps[i]);
  }
  return s.empty() ? "none (never in contact)" : s;
}

std::string transitions_text(const std::vector<std::pair<Phase, Phase>>& t) {
  std::string s;
  for (const auto& [a, b] : t) {
    if (!s.empty()) s += ", ";
    s += std::string(phase_name(a)) + " -> " + phase_name(b);
  }
  return s.empty() ? "none" : s;
}

}  // namespace demkit::verify
