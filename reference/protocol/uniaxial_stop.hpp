// The unconfined stage's stop rules (SPEC §6), one step at a time, on the running peak that the
// measurement keeps (PeakTracker, uniaxial_measure.hpp: one peak for the result and the rules)
//
//   drop              sigma_a < drop_fraction x peak, once armed
//   post_peak_strain  eps_a >= eps_a(peak) + post_peak_strain (and eps_a >= arm_strain)
//   max_strain        eps_a >= max_strain (the peak is then "not reached")
//
// Arming [choice] from the sample's own response, not from an absolute stress: the drop rule is
// armed at the first step where the platen has been in contact over at least arm_strain AND the
// sample carries load, sigma_a >= drop_fraction x the running peak. So a first-contact crush of
// the rough top layer (a spike within eps_a ~ 0.0015, then a fall) cannot end the stage: its fall
// comes before arm_strain, and after it the rule waits until the stress is back above half the
// spike. A weak sample (a peak of a few hundred Pa or less) is armed by strain alone and stops
// after its peak. The post-peak-strain rule needs no stress at all: eps_a >= eps_a(peak) + 0.05
// already means the peak lies 0.05 of strain back.
//
// The previous rule armed both once the peak reached an absolute peak_arm_stress = 0.5 kPa. A run
// whose stress passed 0.5 kPa before eps_a = arm_strain and kept above half its running peak from
// there to its stop (every calibrated and reduced run: the stress rises steadily to a peak at
// eps_a >= 0.009) stops at the same step under both rules (tested in
// tests/test_uniaxial_stop.cpp, argued in cases/uniaxial/README.md).
#pragma once

#include <string>

#include "reference/protocol/uniaxial_measure.hpp"

namespace demkit::ref::protocol {

struct StopRules {
  double drop_fraction = 0.5;
  double post_peak_strain = 0.05;
  double max_strain = 0.25;
  double arm_strain = 0.005;
};

class UnconfinedStop {
public:
  explicit UnconfinedStop(const StopRules& r) : r_(r) {}

  // One step in contact (u.contact): sigma_a (Pa) of this step, already observed by u, whose
  // eps, peak and eps_peak include it. Returns the stop reason, or "" to go on.
  std::string step(const PeakTracker& u, double sigma_a);

  bool armed() const { return armed_; }  // the drop rule is armed

private:
  StopRules r_;
  bool armed_ = false;
};

}  // namespace demkit::ref::protocol
