// demkit contact path --params P.json --path PATH.csv
// Evaluates the reference EEPA law along a prescribed path. Output CSV (stable):
//   t,delta,delta_dot,f_hys,f_nd,f_n,branch,delta_p
// PATH.csv may be a counterexample of `verify plugin` (columns t,delta,delta_dot,v_t): its rows
// are shown with their normal branches; v_t (the trailing tangential ramp, delta held) is not
// evaluated, which a note on stderr says.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "cli/commands.hpp"
#include "input/csv.hpp"
#include "reference/contact/eepa.hpp"
#include "reference/scene/law_params.hpp"

namespace demkit::cli {

void add_contact_commands(CLI::App& app, Action& action) {
  auto* contact = app.add_subcommand("contact", "Evaluate the reference contact law");
  contact->require_subcommand(1);
  auto* path =
      contact->add_subcommand("path", "EEPA force along a prescribed overlap path (CSV out)");
  static std::string params, csv;
  path->add_option("--params", params, "contact-law block (SPEC §9 + mass_star)")->required();
  path->add_option("--path", csv, "CSV with columns t,delta[,delta_dot][,v_t]")->required();
  path->callback([&action] {
    action = [] {
      const auto block = input::load_two_body_file(params);
      const auto p = input::read_path_csv(csv);
      std::size_t ramp = 0;
      for (double v : p.v_t)
        ramp += v != 0.0;
      if (ramp > 0)
        std::cerr << "demkit contact path: note: column 'v_t' is not evaluated (the normal law "
                     "only): its "
                  << ramp << " rows with v_t != 0 (a tangential ramp) are shown with the normal "
                  << "force at their delta\n";
      const auto c = ref::make_eepa_coeffs(ref::scene::eepa_params(block.law));
      const double beta = c.damping_n * std::sqrt(block.mass_star);
      ref::NormalState s;
      std::string out = "t,delta,delta_dot,f_hys,f_nd,f_n,branch,delta_p\n";
      char line[512];
      for (std::size_t i = 0; i < p.t.size(); ++i) {
        const auto f = ref::eepa_normal(c, beta, s, p.delta[i], p.delta_dot[i]);
        std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%s,%.17g\n", p.t[i],
                      p.delta[i], p.delta_dot[i], f.f_hys, f.f_nd, f.f_n,
                      ref::branch_name(f.branch), ref::delta_p_of(s, c.n));
        out += line;
      }
      std::cout << out;
      return 0;
    };
  });
}

}  // namespace demkit::cli
