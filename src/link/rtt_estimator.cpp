#include "rtt_estimator.h"

#include <algorithm>
#include <cmath>

namespace penscript::link {

RttEstimator::RttEstimator(double floor_s, double ceiling_s)
    : floor_(floor_s), ceiling_(std::max(floor_s, ceiling_s)) {}

void RttEstimator::sample(double rtt_s) {
  if (!(rtt_s >= 0) || !std::isfinite(rtt_s)) return;  // a clock step, not a round trip
  if (samples_ == 0) {
    srtt_ = rtt_s;
    rttvar_ = rtt_s / 2;
  } else {
    // RFC 6298's gains: 1/4 for the deviation (updated first, from the old mean), 1/8 for the mean.
    rttvar_ = 0.75 * rttvar_ + 0.25 * std::fabs(srtt_ - rtt_s);
    srtt_ = 0.875 * srtt_ + 0.125 * rtt_s;
  }
  ++samples_;
  backoffs_ = 0;
}

void RttEstimator::backoff() {
  if (backoffs_ < kMaxBackoffs) ++backoffs_;
}

double RttEstimator::timeout_s() const {
  if (samples_ == 0) return ceiling_;
  const double rto = std::clamp(srtt_ + 4 * rttvar_, floor_, ceiling_);
  return std::min(ceiling_, std::ldexp(rto, backoffs_));
}

}  // namespace penscript::link
