#include "app/default_layout.h"

#include <array>
#include <initializer_list>

namespace ridescope {

PlotLayout defaultLayout(const Ride& ride) {
  // Speed; accelerations; banking; suspension; engine; brakes (channels.md); and of a
  // simulated ride the true vertical wheel forces.
  const std::initializer_list<std::initializer_list<const char*>> groups{
      {"v"}, {"ax", "ay", "az"}, {"roll"}, {"s_ft", "s_rr"}, {"Te", "gear"}, {"p_ft", "p_rr"},
      {"true_Fz_ft", "true_Fz_rr"}};
  PlotLayout layout;
  for (const auto& group : groups) {
    QStringList plot;
    for (const char* name : group) {
      if (ride.has(name)) plot << QString::fromLatin1(name);
    }
    if (!plot.isEmpty()) layout.plots.append(plot);
  }
  if (layout.plots.isEmpty()) {  // a log of other channels: its first four
    for (const Channel& c : ride.channels()) {
      if (layout.plots.size() == 4) break;
      layout.plots.append(QStringList{QString::fromStdString(c.name())});
    }
  }
  return layout;
}

}  // namespace ridescope
