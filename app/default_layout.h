#pragma once
// The plots a freshly opened ride gets when nothing is plotted yet: the signals an engineer
// looks at first, as far as the ride has them.

#include "ridescope/engine/ride.h"
#include "widgets/plot_layout.h"

namespace ridescope {

PlotLayout defaultLayout(const Ride& ride);

}  // namespace ridescope
