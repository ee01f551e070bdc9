// The hidden sub-command that runs one task of a uniaxial case in its own process (started by
// the case runner, cases/lib/uniaxial_jobs.hpp; a batch scheduler can run the same command):
//   demkit uniaxial-task CASE.json --task path|level --seed S [--level I] --work DIR [--out DIR]
//   [--quiet] [--resume]
// and the one that prepares a work directory for tasks started by a workflow engine instead of
// `demkit run` (studies/, Snakemake):
//   demkit uniaxial-stamp CASE.json --work DIR
// It writes DIR/case.json, the stamp `demkit run CASE --out OUT --resume` compares (the case id
// and its resolved parameters, as run_uniaxial_case writes them when it starts a run), so that
// once the engine has run every task into OUT/work, `demkit run CASE --out OUT --resume` finds
// every task finished and only assembles OUT/result.json (then removes OUT/work).
// Registering the commands also tells the case runner which binary to start for its tasks.
#include <filesystem>
#include <string>

#include "cases/lib/case_file.hpp"
#include "cases/lib/uniaxial_tasks.hpp"
#include "cli/commands.hpp"
#include "input/input_error.hpp"
#include "reference/io/atomic_file.hpp"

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

  static std::string stamp_file, stamp_work;
  auto* st = app.add_subcommand("uniaxial-stamp",
                                "stamp a work directory for a uniaxial case's tasks (studies/)");
  st->group("");  // hidden from --help
  st->add_option("case", stamp_file)->required();
  st->add_option("--work", stamp_work)->required();
  st->callback([&action] {
    action = [] {
      const auto c = cases::load_case(stamp_file);
      const auto* s = std::get_if<cases::UniaxialSpec>(&c.spec);
      if (!s)
        throw input::InputError(stamp_file + ": kind: uniaxial-stamp needs a \"uniaxial\" case");
      const nlohmann::json stamp = cases::uniaxial_stamp(c, *s);  // what run_uniaxial_case compares
      std::filesystem::create_directories(stamp_work);
      ref::io::write_file_atomically((std::filesystem::path(stamp_work) / "case.json").string(),
                                     stamp.dump(1) + "\n");
      return 0;
    };
  });
}

}  // namespace demkit::cli
