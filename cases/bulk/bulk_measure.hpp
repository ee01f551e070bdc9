// The bulk quantities of a run in the interchange format (bulk_run.hpp), per seed and level,
// measured by ref::protocol's uniaxial_measure: the code that measures the kit's own runs, fed
// the rows of the CSVs instead of the kit's steps.
#pragma once

#include <string>
#include <vector>

#include "cases/bulk/bulk_run.hpp"
#include "reference/protocol/uniaxial_measure.hpp"

namespace demkit::cases::bulk {

// SPEC §6 thresholds the measurement uses (the reference's, so that both sides are measured
// alike): eta_f at the first sigma_a >= eta_f_stress; a peak is "reached" when sigma_a fell
// below drop_fraction x peak or eps_a passed eps_a(peak) + post_peak_strain after it.
struct MeasureSettings {
  double eta_f_stress = 500, eta_f_stress_alt = 300, rumpf_diameter = 1e-3;
  double drop_fraction = 0.5, post_peak_strain = 0.05;
};

// One seed and level: BranchResult as the kit's runs fill it (stop_reason "collapsed" when the
// platen never touched the unconfined sample, "peak" when the curve went past its peak by a
// stop rule of SPEC §6, "no_peak" when it ended before).
ref::protocol::BranchResult measure_level(const LevelCurves& L, const BulkRun& run,
                                          const MeasureSettings& m);

// The platen speeds a level's curves show (m/s, positive): (first H - last H) / (last t - first t)
// of the confined and unconfined rows, and the reverse over the unloading rows. The platen's
// motion is prescribed, so these are the code's actual rates, whatever run.json declares.
struct Rates {
  double consolidation = 0, unloading = 0, unconfined = 0;
};
Rates measure_rates(const LevelCurves& L);

// The quantities judged, by result.json's names (per level; fill_porosity is the seed's,
// compared at the first level only).
const std::vector<std::string>& judged_quantities();
double quantity(const ref::protocol::BranchResult& b, const std::string& name);

}  // namespace demkit::cases::bulk
