#pragma once
// Road slope classification of section 3.4: the elevation gain travelled, split into uphill
// and downhill, from the estimated road slope α over the distance x.
//
//   α_p = max(α, 0),  α_n = min(α, 0)                                  (eq. 3.8)
//   h_p = ∫ sin α_p dx,  h_n = ∫ sin α_n dx                            (eq. 3.9)
//   H_p, H_n: the same integrals over each l = 1 km of the distance     (eq. 3.10)
//
// h_n is negative (section 3.6.2: h_n = −343 m). x is the distance travelled along the road,
// so that ∫ sin α dx is the change of elevation exactly.
//
// Online: one sample in, the state updated; an ECU could run it.

#include <vector>

namespace ridescope::road {

struct HillinessTuning {
  double scoring_length_m = 1000.0;  // l of eq. 3.10
};

struct HillinessSegment {
  double start_m = 0.0;
  double length_m = 0.0;  // l, shorter for the last, unfinished segment
  double Hp_m = 0.0;
  double Hn_m = 0.0;
};

class HillinessCounter {
 public:
  explicit HillinessCounter(const HillinessTuning& tuning = {}) : tuning_(tuning) {}

  // The slope α (rad) over the distance dx (m) travelled since the last sample. A NaN slope
  // (no estimate) adds distance but no elevation.
  void step(double dx_m, double slope_rad);
  // Closes the last, unfinished segment.
  void finish();

  double hp_m() const { return hp_; }
  double hn_m() const { return hn_; }
  double distance_m() const { return x_; }
  const std::vector<HillinessSegment>& segments() const { return segments_; }

 private:
  HillinessTuning tuning_;
  double hp_ = 0.0, hn_ = 0.0, x_ = 0.0;
  HillinessSegment open_{};
  bool finished_ = false;
  std::vector<HillinessSegment> segments_;
};

}  // namespace ridescope::road
