#include "verify/cause.hpp"

#include <algorithm>
#include <cmath>

#include "verify/model.hpp"

namespace demkit::verify {

Candidate score_variant(const oracles::Law& law, const Trace& tr, FaultSet faults,
                        const Tolerance& tol, double scale, std::size_t cutoff,
                        const std::vector<double>* extra) {
  LawModel m(law, faults);
  Candidate c;
  c.faults = faults;
  for (std::size_t i = 0; i < tr.rows(); ++i) {
    const auto r = m.step(tr.delta[i], tr.delta_dot[i]);
    const double err = tr.f_n[i] - r.f_n;
    c.max_abs = std::max(c.max_abs, std::abs(err));
    const double bound = tol.bound(r.f_n, scale) + (extra ? (*extra)[i] : 0.0);
    if (!(std::abs(err) <= bound) && ++c.bad_rows > cutoff) break;
  }
  return c;
}

namespace {
bool better(const Candidate& a, const Candidate& b) {
  if (a.bad_rows != b.bad_rows) return a.bad_rows < b.bad_rows;
  return a.max_abs < b.max_abs;
}
}  // namespace

std::vector<Candidate> recognise(const oracles::Law& law, const Trace& tr, const Tolerance& tol,
                                 double scale, std::size_t correct_bad_rows, std::size_t keep,
                                 const std::vector<double>* extra) {
  std::vector<Candidate> found;
  for (std::size_t i = 0; i < fault_count; ++i) {
    const auto c =
        score_variant(law, tr, bit(static_cast<Fault>(i)), tol, scale, correct_bad_rows, extra);
    if (c.bad_rows < correct_bad_rows) found.push_back(c);
  }
  std::stable_sort(found.begin(), found.end(), better);
  const bool single_explains = !found.empty() && found.front().explains_all();
  if (!single_explains) {
    // pairs: only those that beat every single fault
    const std::size_t cutoff = found.empty() ? correct_bad_rows : found.front().bad_rows;
    std::vector<Candidate> pairs;
    for (std::size_t i = 0; i < fault_count; ++i)
      for (std::size_t j = i + 1; j < fault_count; ++j) {
        const FaultSet s = bit(static_cast<Fault>(i)) | bit(static_cast<Fault>(j));
        const auto c = score_variant(law, tr, s, tol, scale, cutoff, extra);
        if (c.bad_rows < cutoff) pairs.push_back(c);
      }
    found.insert(found.end(), pairs.begin(), pairs.end());
    std::stable_sort(found.begin(), found.end(), better);
  }
  std::size_t n_all = 0;
  while (n_all < found.size() && found[n_all].explains_all())
    ++n_all;
  found.resize(std::min(found.size(), std::max(keep, n_all)));
  return found;
}

}  // namespace demkit::verify
