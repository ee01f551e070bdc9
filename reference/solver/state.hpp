// The state a Solver's step shares with the passes below it (engine/): the system, the options
// and features, the neighbour list with the contact history, and per body the predicted
// velocities and the force sums. Owned by the Solver; every pass is handed it on each call and
// keeps only its own scratch.
#pragma once

#include <vector>

#include "reference/neighbor/history.hpp"
#include "reference/neighbor/neighbor_list.hpp"
#include "reference/solver/history_record.hpp"
#include "reference/solver/options.hpp"
#include "reference/solver/system.hpp"

namespace demkit::ref {

struct SolverState {
  DemSystem sys;
  SolverOptions opt;
  Features feat;

  NeighborList nlist;
  HistoryMap hmap;
  // Per listed pair, its contact history (history_record.hpp): plastic overlap, spring, f_n,
  // f_hys, touching; carried at each build, reset at separation.
  PairHistory pair_history;
  // Per sphere–wall slot s * walls + w: spring, touching (history_record.hpp).
  WallHistory wall_history;

  // Per body: force and torque (about the centre of mass, world frame) of the latest force
  // evaluation; the predicted velocities and spins the dashpots see; the rolling no-reversal
  // cap (rolling scenes only).
  std::vector<Eigen::Vector3d> force, torque;
  std::vector<Eigen::Vector3d> vpred, wpred;
  std::vector<double> roll_stop;
};

}  // namespace demkit::ref
