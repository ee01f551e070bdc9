// The units of work of a uniaxial case, each runnable in this process or in a child process
// (`demkit uniaxial-task`, see uniaxial_jobs.hpp): they talk through files in a work directory
// only (checkpoints and small JSON results, all written atomically).
//
//   path task (seed)        fill; branching: the loading path to the highest sigma1 with a
//                           checkpoint at every crossing; otherwise a checkpoint of the fill
//   level task (seed, i)    branching: restore the crossing's checkpoint, unload + unconfined;
//                           otherwise: restore the fill, load to sigma1_i, unload + unconfined
//
// Resuming (TaskContext::resume, `demkit run CASE --out DIR --resume`): a path task continues
// from its latest checkpoint (the fill's, or a crossing's) with the state it had there (the
// path-state file beside it: results so far, balance checks, curve rows), so a run killed at any
// moment and resumed gives the uninterrupted run's results and curves bit for bit. Each
// path-state file is written before its checkpoint is renamed into place: a checkpoint that
// exists has its state.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "cases/lib/uniaxial_spec.hpp"

namespace demkit::cases::uniaxial {

struct TaskContext {
  std::string work;     // checkpoints and task results
  std::string out;      // CSV/VTK outputs ("" = none)
  bool quiet = false;   // no progress on stderr
  bool resume = false;  // path tasks continue from their latest checkpoint in `work`
};

void run_path_task(const UniaxialSpec& s, std::uint64_t seed, const TaskContext& ctx);
void run_level_task(const UniaxialSpec& s, std::uint64_t seed, int level, const TaskContext& ctx);

// Files in the work directory. level -1: the fill's checkpoint.
std::string checkpoint_file(const TaskContext& ctx, std::uint64_t seed, int level);
std::string path_result_file(const TaskContext& ctx, std::uint64_t seed);
std::string level_result_file(const TaskContext& ctx, std::uint64_t seed, int level);
// The path task's state at checkpoint_file(ctx, seed, level), for resuming.
std::string path_state_file(const TaskContext& ctx, std::uint64_t seed, int level);
// Output directories below ctx.out: "seed<S>" and "seed<S>/sigma<kPa>kPa".
std::string seed_dir(std::uint64_t seed);
std::string level_dir(std::uint64_t seed, double sigma1);

}  // namespace demkit::cases::uniaxial
