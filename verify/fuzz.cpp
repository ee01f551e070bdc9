#include "verify/fuzz.hpp"

#include <random>

namespace demkit::verify {

FuzzReport fuzz_plugin(const Plugin& plugin, const LawInput& in, const FuzzOptions& opt) {
  FuzzReport r;
  r.scale = path_scale(in.law, opt.delta_scale);
  r.standard = judge_trace(in.law, plugin_trace(plugin, standard_path(r.scale), "standard path"),
                           opt.tol, true, opt.delta_scale);
  r.ramps_driven = drives_ramps(plugin, in);
  std::mt19937_64 g(opt.seed);
  for (std::size_t i = 0; i < opt.paths; ++i) {
    auto p = random_path(g, r.scale, opt.ramp_probability);
    ++r.paths_run;
    if (p.ramp_steps > 0 && !r.ramps_driven) {
      ++r.ramps_skipped;  // not driven: neither checked nor counted
      p.ramp_steps = 0;
      p.ramp_v = 0;
    }
    r.steps_run += p.size();
    r.ramps_run += p.ramp_steps > 0;
    auto m = check_path(plugin, in, p, opt.tol);
    if (!m) r.coverage.merge(path_coverage(in.law, p));  // what was checked in full
    if (m) {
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
