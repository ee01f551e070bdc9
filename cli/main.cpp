// demkit: one binary for the reference solver, the oracles and the cases. The command forms are
// a stable interface (README "CLI"); bad input exits 2 with one line naming the field and rule.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli/commands.hpp"
#include "input/input_error.hpp"
#include "reference/protocol/uniaxial.hpp"
#include "reference/solver/numerical_error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"demkit: verification kit for the EEPA adhesive elasto-plastic contact law"};
  app.require_subcommand(1);
  demkit::cli::Action action;
  demkit::cli::add_contact_commands(app, action);
  demkit::cli::add_oracle_commands(app, action);
  demkit::cli::add_case_commands(app, action);
  demkit::cli::add_verify_commands(app, action);
  demkit::cli::add_bench_commands(app, action);
  demkit::cli::add_uniaxial_commands(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "demkit: " << e.what() << "\n";
    return 2;
  }
  try {
    return action ? action() : 2;
  } catch (const demkit::input::InputError& e) {
    std::cerr << "demkit: " << e.what() << "\n";
    return 2;
  } catch (const demkit::ref::NumericalError& e) {  // the run diverged: a failed run, not a defect
    std::cerr << "demkit: " << e.what() << "\n";
    return 1;
  } catch (const demkit::ref::protocol::RunFailure& e) {  // a self-check or stop rule failed
    std::cerr << "demkit: " << e.what() << "\n";
    return 1;
  } catch (const std::filesystem::filesystem_error& e) {
    // a path the user gave cannot be created or written (--out on a file, a read-only folder)
    std::cerr << "demkit: " << e.path1().string()
              << ": cannot create or write: " << e.code().message() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "demkit: internal error: " << e.what() << "\n";
    return 3;
  }
}
