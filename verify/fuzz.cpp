#include "verify/fuzz.hpp"

#include <random>

namespace demkit::verify {

FuzzReport fuzz_plugin(const Plugin& plugin, const LawInput& in, const FuzzOptions& opt) {
  FuzzReport r;
  r.scale = path_scale(in.law, opt.delta_scale);
  r.standard =
      judge_trace(in.law, plugin_trace(plugin, standard_path(r.scale), "standard path"), opt.tol);
  std::mt19937_64 g(opt.seed);
  for (std::size_t i = 0; i < opt.paths; ++i) {
    const auto p = random_path(g, r.scale, opt.ramp_probability);
    ++r.paths_run;
    r.steps_run += p.size();
    r.ramps_run += p.ramp_steps > 0;
    if (auto m = check_path(plugin, in, p, opt.tol)) {
      r.failing_path = i;
      r.original = p;
      r.original_mismatch = *m;
      const FailCheck fails = [&](const DrivePath& c) {
        return check_path(plugin, in, c, opt.tol);
      };
      r.minimal = shrink(p, *m, fails, r.scale.delta_c);
      break;
    }
  }
  return r;
}

}  // namespace demkit::verify
