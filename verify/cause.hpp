// The recogniser: re-runs a failing trace's (delta, delta_dot) path with every fault of the
// catalogue, then with every pair of faults when no single fault explains it, and ranks the
// variants by how many rows they leave out of tolerance (then by their largest error).
#pragma once

#include <cstddef>
#include <vector>

#include "demkit/oracles/law.hpp"
#include "verify/faults.hpp"
#include "verify/tolerance.hpp"
#include "verify/trace.hpp"

namespace demkit::verify {

struct Candidate {
  FaultSet faults = 0;
  std::size_t bad_rows = 0;  // rows out of tolerance when the trace is compared with this variant
  double max_abs = 0;        // N
  bool explains_all() const { return bad_rows == 0; }
};

// Compares the trace with the law carrying `faults`; stops counting once bad_rows > cutoff.
// `extra` (N per row, optional) widens the tolerance of each row (the trace's printed precision).
Candidate score_variant(const oracles::Law& law, const Trace& tr, FaultSet faults,
                        const Tolerance& tol, double scale, std::size_t cutoff,
                        const std::vector<double>* extra = nullptr);

// Variants that leave fewer rows out of tolerance than the correct law does (correct_bad_rows),
// best first; at most `keep`. Ties that explain every row are all kept (ambiguous causes).
std::vector<Candidate> recognise(const oracles::Law& law, const Trace& tr, const Tolerance& tol,
                                 double scale, std::size_t correct_bad_rows, std::size_t keep = 3,
                                 const std::vector<double>* extra = nullptr);

}  // namespace demkit::verify
