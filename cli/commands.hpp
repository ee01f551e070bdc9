// Sub-command registration of the single `demkit` binary. Each command is a function that
// returns the process exit code; input::InputError thrown from a command becomes one stderr
// line and exit code 2 (in main.cpp).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace demkit::cli {

using Action = std::function<int()>;

// Each adds its sub-commands to `app` and stores the chosen command's action in `action`.
void add_contact_commands(CLI::App& app, Action& action);
void add_oracle_commands(CLI::App& app, Action& action);
void add_case_commands(CLI::App& app, Action& action);
void add_verify_commands(CLI::App& app, Action& action);
void add_bench_commands(CLI::App& app, Action& action);
void add_uniaxial_commands(CLI::App& app, Action& action);
// --jobs and --quiet, for a subcommand that may run uniaxial cases (cases::uniaxial_settings()).
void add_uniaxial_options(CLI::App* sub);

}  // namespace demkit::cli
