#include "reference/protocol/uniaxial_stop.hpp"

namespace demkit::ref::protocol {

std::string UnconfinedStop::step(double s, double eps) {
  new_peak_ = s > peak_;
  if (new_peak_) {
    peak_ = s;
    eps_peak_ = eps;
  }
  const bool strained = eps >= r_.arm_strain;
  armed_ = armed_ || (strained && s >= r_.drop_fraction * peak_);
  if (armed_ && s < r_.drop_fraction * peak_) return "drop";
  if (strained && eps >= eps_peak_ + r_.post_peak_strain) return "post_peak_strain";
  if (eps >= r_.max_strain) return "max_strain";
  return "";
}

}  // namespace demkit::ref::protocol
