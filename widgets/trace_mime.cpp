#include "widgets/trace_mime.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMimeData>

namespace ridescope {
namespace {
const QString kRideKey = QStringLiteral("ride");
const QString kChannelKey = QStringLiteral("channel");
}  // namespace

QString traceMimeType() { return QStringLiteral("application/x-ridescope-trace"); }

QMimeData* traceMimeData(const QList<TraceRef>& traces) {
  QJsonArray array;
  for (const TraceRef& trace : traces) {
    QJsonObject item;
    item.insert(kRideKey, trace.ride_id);
    item.insert(kChannelKey, trace.channel);
    array.append(item);
  }
  auto* mime = new QMimeData;
  mime->setData(traceMimeType(), QJsonDocument(array).toJson(QJsonDocument::Compact));
  return mime;
}

QList<TraceRef> tracesFromMimeData(const QMimeData* mime) {
  QList<TraceRef> traces;
  if (!mime || !mime->hasFormat(traceMimeType())) return traces;
  const QJsonDocument doc = QJsonDocument::fromJson(mime->data(traceMimeType()));
  const QJsonArray array = doc.array();
  for (const QJsonValue& value : array) {
    const QJsonObject item = value.toObject();
    const QString channel = item.value(kChannelKey).toString();
    if (!item.value(kRideKey).isDouble() || channel.isEmpty()) continue;
    traces.append(TraceRef{item.value(kRideKey).toInt(), channel});
  }
  return traces;
}

}  // namespace ridescope
