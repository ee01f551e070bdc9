// The body arrays of a vectorised per-body pass (sphere_pass.cpp, rigid_pass.cpp): flat views
// of the BodyArrays' and the solver's Eigen storage (xyz per body), the calling thread's range
// and the step's constants. Filled by BodyPass::body_rows().
#pragma once

#include <cstddef>

namespace demkit::ref {

struct BodyRows {
  double* x;          // body centres
  double* v;          // velocities
  double* w;          // world spins
  double* F;          // force: read, set to gravity by the first pass
  double* T;          // torque: read, set to 0 by the first pass
  double* vp;         // predicted velocities
  double* wp;         // predicted spins
  double* roll_stop;  // rolling no-reversal cap (empty without rolling)
  const double* inv_mass;
  const double* mass;
  const double* inv_inertia;  // principal 1/I (isotropic: x)
  const double* inertia;
  double g[3];
  double dt;
  std::size_t begin, end;
};

}  // namespace demkit::ref
