#pragma once
// One trace's data as the plots draw it: the channel's raw samples, their position along
// each x-axis, and the min-max pyramid that reduces any visible range to a few points per
// pixel column. Knows nothing of widgets; the PlotArea owns one per graph.
//
// Class invariant: x(mode) is empty or as long as values(), and non-decreasing (time is
// strictly increasing, distance never falls).

#include "ridescope/engine/minmax_pyramid.h"
#include "ridescope/engine/range_stats.h"
#include "ridescope/engine/ride.h"
#include "widgets/qcustomplot_include.h"
#include "widgets/trace.h"

#include <QLocale>
#include <QString>
#include <QVector>

#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace ridescope {

struct OpenRide;

class TraceSeries {
 public:
  // `channel` must belong to `ride`, which the series keeps alive.
  TraceSeries(TraceRef ref, std::shared_ptr<const Ride> ride, const Channel& channel);
  TraceSeries(const TraceSeries&) = delete;
  TraceSeries& operator=(const TraceSeries&) = delete;

  const TraceRef& ref() const { return ref_; }
  const Channel& channel() const { return *channel_; }
  std::span<const double> values() const { return channel_->values(); }
  QString unit() const { return QString::fromStdString(channel_->unit()); }
  bool drawnAsSteps() const;
  bool drawnDashed() const { return channel_->group() == ChannelGroup::Truth; }

  // Position of each sample along the axis; empty in Distance mode until computeDistance,
  // and for a ride without `v`.
  std::span<const double> x(XAxisMode mode) const;
  // The distance at each sample (OpenRide::distanceAt); done once.
  void computeDistance(const OpenRide& ride);
  bool distanceComputed() const { return distance_computed_; }

  // The samples whose x lies in [lo, hi], with one more either side so the line runs off
  // the edges, reduced to about two points per pixel column (min and max in order of
  // occurrence); a NaN point wherever a gap falls. Sorted by x.
  QVector<QCPGraphData> reduced(XAxisMode mode, double lo, double hi, int pixel_columns) const;

  // The value at x from the raw samples: linear between neighbours, held for step
  // channels; NaN outside the samples and next to a gap.
  double valueAt(XAxisMode mode, double x) const;

  // Samples with x in [x0, x1].
  IndexRange indexRange(XAxisMode mode, double x0, double x1) const;

  // Extent of x along the axis and of the finite values; nullopt when there are none.
  std::optional<QCPRange> xExtent(XAxisMode mode) const;
  std::optional<QCPRange> valueExtent() const { return value_extent_; }

  // "12.35 m/s", or the category label of a categorical channel; "—" for NaN.
  QString valueText(double value, const QLocale& locale) const;
  // The unit as a plot writes it after a number; empty for dimensionless channels.
  QString displayUnit() const;

 private:
  TraceRef ref_;
  std::shared_ptr<const Ride> ride_;
  const Channel* channel_;
  MinMaxPyramid pyramid_;
  std::vector<double> distance_x_;
  bool distance_computed_ = false;
  std::optional<QCPRange> value_extent_;
};

}  // namespace ridescope
