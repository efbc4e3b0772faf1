#include "importers/profile_json.h"

#include <QJsonDocument>

namespace ridescope {

QJsonObject profileToJson(const AnalysisResult& result, const ProfileContext& context) {
  QJsonObject software{
      {QStringLiteral("version"), context.software_version},
      {QStringLiteral("vehicle"), context.vehicle_name.isEmpty() ? QJsonValue() : QJsonValue(context.vehicle_name)},
      {QStringLiteral("input_sha256"), context.input_sha256},
  };
  const RideSummary& s = result.summary;
  QJsonObject ride{
      {QStringLiteral("duration_s"), s.duration_s},
      {QStringLiteral("distance_m"), s.distance_m},
      {QStringLiteral("samples"), static_cast<qint64>(s.samples)},
      {QStringLiteral("sample_rate_hz"), s.sample_rate_hz},
  };
  return QJsonObject{
      {QStringLiteral("schema"), QString::fromLatin1(kProfileSchema)},
      {QStringLiteral("software"), software},
      {QStringLiteral("ride"), ride},
  };
}

QByteArray profileJsonBytes(const AnalysisResult& result, const ProfileContext& context) {
  return QJsonDocument(profileToJson(result, context)).toJson(QJsonDocument::Indented);
}

}  // namespace ridescope
