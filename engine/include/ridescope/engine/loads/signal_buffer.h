#pragma once
// The signal buffer of Figure 2.8 (section 2.3.6): "Since the road slope estimator causes a
// delay, a signal buffer was implemented to synchronise all of the input values for the
// wheel force calculation."
//
// Each channel arrives already delayed by its own filter, differentiator or estimator
// (its arrival delay, in samples). The buffer holds every channel back by the difference to
// the largest arrival delay, so that all outputs of one push() belong to the same input
// instant: total_delay() samples before the newest input.
//
// Class invariant: delay(k) + arrival_delay(k) == total_delay() for every channel k.
// Online and allocation-free after construction; the first push() primes every channel
// with its first value (as if the signal had always had it).

#include <algorithm>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <vector>

namespace ridescope::loads {

// A fixed delay of `delay` samples: push(x[n]) returns x[n − delay].
class DelayLine {
 public:
  explicit DelayLine(int delay = 0) : ring_(static_cast<std::size_t>(std::max(delay, 0)) + 1, 0.0) {
    if (delay < 0) throw std::invalid_argument("DelayLine: negative delay");
  }
  double push(double x) {
    if (!primed_) {
      std::fill(ring_.begin(), ring_.end(), x);
      primed_ = true;
    }
    ring_[head_] = x;
    head_ = head_ + 1 == ring_.size() ? 0 : head_ + 1;
    return ring_[head_];  // the oldest sample, `delay` pushes ago
  }
  void reset() { primed_ = false; }
  int delay() const { return static_cast<int>(ring_.size()) - 1; }

 private:
  std::vector<double> ring_;
  std::size_t head_ = 0;
  bool primed_ = false;
};

class SignalBuffer {
 public:
  // One channel per entry of `arrival_delays` (samples, ≥ 0). `minimum_total_delay` leaves
  // room for a later, slower source (e.g. an estimator whose delay is not yet known).
  explicit SignalBuffer(std::span<const int> arrival_delays, int minimum_total_delay = 0) {
    total_ = minimum_total_delay;
    for (int d : arrival_delays) {
      if (d < 0) throw std::invalid_argument("SignalBuffer: negative arrival delay");
      total_ = std::max(total_, d);
    }
    arrival_.assign(arrival_delays.begin(), arrival_delays.end());
    lines_.reserve(arrival_.size());
    for (int d : arrival_) lines_.emplace_back(total_ - d);
  }

  std::size_t channels() const { return lines_.size(); }
  int total_delay() const { return total_; }
  int arrival_delay(std::size_t k) const { return arrival_[k]; }
  int delay(std::size_t k) const { return lines_[k].delay(); }

  // in[k]: channel k as it arrives now; out[k]: channel k at the common instant.
  void push(std::span<const double> in, std::span<double> out) {
    if (in.size() != lines_.size() || out.size() != lines_.size()) {
      throw std::invalid_argument("SignalBuffer: one value per channel");
    }
    for (std::size_t k = 0; k < lines_.size(); ++k) out[k] = lines_[k].push(in[k]);
  }
  void reset() {
    for (DelayLine& l : lines_) l.reset();
  }

 private:
  std::vector<int> arrival_;
  std::vector<DelayLine> lines_;
  int total_ = 0;
};

}  // namespace ridescope::loads
