#include "reference/protocol/uniaxial_stop.hpp"

namespace demkit::ref::protocol {

std::string UnconfinedStop::step(const PeakTracker& u, double s) {
  const double eps = u.eps, peak_ = u.peak, eps_peak_ = u.eps_peak;
  const bool strained = eps >= r_.arm_strain;
  armed_ = armed_ || (strained && s >= r_.drop_fraction * peak_);
  if (armed_ && s < r_.drop_fraction * peak_) return "drop";
  if (strained && eps >= eps_peak_ + r_.post_peak_strain) return "post_peak_strain";
  if (eps >= r_.max_strain) return "max_strain";
  return "";
}

}  // namespace demkit::ref::protocol
