#include "verify/shrink.hpp"

#include <cmath>

namespace demkit::verify {
namespace {

// Everything after the failing step is irrelevant.
DrivePath truncate(DrivePath p, const Mismatch& m) {
  if (m.step < p.steps.size()) {
    p.steps.resize(m.step + 1);
    p.ramp_steps = 0;
  } else {
    p.ramp_steps = m.step - p.steps.size() + 1;
  }
  return p;
}

double round_to(double x, double unit, int decimals) {
  const double s = std::pow(10.0, decimals);
  return std::round(x / unit * s) / s * unit;
}

class Shrinker {
public:
  Shrinker(const DrivePath& p, const Mismatch& m, const FailCheck& f)
      : cur_(truncate(p, m)), mm_(m), fails_(f) {}

  bool attempt(const DrivePath& cand) {
    ++evaluations_;
    if (auto m = fails_(cand)) {
      cur_ = truncate(cand, *m);
      mm_ = *m;
      return true;
    }
    return false;
  }

  bool remove_chunks() {
    bool changed = false;
    for (std::size_t chunk = std::max<std::size_t>(cur_.steps.size() / 2, 1); chunk >= 1;
         chunk /= 2) {
      for (std::size_t i = 0; i < cur_.steps.size();) {
        DrivePath c = cur_;
        c.steps.erase(c.steps.begin() + static_cast<long>(i),
                      c.steps.begin() + static_cast<long>(std::min(i + chunk, c.steps.size())));
        if (attempt(c))
          changed = true;
        else
          i += chunk;
      }
      if (chunk == 1) break;
    }
    return changed;
  }

  // A normal force wrong on a ramp step: the same steps as normal holds (delta kept,
  // delta_dot = 0, no tangential call), so the counterexample needs no ramp.
  bool ramp_to_holds() {
    if (mm_.tangential || cur_.ramp_steps == 0 || cur_.steps.empty()) return false;
    DrivePath c = cur_;
    const double d = c.steps.back().delta;
    c.steps.insert(c.steps.end(), c.ramp_steps, PathStep{d, 0.0});
    c.ramp_steps = 0;
    c.ramp_v = 0;
    return attempt(c);
  }

  bool shorten_ramp() {
    bool changed = false;
    while (cur_.ramp_steps > 1) {
      DrivePath c = cur_;  // half the steps, twice the speed: the same final displacement
      c.ramp_steps = cur_.ramp_steps / 2;
      c.ramp_v =
          cur_.ramp_v * static_cast<double>(cur_.ramp_steps) / static_cast<double>(c.ramp_steps);
      DrivePath d = cur_;
      d.ramp_steps = cur_.ramp_steps - 1;
      if (attempt(c) || attempt(d))
        changed = true;
      else
        break;
    }
    return changed;
  }

  bool simplify_values(double dc) {
    bool changed = false;
    {
      DrivePath c = cur_;
      bool any = false;
      for (auto& s : c.steps) {
        any = any || s.delta_dot != 0;
        s.delta_dot = 0;
      }
      if (any && attempt(c)) changed = true;
    }
    for (std::size_t i = 0; i < cur_.steps.size(); ++i) {
      if (cur_.steps[i].delta_dot != 0) {
        DrivePath c = cur_;
        c.steps[i].delta_dot = 0;
        if (attempt(c)) changed = true;
      }
      for (int dec = 0; dec <= 3; ++dec) {
        const double d = cur_.steps[i].delta;
        const double r = d <= 0 ? 0.0 : round_to(d, dc, dec);
        if (r == d || (d > 0 && !(r > 0))) continue;
        DrivePath c = cur_;
        c.steps[i].delta = r;
        if (attempt(c)) {
          changed = true;
          break;
        }
      }
      const double v = cur_.steps[i].delta_dot, vu = dc / cur_.dt;
      for (int dec = 0; dec <= 2 && v != 0; ++dec) {
        const double r = round_to(v, vu, dec);
        if (r == v || r == 0) continue;
        DrivePath c = cur_;
        c.steps[i].delta_dot = r;
        if (attempt(c)) {
          changed = true;
          break;
        }
      }
    }
    if (cur_.ramp_steps > 0) {
      const double vu = dc / cur_.dt;
      for (int dec = 0; dec <= 3; ++dec) {
        const double r = round_to(cur_.ramp_v, vu, dec);
        if (r == cur_.ramp_v || r == 0) continue;
        DrivePath c = cur_;
        c.ramp_v = r;
        if (attempt(c)) {
          changed = true;
          break;
        }
      }
    }
    return changed;
  }

  ShrinkResult result() const { return {cur_, mm_, evaluations_}; }

private:
  DrivePath cur_;
  Mismatch mm_;
  const FailCheck& fails_;
  std::size_t evaluations_ = 0;
};

}  // namespace

ShrinkResult shrink(const DrivePath& failing, const Mismatch& m, const FailCheck& fails,
                    double dc) {
  Shrinker s(failing, m, fails);
  for (int round = 0; round < 30; ++round) {
    bool changed = s.ramp_to_holds();
    changed = s.remove_chunks() || changed;
    changed = s.shorten_ramp() || changed;
    changed = s.simplify_values(dc) || changed;
    if (!changed) break;
  }
  return s.result();
}

}  // namespace demkit::verify
