#include "cases/lib/uniaxial_jobs.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <deque>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <stdexcept>
#include <thread>

#include "input/input_error.hpp"
#include "reference/protocol/uniaxial.hpp"

extern char** environ;

namespace demkit::cases::uniaxial {
namespace fs = std::filesystem;

namespace {

struct Task {
  bool path = true;
  std::uint64_t seed = 0;
  int level = -1;
  std::string name() const {
    return "seed " + std::to_string(seed) + (path ? " path" : " level " + std::to_string(level));
  }
};

pid_t spawn(const JobOptions& o, const Task& t) {
  std::vector<std::string> args = {
      o.exe,    "uniaxial-task",        o.case_file, "--task",  t.path ? "path" : "level",
      "--seed", std::to_string(t.seed), "--work",    o.ctx.work};
  if (!t.path) {
    args.push_back("--level");
    args.push_back(std::to_string(t.level));
  }
  if (!o.ctx.out.empty()) {
    args.push_back("--out");
    args.push_back(o.ctx.out);
  }
  if (o.ctx.quiet) args.push_back("--quiet");
  if (o.ctx.resume) args.push_back("--resume");
  std::vector<char*> argv;
  for (auto& a : args)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, o.exe.c_str(), nullptr, nullptr, argv.data(), environ);
  if (rc != 0) throw std::runtime_error("cannot start " + o.exe + ": " + std::strerror(rc));
  return pid;
}

void run_here(const UniaxialSpec& s, const Task& t, const TaskContext& ctx) {
  if (t.path)
    run_path_task(s, t.seed, ctx);
  else
    run_level_task(s, t.seed, t.level, ctx);
}

}  // namespace

int default_jobs() {
  const unsigned n = std::thread::hardware_concurrency();
  return n ? static_cast<int>(n) : 1;
}

void run_tasks(const UniaxialSpec& s, const JobOptions& o) {
  const auto& seeds = s.params.seeds;
  const int levels = static_cast<int>(s.params.sigma1.size());
  fs::create_directories(o.ctx.work);
  for (auto seed : seeds)
    fs::create_directories(fs::path(o.ctx.work) / ("seed" + std::to_string(seed)));
  // Resuming: a task whose result file exists finished (results are renamed into place last).
  auto finished = [&](const Task& t) {
    return o.ctx.resume && fs::exists(t.path ? path_result_file(o.ctx, t.seed)
                                             : level_result_file(o.ctx, t.seed, t.level));
  };
  if (o.exe.empty() || o.jobs <= 1) {
    for (auto seed : seeds)
      for (int i = -1; i < levels; ++i) {
        const Task t{i < 0, seed, i};
        if (!finished(t)) run_here(s, t, o.ctx);
      }
    return;
  }
  std::deque<Task> ready;
  std::set<std::pair<std::uint64_t, int>> queued;
  std::set<std::uint64_t> paths_done;  // exited, successfully or not
  for (auto seed : seeds) {
    if (finished({true, seed, -1}))
      paths_done.insert(seed);
    else
      ready.push_back({true, seed, -1});
    for (int i = 0; i < levels; ++i)
      if (finished({false, seed, i})) queued.insert({seed, i});
  }
  std::map<pid_t, Task> running;
  std::vector<std::string> failed;
  bool only_run_failures = true, any_bad_input = false;
  for (;;) {
    bool progress = false;
    // Level tasks whose checkpoint has appeared (a failed path's missing ones never will).
    for (auto seed : seeds)
      for (int i = 0; i < levels; ++i) {
        if (queued.count({seed, i})) continue;
        if (!fs::exists(checkpoint_file(o.ctx, seed, s.branching ? i : -1))) continue;
        queued.insert({seed, i});
        ready.push_back({false, seed, i});
        progress = true;
      }
    while (static_cast<int>(running.size()) < o.jobs && !ready.empty()) {
      // Levels first: they free their checkpoint's seed for the report soonest.
      auto it = ready.begin();
      for (auto j = ready.begin(); j != ready.end(); ++j)
        if (!j->path) {
          it = j;
          break;
        }
      const Task t = *it;
      ready.erase(it);
      running[spawn(o, t)] = t;
      progress = true;
    }
    int status = 0;
    pid_t pid;
    while ((pid = waitpid(-1, &status, WNOHANG)) > 0) {
      const auto it = running.find(pid);
      if (it == running.end()) continue;
      const Task t = it->second;
      running.erase(it);
      if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
        failed.push_back(t.name());
        // exit 1: the task's run failed (self-check, stop rule, divergence), not the code;
        // exit 2: bad input (a damaged checkpoint found by --resume)
        const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        if (code == 2) any_bad_input = true;
        if (code != 1 && code != 2) only_run_failures = false;
      }
      if (t.path) paths_done.insert(t.seed);
      progress = true;
    }
    bool all_queued = true;
    for (auto seed : seeds)
      for (int i = 0; i < levels; ++i)
        if (!queued.count({seed, i}) && !paths_done.count(seed)) all_queued = false;
    // a finished path whose checkpoints exist is picked up by the next discovery pass
    if (running.empty() && ready.empty() && all_queued && paths_done.size() == seeds.size()) {
      bool more = false;
      for (auto seed : seeds)
        for (int i = 0; i < levels; ++i)
          if (!queued.count({seed, i}) &&
              fs::exists(checkpoint_file(o.ctx, seed, s.branching ? i : -1)))
            more = true;
      if (!more) break;
    }
    if (!progress) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (!failed.empty()) {
    std::string m = "uniaxial: " + std::to_string(failed.size()) + " task(s) failed:";
    for (const auto& f : failed)
      m += " [" + f + "]";
    m += " (their messages are above)";
    if (only_run_failures && any_bad_input) throw input::InputError(m);
    if (only_run_failures) throw ref::protocol::RunFailure(m);
    throw std::runtime_error(m);
  }
}

}  // namespace demkit::cases::uniaxial
