#include "ridescope/engine/road/hilliness.h"

#include <algorithm>
#include <cmath>

namespace ridescope::road {

void HillinessCounter::step(double dx_m, double slope_rad) {
  if (!(dx_m > 0.0) || finished_) return;
  const double sin_a = std::isfinite(slope_rad) ? std::sin(slope_rad) : 0.0;
  const double l = tuning_.scoring_length_m;
  double rest = dx_m;
  // A sample that crosses a segment boundary is split in proportion (α constant over it).
  while (l > 0.0 && open_.length_m + rest >= l) {
    const double part = l - open_.length_m;
    (sin_a >= 0.0 ? open_.Hp_m : open_.Hn_m) += sin_a * part;  // eq. 3.8, 3.10
    open_.length_m = l;
    segments_.push_back(open_);
    open_ = HillinessSegment{open_.start_m + l, 0.0, 0.0, 0.0};
    rest -= part;
  }
  (sin_a >= 0.0 ? open_.Hp_m : open_.Hn_m) += sin_a * rest;
  open_.length_m += rest;
  (sin_a >= 0.0 ? hp_ : hn_) += sin_a * dx_m;  // eq. 3.8, 3.9
  x_ += dx_m;
}

void HillinessCounter::finish() {
  if (finished_) return;
  finished_ = true;
  if (open_.length_m > 0.0) segments_.push_back(open_);
}

}  // namespace ridescope::road
