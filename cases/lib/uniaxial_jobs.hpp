// Runs the tasks of a uniaxial case (uniaxial_tasks.hpp): in this process, or as child
// processes of the demkit binary (`EXE uniaxial-task CASE --task path|level --seed S [--level I]
// --work W [--out O] [--quiet]`), at most `jobs` at a time. A level task starts as soon as the
// checkpoint it restores has appeared (checkpoints are renamed into place when complete), so the
// levels of a seed run while its loading path continues. The children share nothing but files,
// so a batch scheduler can run the same commands on other machines.
#pragma once

#include <string>
#include <vector>

#include "cases/lib/uniaxial_tasks.hpp"

namespace demkit::cases::uniaxial {

struct JobOptions {
  int jobs = 1;           // processes at a time
  std::string exe;        // the demkit binary; "" runs every task in this process
  std::string case_file;  // what the children load
  TaskContext ctx;
};

// Throws std::runtime_error listing the tasks that failed (their messages are on stderr).
void run_tasks(const UniaxialSpec& s, const JobOptions& o);

// Default number of jobs: the number of cores.
int default_jobs();

}  // namespace demkit::cases::uniaxial
