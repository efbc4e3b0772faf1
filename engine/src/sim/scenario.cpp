#include "ridescope/engine/sim/scenario.h"

namespace ridescope::sim {

double Scenario::length_m() const {
  double sum = 0.0;
  for (const SegmentSpec& s : segments) sum += s.length_m;
  return sum;
}

}  // namespace ridescope::sim
