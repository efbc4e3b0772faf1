#pragma once
// The roughness windows of an analysed ride (section 3.5.4, 4.4.2) as the road views use
// them: on the ride's time base, with what the window found and, for a window of unknown
// class, why (RoughnessWindow::off, with the thresholds of the tuning the analysis ran with).

#include "ridescope/engine/road/roughness_estimator.h"

#include <QString>

#include <array>

#include <cstddef>
#include <optional>
#include <vector>

namespace ridescope {

struct OpenRide;
struct RoughnessSummary;

namespace roadview {

struct Window {
  double t0_s = 0.0, t1_s = 0.0;  // [t0, t1) on the ride's time base
  double x0_m = 0.0, x1_m = 0.0;  // the estimator's distance at both ends
  int road_class = -1;            // road::index of the class; -1 unknown
  double confidence = 0.0;
  double mean_speed_mps = 0.0;
  QString reason;                 // for an unknown window: why (empty: not known)
  std::size_t index = 0;          // in RoughnessSummary::windows
};

class Windows {
 public:
  Windows() = default;
  explicit Windows(const OpenRide& ride);

  bool empty() const { return windows_.empty(); }
  std::size_t size() const { return windows_.size(); }
  const Window& operator[](std::size_t i) const { return windows_[i]; }
  const std::vector<Window>& all() const { return windows_; }
  const RoughnessSummary* summary() const { return summary_; }
  // The window whose [t0, t1) holds t (a time on a boundary belongs to the later window).
  std::optional<std::size_t> at(double t_s) const;
  // Distance per class (A … H, unknown) in m of the windows over [ta, tb], each window's
  // distance prorated by the share of its time inside the range.
  std::array<double, road::kRoadClassCount + 1> distanceIn(double ta_s, double tb_s) const;

 private:
  std::vector<Window> windows_;
  const RoughnessSummary* summary_ = nullptr;
};

// "class C (confidence 0.42), 12.3 km/h" or "unknown: speed below 3.0 m/s".
QString describe(const Window& w);
QString classLetter(int road_class);  // "A" … "H", "?" for -1

}  // namespace roadview
}  // namespace ridescope
