// What a printed trace can resolve. A trace printed with P significant digits carries every
// delta, delta_dot and f_n only to half a unit in its last digit; the oracle re-run along the
// rounded (delta, delta_dot) and compared with the rounded f_n differs from the exact trace by
//
//   r_i = u(f_n) + 2 max|f(delta +- u(delta)) - f(delta)| + max|f(delta_dot +- u(delta_dot)) - f|
//
// at row i (u = half unit, f = the oracle's step from its state before the row). The factor 2 on
// delta covers the history: delta_p follows the largest overlap, printed to the same precision,
// and its force sensitivity (k2 - k1 for n = 1) never exceeds the unloading slope.
#pragma once

#include <vector>

#include "demkit/oracles/law.hpp"
#include "verify/trace.hpp"

namespace demkit::verify {

// Rounding up to this fraction of F is added to the tolerance without being asked: the smallest
// effect of any catalogued fault is 4.0e-4 F (no-history-reset with adhesion, standard path,
// docs/validating-your-code.md section 3), so a verdict widened this much still fails every
// catalogued fault (4x margin; test_trace_precision checks it on 6-digit fault traces). A 6-digit
// trace stays below it up to k2/k1 ~ 10; a 4-digit one (a common %g dump) does not, and the
// verdict then names "trace precision" and the --atol that judges at the trace's precision.
inline constexpr double kAutoWidenRel = 1e-4;

// r_i in N for every row (all zero for a trace built in memory).
std::vector<double> force_resolution(const oracles::Law& law, const Trace& tr);

// The smallest one-significant-digit number >= x (x > 0), e.g. 2.3e-4 -> 3e-4.
double round_up_1(double x);

}  // namespace demkit::verify
