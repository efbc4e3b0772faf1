#include "widgets/plot_layout.h"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonParseError>
#include <QSaveFile>

namespace ridescope {
namespace {

const QString kSchemaKey = QStringLiteral("schema");
const QString kXAxisKey = QStringLiteral("x_axis");
const QString kPlotsKey = QStringLiteral("plots");
const QString kChannelsKey = QStringLiteral("channels");
const QString kTime = QStringLiteral("time");
const QString kDistance = QStringLiteral("distance");

// The context of the messages below for lupdate and the translator.
struct LayoutText {
  Q_DECLARE_TR_FUNCTIONS(PlotLayout)
};

void setError(QString* error, const QString& text) {
  if (error) *error = text;
}

}  // namespace

QString layoutSchema() { return QStringLiteral("ridescope.layout/1"); }

QJsonObject layoutToJson(const PlotLayout& layout) {
  QJsonArray plots;
  for (const QStringList& channels : layout.plots) {
    QJsonObject plot;
    plot.insert(kChannelsKey, QJsonArray::fromStringList(channels));
    plots.append(plot);
  }
  QJsonObject json;
  json.insert(kSchemaKey, layoutSchema());
  json.insert(kXAxisKey, layout.x_axis == XAxisMode::Distance ? kDistance : kTime);
  json.insert(kPlotsKey, plots);
  return json;
}

PlotLayout layoutFromJson(const QJsonObject& json, QString* error) {
  const QJsonValue schema = json.value(kSchemaKey);
  if (!schema.isString()) {
    setError(error, LayoutText::tr("\"%1\": missing; this is not a plot layout").arg(kSchemaKey));
    return {};
  }
  if (schema.toString() != layoutSchema()) {
    setError(error, LayoutText::tr("\"%1\": unknown layout schema \"%2\" (expected \"%3\")")
                        .arg(kSchemaKey, schema.toString(), layoutSchema()));
    return {};
  }
  PlotLayout layout;
  const QJsonValue x_axis = json.value(kXAxisKey);
  if (x_axis.isUndefined() || x_axis.toString() == kTime) {
    layout.x_axis = XAxisMode::Time;
  } else if (x_axis.toString() == kDistance) {
    layout.x_axis = XAxisMode::Distance;
  } else {
    setError(error, LayoutText::tr("\"%1\": expected \"time\" or \"distance\"").arg(kXAxisKey));
    return {};
  }
  const QJsonValue plots = json.value(kPlotsKey);
  if (!plots.isArray()) {
    setError(error, LayoutText::tr("\"%1\": expected an array of plots").arg(kPlotsKey));
    return {};
  }
  const QJsonArray plot_array = plots.toArray();
  for (qsizetype i = 0; i < plot_array.size(); ++i) {
    const QString plot_key = kPlotsKey % u'[' % QString::number(i) % u']';
    if (!plot_array.at(i).isObject()) {
      setError(error, LayoutText::tr("\"%1\": expected an object").arg(plot_key));
      return {};
    }
    const QJsonValue channels = plot_array.at(i).toObject().value(kChannelsKey);
    const QString channels_key = plot_key % u'.' % kChannelsKey;
    if (!channels.isArray()) {
      setError(error, LayoutText::tr("\"%1\": expected an array of channel names").arg(channels_key));
      return {};
    }
    QStringList names;
    const QJsonArray channel_array = channels.toArray();
    for (qsizetype j = 0; j < channel_array.size(); ++j) {
      if (!channel_array.at(j).isString() || channel_array.at(j).toString().isEmpty()) {
        setError(error, LayoutText::tr("\"%1[%2]\": expected a channel name").arg(channels_key).arg(j));
        return {};
      }
      names.append(channel_array.at(j).toString());
    }
    layout.plots.append(names);
  }
  return layout;
}

bool saveLayoutFile(const QString& path, const PlotLayout& layout, QString* error) {
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) {
    setError(error, LayoutText::tr("%1: %2").arg(path, file.errorString()));
    return false;
  }
  const QByteArray bytes = QJsonDocument(layoutToJson(layout)).toJson(QJsonDocument::Indented);
  if (file.write(bytes) != bytes.size() || !file.commit()) {
    setError(error, LayoutText::tr("%1: %2").arg(path, file.errorString()));
    return false;
  }
  return true;
}

std::optional<PlotLayout> loadLayoutFile(const QString& path, QString* error) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) {
    setError(error, LayoutText::tr("%1: %2").arg(path, file.errorString()));
    return std::nullopt;
  }
  QJsonParseError parse_error;
  const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &parse_error);
  if (parse_error.error != QJsonParseError::NoError) {
    setError(error, LayoutText::tr("%1: not JSON at offset %2: %3")
                        .arg(path)
                        .arg(parse_error.offset)
                        .arg(parse_error.errorString()));
    return std::nullopt;
  }
  if (!doc.isObject()) {
    setError(error, LayoutText::tr("%1: expected a JSON object").arg(path));
    return std::nullopt;
  }
  QString json_error;
  PlotLayout layout = layoutFromJson(doc.object(), &json_error);
  if (!json_error.isEmpty()) {
    setError(error, LayoutText::tr("%1: %2").arg(path, json_error));
    return std::nullopt;
  }
  return layout;
}

}  // namespace ridescope
