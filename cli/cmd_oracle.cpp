// demkit oracle collision --params P.json --v0 V   -> {"restitution", "contact_time",
//                                                      "max_overlap", "max_force", "stuck"}
// demkit oracle capture --params P.json           -> {"capture_velocity"}
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "cli/commands.hpp"
#include "demkit/oracles/capture.hpp"
#include "demkit/oracles/collision.hpp"
#include "input/oracle_law.hpp"
#include "reference/scene/law_params.hpp"

namespace demkit::cli {
namespace {
nlohmann::json num(double x, bool null_it) {
  return null_it || !std::isfinite(x) ? nlohmann::json(nullptr) : nlohmann::json(x);
}
}  // namespace

void add_oracle_commands(CLI::App& app, Action& action) {
  auto* oracle = app.add_subcommand("oracle", "Independent single-contact oracles");
  oracle->require_subcommand(1);
  static std::string params;
  static double v0 = NAN;
  auto* col = oracle->add_subcommand("collision", "Head-on collision from first touch at v0");
  col->add_option("--params", params, "contact-law block (SPEC §9 + mass_star)")->required();
  col->add_option("--v0", v0, "approach speed at first touch, m/s")->required();
  col->callback([&action] {
    action = [] {
      const auto b = input::load_two_body_file(params);
      if (!(v0 > 0) || !std::isfinite(v0))
        throw input::InputError("--v0: must be a finite number > 0");
      const auto r = oracles::collide(input::to_oracle_law(b.law, b.mass_star), v0);
      nlohmann::json j;
      j["restitution"] = num(r.restitution, r.stuck);
      j["contact_time"] = num(r.contact_time, r.stuck);
      j["max_overlap"] = num(r.max_overlap, r.stuck);
      j["max_force"] = num(r.max_force, r.stuck);
      j["stuck"] = r.stuck;
      std::cout << j.dump() << "\n";
      return 0;
    };
  });
  auto* cap = oracle->add_subcommand("capture", "Capture velocity (largest v0 that sticks)");
  cap->add_option("--params", params, "contact-law block (SPEC §9 + mass_star)")->required();
  cap->callback([&action] {
    action = [] {
      const auto b = input::load_two_body_file(params);
      nlohmann::json j;
      try {
        j["capture_velocity"] = oracles::capture_velocity(input::to_oracle_law(b.law, b.mass_star));
      } catch (const std::domain_error& e) {  // the oracle found no rebound at any speed it tried
        j["capture_velocity"] = nullptr;
        j["note"] = e.what();
      }
      std::cout << j.dump() << "\n";
      return 0;
    };
  });
}

}  // namespace demkit::cli
