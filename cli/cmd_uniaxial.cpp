// The hidden sub-command that runs one task of a uniaxial case in its own process (started by
// the case runner, cases/lib/uniaxial_jobs.hpp; a batch scheduler can run the same command):
//   demkit uniaxial-task CASE.json --task path|level --seed S [--level I] --work DIR [--out DIR]
//   [--quiet] [--resume]
// Registering the commands also tells the case runner which binary to start for its tasks.
#include <string>

#include "cases/lib/case_file.hpp"
#include "cases/lib/uniaxial_tasks.hpp"
#include "cli/commands.hpp"
#include "input/input_error.hpp"

namespace demkit::cli {

void add_uniaxial_commands(CLI::App& app, Action& action) {
  cases::uniaxial_settings().exe = "/proc/self/exe";
  static std::string file, task, work, out;
  static std::uint64_t seed = 0;
  static int level = -1;
  static bool quiet = false, resume = false;
  auto* t =
      app.add_subcommand("uniaxial-task", "one task of a uniaxial case (started by run/check)");
  t->group("");  // hidden from --help
  t->add_option("case", file)->required();
  t->add_option("--task", task)->required()->check(CLI::IsMember({"path", "level"}));
  t->add_option("--seed", seed)->required();
  t->add_option("--level", level);
  t->add_option("--work", work)->required();
  t->add_option("--out", out);
  t->add_flag("--quiet", quiet);
  t->add_flag("--resume", resume);
  t->callback([&action] {
    action = [] {
      const auto c = cases::load_case(file);
      const auto* s = std::get_if<cases::UniaxialSpec>(&c.spec);
      if (!s) throw input::InputError(file + ": kind: uniaxial-task needs a \"uniaxial\" case");
      const cases::uniaxial::TaskContext ctx{work, out, quiet, resume};
      if (task == "path") {
        cases::uniaxial::run_path_task(*s, seed, ctx);
      } else {
        if (level < 0 || level >= static_cast<int>(s->params.sigma1.size()))
          throw input::InputError("--level: must index the case's sigma1 levels");
        cases::uniaxial::run_level_task(*s, seed, level, ctx);
      }
      return 0;
    };
  });
}

}  // namespace demkit::cli
