#pragma once
// Traces carried by drag and drop between the channel browser and the plots:
// "application/x-ridescope-trace", a JSON array of {"ride": id, "channel": name}.

#include "widgets/trace.h"

#include <QList>
#include <QString>

class QMimeData;

namespace ridescope {

QString traceMimeType();
// A new object the caller (usually a QDrag) takes ownership of.
QMimeData* traceMimeData(const QList<TraceRef>& traces);
// The traces carried by `mime`; empty when it carries none.
QList<TraceRef> tracesFromMimeData(const QMimeData* mime);

}  // namespace ridescope
