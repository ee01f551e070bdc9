// Solver::check_finite: see numerical_error.hpp.
#include <cmath>
#include <sstream>

#include "reference/solver/numerical_error.hpp"
#include "reference/solver/solver.hpp"

namespace demkit::ref {

void Solver::check_finite() {
  const auto& B = sys_.bodies;
  std::size_t bad = B.size();
  for (std::size_t b = 0; b < B.size(); ++b)
    if (!B.position[b].allFinite() || !B.velocity[b].allFinite() || !B.omega[b].allFinite()) {
      bad = b;
      break;
    }
  // Stopped at a list rebuild (diverged_) with every body state finite but a sphere position
  // not: name that sphere's body.
  if (bad == B.size() && diverged_) {
    const std::size_t s = first_nonfinite_sphere();
    if (s < sys_.spheres.size()) bad = sys_.spheres.body[s];
  }
  if (bad == B.size()) {
    last_finite_step_ = steps_;
    return;
  }
  std::ostringstream m;
  m.precision(6);
  m << "solver: non-finite state at step " << steps_ << " (t = " << time_ << " s; finite at step "
    << last_finite_step_ << "): body " << bad << " position (" << B.position[bad].transpose()
    << ") velocity (" << B.velocity[bad].transpose() << ") spin (" << B.omega[bad].transpose()
    << ")";
  // A contact of that body: a non-finite one first, else any touching one.
  const auto& S = sys_.spheres;
  const auto first = nlist_.first(), second = nlist_.second();
  const auto& touching = pair_history_.get<history::Touching>();
  const auto& pfn = pair_history_.get<history::NormalForce>();
  std::size_t pick = nlist_.size();
  for (std::size_t k = 0; k < nlist_.size(); ++k) {
    if (!touching[k] || (S.body[first[k]] != bad && S.body[second[k]] != bad)) continue;
    if (pick == nlist_.size() || !std::isfinite(pfn[k])) pick = k;
    if (!std::isfinite(pfn[k])) break;
  }
  if (pick < nlist_.size()) {
    m << "; contact: spheres " << first[pick] << " and " << second[pick] << " (bodies "
      << S.body[first[pick]] << ", " << S.body[second[pick]] << "), f_n = " << pfn[pick] << " N";
  } else {
    const std::size_t nw = sys_.walls.size();
    const auto& wtouch = wall_history_.get<history::Touching>();
    for (std::size_t slot = 0; slot < wtouch.size(); ++slot)
      if (wtouch[slot] && S.body[slot / nw] == bad) {
        m << "; contact: sphere " << slot / nw << " with wall " << slot % nw << " ("
          << sys_.walls.name[slot % nw] << "), f_n = " << wfn_[slot] << " N";
        pick = 0;
        break;
      }
    if (pick != 0) m << "; no contact of that body";
  }
  m << ". Likely causes: a time step above the stability limit, overlaps at the start, or a "
       "non-finite input";
  throw NumericalError(m.str(), steps_, bad);
}

std::size_t Solver::first_nonfinite_sphere() const {
  const auto& P = sys_.spheres.position;
  std::size_t s = 0;
  while (s < P.size() && P[s].allFinite())
    ++s;
  return s;
}

}  // namespace demkit::ref
