// How long to wait for a reply before asking again, from the round trips measured so far (as TCP
// does, RFC 6298): a smoothed round trip and its mean deviation, the timeout their sum with four
// deviations, kept within a floor (the clock's and the scheduler's noise: a spurious timeout
// costs a resync, harmless but not free) and a ceiling (the fixed timeout the streamer used to
// have: no slower than before on a link that never answers in time). A timeout in silence
// doubles the next one, twice at most, until a fresh sample comes: a link that went slow is not
// flooded with probes, and a noisy one (where most silences are lost line ends, not a slower
// link) does not wait ever longer.
#pragma once

namespace penscript::link {

class RttEstimator {
 public:
  RttEstimator(double floor_s, double ceiling_s);

  // A round trip measured on a request sent once (Karn: never on one sent again, whose answer
  // may be to either copy).
  void sample(double rtt_s);
  // A request went unanswered for timeout_s(): wait twice as long next time, up to four times
  // the estimate's and the ceiling.
  void backoff();
  static constexpr int kMaxBackoffs = 2;
  // The wait before a request counts as unanswered. The ceiling before the first sample.
  double timeout_s() const;

  bool has_sample() const { return samples_ > 0; }
  double srtt_s() const { return srtt_; }
  double rttvar_s() const { return rttvar_; }
  long samples() const { return samples_; }

 private:
  double floor_, ceiling_;
  double srtt_ = 0, rttvar_ = 0;
  long samples_ = 0;
  int backoffs_ = 0;
};

}  // namespace penscript::link
