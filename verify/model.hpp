// The EEPA normal law along a prescribed (delta, delta_dot) sequence: the oracle's SPEC §1 table
// (oracles::path_step) plus the dashpot and the limit_force clamp, optionally with faults from
// the catalogue injected around it. With no faults this is the truth every verdict uses.
#pragma once

#include "demkit/oracles/law.hpp"
#include "demkit/oracles/path.hpp"
#include "verify/faults.hpp"

namespace demkit::verify {

struct StepResult {
  double f_hys = 0;  // N
  double f_nd = 0;   // N, beta_n delta_dot (0 out of contact)
  double f_n = 0;    // N, total (after the clamp)
  oracles::Branch branch = oracles::Branch::free;
  double delta_p_before = 0;  // m
  double delta_p = 0;         // m, after the step
};

class LawModel {
public:
  explicit LawModel(const oracles::Law& law, FaultSet faults = 0);

  // One step at overlap delta moving at delta_dot (> 0 approaching). delta <= 0 ends the
  // contact (and resets the history unless the no-history-reset fault is injected).
  StepResult step(double delta, double delta_dot);
  void reset() { state_ = {}; }

  const oracles::Law& law() const { return law_; }
  FaultSet faults() const { return faults_; }
  double beta_n() const { return beta_; }

private:
  oracles::Law law_;   // as given
  oracles::Law used_;  // with the parameter faults applied
  FaultSet faults_;
  double beta_;
  bool clamp_;
  oracles::PathState state_;
};

}  // namespace demkit::verify
