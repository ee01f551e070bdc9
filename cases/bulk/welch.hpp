// Two samples of one quantity over seeds compared by Welch's t-test (unequal variances), with the
// power of the comparison: the smallest difference the seeds could detect, and the seeds a given
// difference needs. The t distribution is Boost.Math's.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace demkit::cases::bulk {

struct Sample {
  std::size_t n = 0;  // finite values
  double mean = 0;
  double sd = 0;  // sample standard deviation (n - 1); NaN for n < 2
};
Sample summarize(const std::vector<double>& values);  // non-finite values left out

struct Comparison {
  Sample run, ref;
  double diff = 0;  // run.mean - ref.mean
  double se = 0;    // sqrt(sd_run^2 / n_run + sd_ref^2 / n_ref)
  double t = 0, df = 0, p = 1;
  double alpha = 0.05, power = 0.8;
  // Smallest |difference| detected with probability `power` at level alpha:
  // (t_{1 - alpha/2, df} + t_{power, df}) se. NaN when undecided.
  double detectable = 0;
  // "agree" (p >= alpha), "deviate" (p < alpha), "undecided" (a side has fewer than 2 seeds:
  // no scatter to test against)
  std::string verdict;
};
Comparison welch(const Sample& run, const Sample& ref, double alpha, double power);

// The seeds per side (each side with its own sd; the run's taken as the reference's when
// unknown) at which `difference` is detected with `power` at `alpha`; 0 when more than 1000.
int seeds_to_detect(const Comparison& c, double difference);

}  // namespace demkit::cases::bulk
