// Solver::check_finite: see numerical_error.hpp.
#include <cmath>
#include <sstream>

#include "reference/solver/numerical_error.hpp"
#include "reference/solver/solver.hpp"

namespace demkit::ref {

void Solver::check_finite() {
  const DemSystem& sys = s_.sys;
  const auto& B = sys.bodies;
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
    if (s < sys.spheres.size()) bad = sys.spheres.body[s];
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
  const auto& S = sys.spheres;
  const auto& nlist = s_.nlist;
  const auto first = nlist.first(), second = nlist.second();
  const auto& touching = s_.pair_history.get<history::Touching>();
  const auto& pfn = s_.pair_history.get<history::NormalForce>();
  std::size_t pick = nlist.size();
  for (std::size_t k = 0; k < nlist.size(); ++k) {
    if (!touching[k] || (S.body[first[k]] != bad && S.body[second[k]] != bad)) continue;
    if (pick == nlist.size() || !std::isfinite(pfn[k])) pick = k;
    if (!std::isfinite(pfn[k])) break;
  }
  if (pick < nlist.size()) {
    m << "; contact: spheres " << first[pick] << " and " << second[pick] << " (bodies "
      << S.body[first[pick]] << ", " << S.body[second[pick]] << "), f_n = " << pfn[pick] << " N";
  } else {
    const std::size_t nw = sys.walls.size();
    const auto& wtouch = s_.wall_history.get<history::Touching>();
    for (std::size_t slot = 0; slot < wtouch.size(); ++slot)
      if (wtouch[slot] && S.body[slot / nw] == bad) {
        m << "; contact: sphere " << slot / nw << " with wall " << slot % nw << " ("
          << sys.walls.name[slot % nw] << "), f_n = " << walls_.normal_force(slot) << " N";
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
  const auto& P = s_.sys.spheres.position;
  std::size_t s = 0;
  while (s < P.size() && P[s].allFinite())
    ++s;
  return s;
}

}  // namespace demkit::ref
