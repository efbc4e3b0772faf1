#pragma once
// A centred moving mean that does not reach across steps of a known input (section 2.3.6,
// the wheel accelerations of eq. 2.14 and 2.55).
//
// The difference quotients ω̇ of the ABS wheel speeds carry the speed's quantisation (0.01
// rad/s in 10 ms is ±1 rad/s²), which the rotational mass of eq. 2.14 turns into ±30 N on
// the rear wheel in first gear; at the extremes of traction and braking, which set the
// pseudo-damage of eq. 2.56, that noise adds to the peaks. A moving mean removes it where
// the wheel's commands (engine torque, brake pressure, gear) hold still. Where they step,
// the wheel's acceleration steps with them within one frame, and a mean across the step
// would put the new acceleration on samples whose torques are still the old ones (a spike
// of the rigid-wheel balance on each side of the step). So the window is cut at the steps:
// each value is the mean of the values of its own segment within ±h samples.
//
// Online: push(x[n]) returns the mean for sample n − h (delay h). A value can be unknown
// (the first difference quotient of a ride, which has no previous speed): it is left out of
// every mean, and its own output is the mean of the known values of its segment around it.
// A window without any known value returns 0.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace ridescope::loads {

class SegmentMean {
 public:
  // h = 0 passes every value through (an unknown one as 0).
  explicit SegmentMean(int half_width) : h_(half_width) {
    if (half_width < 0) throw std::invalid_argument("SegmentMean: negative half width");
    ring_.resize(static_cast<std::size_t>(2 * h_ + 1));
  }

  // `x` belongs to a new segment when `step` is true (its input differs from the previous
  // sample's); `known` false leaves it out.
  double push(double x, bool known, bool step) {
    if (step) ++segment_;
    ring_[head_] = {x, known, segment_, true};
    head_ = head_ + 1 == ring_.size() ? 0 : head_ + 1;
    // The ring now holds samples n − 2h … n, the oldest at head_; the centre is n − h.
    const Entry& centre = ring_[(head_ + static_cast<std::size_t>(h_)) % ring_.size()];
    if (!centre.filled) return 0.0;
    double sum = 0.0;
    int count = 0;
    for (const Entry& e : ring_) {
      if (e.filled && e.known && e.segment == centre.segment) {
        sum += e.value;
        ++count;
      }
    }
    return count > 0 ? sum / count : 0.0;
  }

  void reset() {
    for (Entry& e : ring_) e = {};
    head_ = 0;
    segment_ = 0;
  }
  int delay_samples() const { return h_; }

 private:
  struct Entry {
    double value = 0.0;
    bool known = false;
    std::int64_t segment = 0;
    bool filled = false;
  };
  int h_;
  std::vector<Entry> ring_;
  std::size_t head_ = 0;
  std::int64_t segment_ = 0;
};

}  // namespace ridescope::loads
