#include "importers/profile_json.h"

#include <QJsonArray>
#include <QJsonDocument>

namespace ridescope {

QJsonObject profileToJson(const AnalysisResult& result, const ProfileContext& context) {
  QJsonObject software{
      {QStringLiteral("version"), context.software_version},
      {QStringLiteral("vehicle"), context.vehicle_name.isEmpty() ? QJsonValue() : QJsonValue(context.vehicle_name)},
      {QStringLiteral("input_sha256"), context.input_sha256},
  };
  if (!context.tuning.isEmpty()) software.insert(QStringLiteral("tuning"), context.tuning);
  const RideSummary& s = result.summary;
  QJsonObject ride{
      {QStringLiteral("duration_s"), s.duration_s},
      {QStringLiteral("distance_m"), s.distance_m},
      {QStringLiteral("samples"), static_cast<qint64>(s.samples)},
      {QStringLiteral("sample_rate_hz"), s.sample_rate_hz},
  };
  QJsonObject profile{
      {QStringLiteral("schema"), QString::fromLatin1(kProfileSchema)},
      {QStringLiteral("software"), software},
      {QStringLiteral("ride"), ride},
  };
  if (result.mass) {
    profile.insert(QStringLiteral("mass"), QJsonObject{
                                               {QStringLiteral("estimate_kg"), result.mass->estimate_kg},
                                               {QStringLiteral("converged"), result.mass->converged},
                                               {QStringLiteral("valid_event_time_s"), result.mass->valid_event_time_s},
                                           });
  }
  if (result.loads) {
    const LoadsSummary& l = *result.loads;
    QJsonObject damage, rainflow;
    for (std::size_t c = 0; c < l.components.size(); ++c) {
      const QString name = QString::fromStdString(l.components[c]);
      damage.insert(name, l.pseudo_damage[c]);
      const loads::FromToMatrix& m = l.matrices[c];
      QJsonArray rows;
      for (std::size_t i = 0; i < m.bins(); ++i) {
        QJsonArray row;
        for (std::size_t j = 0; j < m.bins(); ++j) row.append(m(i, j));
        rows.append(row);
      }
      rainflow.insert(name, QJsonObject{
                                {QStringLiteral("bins"), static_cast<qint64>(m.bins())},
                                {QStringLiteral("lower_N"), m.grid().lower()},
                                {QStringLiteral("upper_N"), m.grid().upper()},
                                {QStringLiteral("from_to"), rows},
                            });
    }
    profile.insert(QStringLiteral("loads"), QJsonObject{
                                                {QStringLiteral("damage_exponent"), l.damage_exponent},
                                                {QStringLiteral("pseudo_damage"), damage},
                                                {QStringLiteral("rainflow"), rainflow},
                                            });
  }
  return profile;
}

QByteArray profileJsonBytes(const AnalysisResult& result, const ProfileContext& context) {
  return QJsonDocument(profileToJson(result, context)).toJson(QJsonDocument::Indented);
}

}  // namespace ridescope
