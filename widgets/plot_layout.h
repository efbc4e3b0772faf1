#pragma once
// The arrangement of a review window's plots, apart from the widget that shows it: which
// channels each plot holds, top to bottom, and the x-axis. Saved as JSON:
//   {"schema":"ridescope.layout/1","x_axis":"time"|"distance",
//    "plots":[{"channels":["v","ax"]},...]}
// A layout names channels, not rides, so it applies to any ride.

#include "widgets/trace.h"

#include <QJsonObject>
#include <QList>
#include <QString>
#include <QStringList>

#include <optional>

namespace ridescope {

struct PlotLayout {
  XAxisMode x_axis = XAxisMode::Time;
  QList<QStringList> plots;  // channel names per plot, top to bottom
  bool operator==(const PlotLayout&) const = default;
};

// The schema tag written and the only one read.
QString layoutSchema();

QJsonObject layoutToJson(const PlotLayout& layout);
// An empty layout and *error naming the key at fault (e.g. "plots[1].channels") when the
// object is not a layout of the known schema.
PlotLayout layoutFromJson(const QJsonObject& json, QString* error);

// Writes atomically: the old file stays whole if writing fails.
bool saveLayoutFile(const QString& path, const PlotLayout& layout, QString* error);
std::optional<PlotLayout> loadLayoutFile(const QString& path, QString* error);

}  // namespace ridescope
