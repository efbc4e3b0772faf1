#include "importers/profile_json.h"

#include "importers/json_object.h"

#include <QJsonArray>

#include <cmath>
#include <numbers>

namespace ridescope {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

QJsonArray numbers(const std::vector<double>& values) {
  QJsonArray out;
  for (const double x : values) out.append(x);
  return out;
}

QString classLabel(const std::optional<road::RoadClass>& c) {
  return c ? QString(QChar::fromLatin1(road::letter(*c))) : QStringLiteral("unknown");
}

// profile.md `hilliness`: h_p, h_n (eq. 3.9) and H_p, H_n per scoring segment (eq. 3.10).
QJsonObject hillinessJson(const HillinessSummary& h) {
  QJsonArray per_km;
  for (const road::HillinessSegment& s : h.per_km) {
    per_km.append(QJsonObject{{QStringLiteral("start_m"), s.start_m},
                              {QStringLiteral("Hp_m"), s.Hp_m},
                              {QStringLiteral("Hn_m"), s.Hn_m}});
  }
  return {{QStringLiteral("hp_m"), h.hp_m}, {QStringLiteral("hn_m"), h.hn_m}, {QStringLiteral("per_km"), per_km}};
}

// profile.md `curves`: the kept curves (Table 3.4), C per segment (eq. 3.7) and the r̄_c–γ̄ count.
QJsonObject curvesJson(const CurvesSummary& c) {
  QJsonArray events, per_km, counts;
  for (const road::CurveEvent& e : c.events) {
    events.append(QJsonObject{{QStringLiteral("t_start_s"), e.t_start_s},
                              {QStringLiteral("t_end_s"), e.t_end_s},
                              {QStringLiteral("mean_radius_m"), e.mean_radius_m},
                              {QStringLiteral("mean_angle_deg"), e.mean_angle_rad * kDegPerRad},
                              {QStringLiteral("curviness_rad"), e.curviness_rad}});
  }
  for (const road::CurvinessSegment& s : c.per_km) {
    per_km.append(QJsonObject{{QStringLiteral("start_m"), s.start_m}, {QStringLiteral("C_rad"), s.curviness_rad}});
  }
  for (const std::vector<double>& row : c.counts.counts) counts.append(numbers(row));
  const QJsonObject radius_angle{{QStringLiteral("radius_edges_m"), numbers(c.counts.edges.radius_m)},
                                 {QStringLiteral("angle_edges_deg"), numbers(c.counts.edges.angle_deg)},
                                 {QStringLiteral("counts"), counts}};
  return {{QStringLiteral("events"), events},
          {QStringLiteral("per_km"), per_km},
          {QStringLiteral("radius_angle_counts"), radius_angle}};
}

// profile.md `roughness`: distance per ISO 8608 class and the windows merged into segments.
QJsonObject roughnessJson(const RoughnessSummary& r) {
  QJsonObject distance;
  for (const road::RoadClass c : road::kAllRoadClasses) distance.insert(classLabel(c), r.distance_m[road::index(c)]);
  distance.insert(QStringLiteral("unknown"), r.distance_m[road::kRoadClassCount]);
  QJsonArray segments;
  for (const road::RoughnessSegment& s : r.segments) {
    segments.append(QJsonObject{{QStringLiteral("t_start_s"), s.t_start_s},
                                {QStringLiteral("t_end_s"), s.t_end_s},
                                {QStringLiteral("class"), classLabel(s.road_class)}});
  }
  return {{QStringLiteral("distance_m"), distance}, {QStringLiteral("segments"), segments}};
}

// profile.md `impacts`: the detected special events with their standardised features.
QJsonObject impactsJson(const ImpactsSummary& i) {
  QJsonArray events;
  for (const impact::ImpactEvent& e : i.events) {
    const std::string_view label = impact::label(e.label);
    events.append(QJsonObject{{QStringLiteral("t_s"), e.t_s},
                              {QStringLiteral("class"), QString::fromLatin1(label.data(), static_cast<qsizetype>(label.size()))},
                              {QStringLiteral("x1"), e.x[0]},
                              {QStringLiteral("x2"), e.x[1]}});
  }
  return {{QStringLiteral("events"), events}};
}

}  // namespace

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
  if (result.hilliness) profile.insert(QStringLiteral("hilliness"), hillinessJson(*result.hilliness));
  if (result.curves) profile.insert(QStringLiteral("curves"), curvesJson(*result.curves));
  if (result.roughness) profile.insert(QStringLiteral("roughness"), roughnessJson(*result.roughness));
  if (result.impacts) profile.insert(QStringLiteral("impacts"), impactsJson(*result.impacts));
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
  if (!result.time_at_level.empty()) {
    QJsonObject levels;
    for (const TimeAtLevelSummary& l : result.time_at_level) {
      levels.insert(QString::fromStdString(l.name),
                    QJsonObject{{QStringLiteral("edges"), numbers(l.edges)}, {QStringLiteral("seconds"), numbers(l.seconds)}});
    }
    profile.insert(QStringLiteral("time_at_level"), levels);
  }
  return profile;
}

QByteArray profileJsonBytes(const AnalysisResult& result, const ProfileContext& context) {
  return readableJson(profileToJson(result, context));
}

}  // namespace ridescope
