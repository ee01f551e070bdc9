// `demkit verify uniaxial`: another code's uniaxial run (interchange format, bulk_run.hpp)
// measured by the kit's own measurement (bulk_measure.hpp) and compared, quantity by quantity
// and level by level, with a reference: a kit result.json (per-seed values, e.g. a committed
// golden source) or another run in the interchange format, measured the same way.
//
// Verdict per quantity and level: Welch's t-test of the two seed samples at alpha = 0.05 / m,
// m the number of comparisons made (Bonferroni: a run of the reference's own physics is called
// "deviate" in at most 5 % of cases over all its comparisons together); "undecided" when a side
// has fewer than 2 seeds. Overall: "deviate" if any comparison deviates, else "undecided" if any
// is undecided, else "agree".
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cases/bulk/bulk_measure.hpp"
#include "cases/bulk/welch.hpp"

namespace demkit::cases::bulk {

// Per-seed values of the judged quantities at each level.
struct Side {
  std::string source, code;
  std::vector<std::uint64_t> seeds;
  std::vector<double> sigma1;
  // values[level][quantity index of judged_quantities()][seed]
  std::vector<std::vector<std::vector<double>>> values;
  std::vector<bool> given;   // per quantity: the side has it (Z and f_at are optional columns)
  nlohmann::json declared;   // law, particles, geometry, rates as declared (for the notes)
  std::vector<Rates> rates;  // a run's: measured from each seed's and level's curves; a
                             // result's: its parameters (one entry)
};

// The reference's measurement thresholds (its parameters.stages; SPEC §6's otherwise).
MeasureSettings settings_from_result(const nlohmann::json& result);
Side side_from_run(const BulkRun& run, const MeasureSettings& m);
// A kit result.json: flow_function[level][quantity].per_seed; InputError when it has none.
Side side_from_result(const nlohmann::json& result, const std::string& file);

struct Judgement {
  struct Row {
    std::string quantity;
    double sigma1 = 0;
    Comparison c;
    int seeds_for_10pct = 0;  // seeds per side to detect 10 % of the reference mean
  };
  std::vector<Row> rows;
  // The protocol: each platen speed of the run's curves (the one furthest from the reference's)
  // against the reference's; off by more than kRateTol relative is a protocol deviation.
  struct Protocol {
    std::string rate;
    double run = 0, reference = 0, rel = 0;
    bool ok = true;
  };
  std::vector<Protocol> protocol;
  std::string verdict;  // "agree" | "deviate" | "undecided"
  double alpha = 0.05, alpha_each = 0.05, power = 0.8;
  std::vector<std::string> notes;  // declared differences between the run and the reference
  std::string run_source, ref_source;
};

// 1e-3 relative: a prescribed speed read from rows printed with 9 or more digits is exact to far
// better than this (the kit's own curves: 5e-9 for the loading, 1.5e-4 for the unloading, whose
// platen starts a step after the crossing row), and the slips it catches (a speed doubled, mm/s
// for cm/s) are factors.
inline constexpr double kRateTol = 1e-3;

// InputError when a level of the run is not among the reference's.
Judgement judge(const Side& run, const Side& ref, double alpha = 0.05, double power = 0.8);

nlohmann::json judgement_json(const Judgement& j);
std::string judgement_text(const Judgement& j);

}  // namespace demkit::cases::bulk
