#include "app/default_layout.h"

#include <array>
#include <initializer_list>

namespace ridescope {

PlotLayout defaultLayout(const Ride& ride) {
  // Speed; accelerations; banking; suspension; engine; brakes (channels.md); and of a
  // simulated ride the true vertical wheel forces. A ride with the estimates of chapter 2
  // shows each estimate with its truth, as Figures 2.9–2.14 do.
  const std::initializer_list<std::initializer_list<const char*>> raw{
      {"v"}, {"ax", "ay", "az"}, {"roll"}, {"s_ft", "s_rr"}, {"Te", "gear"}, {"p_ft", "p_rr"},
      {"true_Fz_ft", "true_Fz_rr"}};
  const std::initializer_list<std::initializer_list<const char*>> estimated{
      {"v"}, {"slope_est", "true_slope"}, {"mass_est", "true_mass"}, {"FX_ft", "true_Fx_ft"}, {"FX_rr", "true_Fx_rr"},
      {"FZ_ft", "true_Fz_ft"}, {"FZ_rr", "true_Fz_rr"}};
  const auto& groups = ride.has("slope_est") ? estimated : raw;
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
