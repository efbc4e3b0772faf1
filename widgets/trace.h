#pragma once
// What a plot shows: one channel of one open ride, and the quantity along the x-axis.

#include <QMetaType>
#include <QString>

namespace ridescope {

struct TraceRef {
  int ride_id = 0;
  QString channel;
  bool operator==(const TraceRef&) const = default;
};

// Time: the channel's own time base in s. Distance: distance travelled in m at each sample
// (OpenRide::distanceAt), for rides that have a `v` channel.
enum class XAxisMode { Time, Distance };

}  // namespace ridescope

Q_DECLARE_METATYPE(ridescope::TraceRef)
