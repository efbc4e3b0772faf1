// `ridescope validate` (cli.md): the thesis' validations rerun on the shipped simulated
// rides (resources/validation), with the product's analysis path, printed as tables and
// written to DIR/validation.json.
//
// loads: Figures 2.9-2.11 and Table 2.2 (validation/loads_validation.h). road: Table 3.5 on
// the linear model's A-H track, the Table 3.4 curves and the mountain ride's hilliness
// (validation/road_validation.h). impacts: the Table 4.2 obstacles, service rides and
// manoeuvres, Table 4.5's confusion matrix of the decision tree and Table 4.4's accuracies
// (validation/impact_validation.h); also writes DIR/impact_model.json, the tree trained on
// the whole set (the bundled resources/models/impact_default.json is such a file).
//
// Exit status: 0 when every acceptance is met; 1 when one is not (the tables and the file
// are written all the same: they are the result); 2 for a usage error; 3 when a shipped
// ride or the vehicle cannot be read. `all` runs loads, road and impacts.

#include "app/app_info.h"
#include "app/cli/command.h"
#include "importers/atomic_file.h"
#include "importers/bundled_impact_model.h"
#include "importers/simulation_files.h"
#include "importers/tuning_file.h"
#include "importers/validation_scenarios.h"
#include "importers/vehicle_file.h"
#include "ridescope/engine/sim/simulation.h"
#include "ridescope/engine/validation/impact_validation.h"
#include "ridescope/engine/validation/loads_validation.h"
#include "ridescope/engine/validation/road_validation.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <cmath>
#include <future>
#include <mutex>
#include <thread>

namespace ridescope::cli {
namespace {

using namespace validation;

constexpr const char* kVehicle = "reference";

QString fixed(double v, int decimals) {
  return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("-");
}
QString signedFixed(double v, int decimals) {
  return std::isfinite(v) ? (v >= 0.0 ? QStringLiteral("+") : QString()) + QString::number(v, 'f', decimals)
                          : QStringLiteral("-");
}
QString verdict(bool pass) { return pass ? QStringLiteral("pass") : QStringLiteral("FAIL"); }
QJsonValue number(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); }

// A column-aligned table: the first column left-aligned, the others right-aligned.
QString table(const QStringList& header, const QList<QStringList>& rows) {
  QList<qsizetype> width(header.size(), 0);
  for (qsizetype c = 0; c < header.size(); ++c) width[c] = header[c].size();
  for (const QStringList& r : rows) {
    for (qsizetype c = 0; c < r.size() && c < width.size(); ++c) width[c] = std::max(width[c], r[c].size());
  }
  auto line = [&width](const QStringList& cells) {
    QString out;
    for (qsizetype c = 0; c < cells.size(); ++c) {
      if (c) out += QStringLiteral("  ");
      out += c == 0 ? cells[c].leftJustified(width[c]) : cells[c].rightJustified(width[c]);
    }
    return out;
  };
  QStringList lines{line(header)};
  QString rule;
  for (qsizetype c = 0; c < width.size(); ++c) rule += QString(width[c], QLatin1Char('-')) + (c + 1 < width.size() ? QStringLiteral("  ") : QString());
  lines << rule;
  for (const QStringList& r : rows) lines << line(r);
  return lines.join(QLatin1Char('\n'));
}

QString plateauText(const LoadsValidation& v) {
  QList<QStringList> rows;
  for (const PlateauRow& r : v.plateaus) {
    rows << QStringList{QString::fromStdString(r.ride), fixed(r.speed_kmh, 1), signedFixed(r.grade_pct, 1),
                        signedFixed(r.estimate_pct, 2), signedFixed(r.error_pp, 2), fixed(r.worst_pp, 2),
                        verdict(r.pass)};
  }
  return QStringLiteral("Figure 2.9, road slope on the proving ground's plateaus (acceptance: mean within %1 "
                        "percentage point of the grade; %2 m left out at either end)\n")
             .arg(kPlateauTolerance_pp)
             .arg(kPlateauMargin_m) +
         table({QStringLiteral("ride"), QStringLiteral("km/h"), QStringLiteral("grade %"),
                QStringLiteral("estimate %"), QStringLiteral("error pp"), QStringLiteral("worst pp"),
                QStringLiteral("result")},
               rows);
}

QString elevationText(const LoadsValidation& v) {
  QList<QStringList> rows;
  for (const ElevationRow& r : v.elevation) {
    rows << QStringList{QString::fromStdString(r.ride) + QStringLiteral(", gain"), fixed(r.distance_km, 1),
                        fixed(r.gain_true_m, 1), fixed(r.gain_estimated_m, 1), fixed(r.gain_gps_m, 1),
                        signedFixed(r.gain_error_pct, 2), verdict(std::abs(r.gain_error_pct) <= 100.0 * kElevationTolerance)};
    rows << QStringList{QString::fromStdString(r.ride) + QStringLiteral(", descent"), fixed(r.distance_km, 1),
                        fixed(r.descent_true_m, 1), fixed(r.descent_estimated_m, 1), QStringLiteral("-"),
                        signedFixed(r.descent_error_pct, 2),
                        verdict(std::abs(r.descent_error_pct) <= 100.0 * kElevationTolerance)};
  }
  return QStringLiteral("Figure 2.10, elevation integrated from the estimated slope (acceptance: within %1 % of "
                        "the truth)\n")
             .arg(100.0 * kElevationTolerance) +
         table({QStringLiteral("ride"), QStringLiteral("km"), QStringLiteral("true m"), QStringLiteral("estimated m"),
                QStringLiteral("GPS m"), QStringLiteral("error %"), QStringLiteral("result")},
               rows);
}

QString inBand(double minutes) { return minutes < 0.0 ? QStringLiteral("never") : fixed(minutes, 1) + QStringLiteral(" min"); }

QString massText(const LoadsValidation& v) {
  QStringList parts;
  for (const MassRow& r : v.mass) {
    QList<QStringList> rows;
    for (const MassCheckpoint& c : r.checkpoints) {
      rows << QStringList{fixed(c.t_min, 1), fixed(c.true_kg, 1), fixed(c.estimate_kg, 1), signedFixed(c.error_pct, 1)};
    }
    parts << QStringLiteral("Figure 2.11, mass on the %1 (%2 min, start value %3 kg; acceptance: within ±%4 % after at "
                            "most %5 min, and at most %6 min after the passenger got on)\n")
                 .arg(QString::fromStdString(r.ride), fixed(r.duration_min, 1), fixed(r.start_kg, 0))
                 .arg(100.0 * kMassBand)
                 .arg(kSoloWithin_s / 60.0)
                 .arg(kTwoUpWithin_s / 60.0) +
                 table({QStringLiteral("minute"), QStringLiteral("true kg"), QStringLiteral("estimate kg"),
                        QStringLiteral("error %")},
                       rows) +
                 QLatin1Char('\n') +
                 table({QStringLiteral(""), QStringLiteral("true kg"), QStringLiteral("in ±5 % from"),
                        QStringLiteral("result")},
                       {{QStringLiteral("solo"), fixed(r.solo_true_kg, 1), inBand(r.solo_in_band_min), verdict(r.solo_pass)},
                        {QStringLiteral("two-up, passenger at %1 min").arg(fixed(r.passenger_at_min, 1)),
                         fixed(r.two_up_true_kg, 1),
                         r.two_up_in_band_after_min < 0.0 ? QStringLiteral("never")
                                                          : QStringLiteral("%1 min after riding on").arg(fixed(r.two_up_in_band_after_min, 1)),
                         verdict(r.two_up_pass)}}) +
                 QStringLiteral("\nsolo estimate before the stop %1 kg; final %2 kg (%3 %); valid acceleration events %4 s")
                     .arg(fixed(r.solo_estimate_kg, 1), fixed(r.final_estimate_kg, 1), signedFixed(r.final_error_pct, 1),
                          fixed(r.valid_event_time_s, 0));
  }
  return parts.join(QStringLiteral("\n\n"));
}

QString damageText(const LoadsValidation& v) {
  QList<QStringList> rows;
  for (const DamageRow& r : v.damage) {
    rows << QStringList{QString::fromStdString(r.component), QString::number(r.d_truth, 'g', 4),
                        QString::number(r.d_estimate, 'g', 4), fixed(r.ratio, 3), verdict(r.pass),
                        r.goal ? QStringLiteral("met") : QStringLiteral("not met")};
  }
  const QString ride = v.damage.empty() ? QString() : QString::fromStdString(v.damage.front().ride);
  return QStringLiteral("Table 2.2, pseudo-damage d_truth / d_estimated on the %1 (acceptance: in [%2, %3]; the "
                        "thesis' goal: within ±%4 %)\n")
             .arg(ride)
             .arg(kRatioLower, 0, 'f', 2)
             .arg(kRatioUpper, 0, 'f', 2)
             .arg(100.0 * kRatioGoal) +
         table({QStringLiteral("component"), QStringLiteral("d_truth"), QStringLiteral("d_estimated"),
                QStringLiteral("ratio"), QStringLiteral("acceptance"), QStringLiteral("±5 % goal")},
               rows);
}

QJsonObject loadsJson(const LoadsValidation& v) {
  QJsonArray plateaus, elevation, mass, damage;
  for (const PlateauRow& r : v.plateaus) {
    plateaus.append(QJsonObject{{QStringLiteral("ride"), QString::fromStdString(r.ride)},
                                {QStringLiteral("speed_kmh"), number(r.speed_kmh)},
                                {QStringLiteral("grade_pct"), number(r.grade_pct)},
                                {QStringLiteral("estimate_pct"), number(r.estimate_pct)},
                                {QStringLiteral("error_pp"), number(r.error_pp)},
                                {QStringLiteral("worst_pp"), number(r.worst_pp)},
                                {QStringLiteral("length_m"), number(r.length_m)},
                                {QStringLiteral("pass"), r.pass}});
  }
  for (const ElevationRow& r : v.elevation) {
    elevation.append(QJsonObject{{QStringLiteral("ride"), QString::fromStdString(r.ride)},
                                 {QStringLiteral("distance_km"), number(r.distance_km)},
                                 {QStringLiteral("gain_true_m"), number(r.gain_true_m)},
                                 {QStringLiteral("gain_estimated_m"), number(r.gain_estimated_m)},
                                 {QStringLiteral("gain_gps_m"), number(r.gain_gps_m)},
                                 {QStringLiteral("gain_error_pct"), number(r.gain_error_pct)},
                                 {QStringLiteral("descent_true_m"), number(r.descent_true_m)},
                                 {QStringLiteral("descent_estimated_m"), number(r.descent_estimated_m)},
                                 {QStringLiteral("descent_error_pct"), number(r.descent_error_pct)},
                                 {QStringLiteral("pass"), r.pass}});
  }
  for (const MassRow& r : v.mass) {
    QJsonArray checkpoints;
    for (const MassCheckpoint& c : r.checkpoints) {
      checkpoints.append(QJsonObject{{QStringLiteral("t_min"), number(c.t_min)},
                                     {QStringLiteral("true_kg"), number(c.true_kg)},
                                     {QStringLiteral("estimate_kg"), number(c.estimate_kg)},
                                     {QStringLiteral("error_pct"), number(c.error_pct)}});
    }
    auto minutes = [](double m) { return m < 0.0 ? QJsonValue() : number(m); };
    mass.append(QJsonObject{{QStringLiteral("ride"), QString::fromStdString(r.ride)},
                            {QStringLiteral("duration_min"), number(r.duration_min)},
                            {QStringLiteral("start_kg"), number(r.start_kg)},
                            {QStringLiteral("passenger_at_min"), number(r.passenger_at_min)},
                            {QStringLiteral("solo_true_kg"), number(r.solo_true_kg)},
                            {QStringLiteral("two_up_true_kg"), number(r.two_up_true_kg)},
                            {QStringLiteral("solo_estimate_kg"), number(r.solo_estimate_kg)},
                            {QStringLiteral("solo_in_band_min"), minutes(r.solo_in_band_min)},
                            {QStringLiteral("two_up_in_band_after_min"), minutes(r.two_up_in_band_after_min)},
                            {QStringLiteral("final_estimate_kg"), number(r.final_estimate_kg)},
                            {QStringLiteral("final_error_pct"), number(r.final_error_pct)},
                            {QStringLiteral("valid_event_time_s"), number(r.valid_event_time_s)},
                            {QStringLiteral("checkpoints"), checkpoints},
                            {QStringLiteral("solo_pass"), r.solo_pass},
                            {QStringLiteral("two_up_pass"), r.two_up_pass},
                            {QStringLiteral("pass"), r.pass()}});
  }
  for (const DamageRow& r : v.damage) {
    damage.append(QJsonObject{{QStringLiteral("ride"), QString::fromStdString(r.ride)},
                              {QStringLiteral("component"), QString::fromStdString(r.component)},
                              {QStringLiteral("d_truth"), number(r.d_truth)},
                              {QStringLiteral("d_estimated"), number(r.d_estimate)},
                              {QStringLiteral("ratio"), number(r.ratio)},
                              {QStringLiteral("pass"), r.pass},
                              {QStringLiteral("goal_met"), r.goal}});
  }
  const QJsonObject acceptance{{QStringLiteral("plateau_tolerance_pp"), kPlateauTolerance_pp},
                               {QStringLiteral("elevation_tolerance"), kElevationTolerance},
                               {QStringLiteral("mass_band"), kMassBand},
                               {QStringLiteral("solo_within_s"), kSoloWithin_s},
                               {QStringLiteral("two_up_within_s"), kTwoUpWithin_s},
                               {QStringLiteral("ratio_range"), QJsonArray{kRatioLower, kRatioUpper}},
                               {QStringLiteral("ratio_goal"), kRatioGoal}};
  return QJsonObject{{QStringLiteral("passed"), v.passed()},
                     {QStringLiteral("acceptance"), acceptance},
                     {QStringLiteral("slope_plateaus"), plateaus},
                     {QStringLiteral("elevation"), elevation},
                     {QStringLiteral("mass"), mass},
                     {QStringLiteral("pseudo_damage"), damage}};
}

// ---- road (chapter 3) ----

struct RoadResult {
  ClassConfusion confusion;
  CurveValidation curves;
  std::vector<HillinessRow> hilliness;
  int rides = 0;
  double simulated_s = 0.0;
  bool passed() const {
    return confusion.passed() && curves.passed() &&
           std::all_of(hilliness.begin(), hilliness.end(), [](const HillinessRow& r) { return r.pass; });
  }
};

double rideDuration(const Ride& ride) {
  const Channel* v = ride.find("v");
  return v && v->size() > 0 ? v->time_s().back() - v->time_s().front() : 0.0;
}

// Table 3.5 on the linear model's track, the curves of Table 3.4 and the hilliness of the
// "elevation" rides; the three parts run side by side.
RoadResult validateRoad(const VehicleFile& vehicle, const sim::Scenario& curvy, const std::vector<sim::Scenario>& hilly,
                        const std::function<bool(double)>& progress) {
  std::mutex mutex;
  int done = 0;
  const int parts = 2 + static_cast<int>(hilly.size());
  auto finished = [&] {
    std::lock_guard lock(mutex);
    ++done;
    if (progress) progress(static_cast<double>(done) / parts);
  };
  RoadResult out;
  auto curves = std::async(std::launch::async, [&] {
    CurveValidation c = validateCurves(curvy.name, rideCurves(curvy, vehicle.vehicle));
    finished();
    return c;
  });
  std::vector<std::future<std::pair<HillinessRow, double>>> hills;
  for (const sim::Scenario& scenario : hilly) {
    hills.push_back(std::async(std::launch::async, [&, scenario_ptr = &scenario] {
      sim::SimulationResult r = sim::simulate(*scenario_ptr, vehicle.vehicle);
      addGpsChannels(r, *scenario_ptr);
      HillinessRow row = validateHilliness(scenario_ptr->name, r.ride, vehicle.vehicle, vehicle.tuning);
      finished();
      return std::pair{row, rideDuration(r.ride)};
    }));
  }
  out.confusion = confusionOf(rideLinearRoadTrack(vehicle.vehicle));
  finished();
  out.curves = curves.get();
  out.rides = 1;
  for (auto& h : hills) {
    auto [row, seconds] = h.get();
    out.hilliness.push_back(row);
    out.simulated_s += seconds;
    ++out.rides;
  }
  return out;
}

QString confusionText(const RoadResult& r) {
  const ClassConfusion& m = r.confusion;
  QStringList header{QStringLiteral("actual \\ predicted")};
  for (road::RoadClass c : road::kAllRoadClasses) header << QString(QLatin1Char(road::letter(c)));
  header << QStringLiteral("unknown") << QStringLiteral("correct %");
  QList<QStringList> rows;
  for (std::size_t a = 0; a < road::kRoadClassCount; ++a) {
    QStringList row{QString(QLatin1Char(road::letter(road::kAllRoadClasses[a])))};
    int total = 0;
    for (std::size_t p = 0; p <= road::kRoadClassCount; ++p) {
      row << QString::number(m.counts[a][p]);
      total += m.counts[a][p];
    }
    row << (total > 0 ? fixed(100.0 * m.counts[a][a] / total, 1) : QStringLiteral("-"));
    rows << row;
  }
  return QStringLiteral("Table 3.5, ISO 8608 classes of 1 s windows on the A-H test track (Figure 3.13: %1 s per class "
                        "from %2 m/s to v_max of Table 3.1), the linear model of eq. 3.15 as the truth (acceptance: "
                        "at least %3 % correct, none more than one class off)\n")
             .arg(kTrackSecondsPerClass)
             .arg(kTrackStartSpeed_mps)
             .arg(100.0 * kClassShare) +
         table(header, rows) +
         QStringLiteral("\n%1 windows, %2 correct (%3 %), %4 more than one class off or unknown: %5")
             .arg(m.windows)
             .arg(m.correct)
             .arg(fixed(100.0 * m.share(), 1))
             .arg(m.far_off)
             .arg(verdict(m.passed()));
}

QString curvesText(const RoadResult& r) {
  QList<QStringList> rows;
  for (const CurveRow& c : r.curves.rows) {
    rows << QStringList{QString::number(c.id), fixed(c.radius_m, 0), fixed(c.radius_mean_m, 1), fixed(c.radius_estimated_m, 1),
                        signedFixed(c.radius_error_pct, 1), fixed(c.angle_deg, 0), fixed(c.angle_estimated_deg, 0),
                        signedFixed(c.angle_error_pct, 1), fixed(c.curviness_estimated_rad, 2), QString::number(c.found),
                        verdict(c.pass)};
  }
  return QStringLiteral("Table 3.4, the fourteen curves on the %1 (acceptance: each found once, r_c and gamma within %2 % "
                        "of the curve's mean radius L / angle and its angle; R is the arc's radius, Table 3.4's value)\n")
             .arg(QString::fromStdString(r.curves.ride))
             .arg(100.0 * kCurveTolerance) +
         table({QStringLiteral("curve"), QStringLiteral("R m"), QStringLiteral("L/angle m"), QStringLiteral("r_c m"), QStringLiteral("error %"),
                QStringLiteral("angle deg"), QStringLiteral("gamma deg"), QStringLiteral("error %"),
                QStringLiteral("c rad"), QStringLiteral("found"), QStringLiteral("result")},
               rows) +
         QStringLiteral("\ncurves found where the road is straight: %1").arg(r.curves.spurious);
}

QString hillinessText(const RoadResult& r) {
  QList<QStringList> rows;
  for (const HillinessRow& h : r.hilliness) {
    rows << QStringList{QString::fromStdString(h.ride), fixed(h.distance_km, 1), fixed(h.hp_true_m, 1),
                        fixed(h.hp_estimated_m, 1), signedFixed(h.hp_error_pct, 2), fixed(h.hn_true_m, 1),
                        fixed(h.hn_estimated_m, 1), signedFixed(h.hn_error_pct, 2), verdict(h.pass)};
  }
  return QStringLiteral("Hilliness h_p and h_n (eq. 3.8-3.9) from the estimated slope (acceptance: within %1 % of the "
                        "truth)\n")
             .arg(100.0 * kHillinessTolerance) +
         table({QStringLiteral("ride"), QStringLiteral("km"), QStringLiteral("h_p true m"), QStringLiteral("h_p est m"),
                QStringLiteral("error %"), QStringLiteral("h_n true m"), QStringLiteral("h_n est m"),
                QStringLiteral("error %"), QStringLiteral("result")},
               rows);
}

QJsonObject roadJson(const RoadResult& r) {
  QJsonArray labels, matrix;
  for (road::RoadClass c : road::kAllRoadClasses) labels.append(QString(QLatin1Char(road::letter(c))));
  labels.append(QStringLiteral("unknown"));
  for (const auto& row : r.confusion.counts) {
    QJsonArray cells;
    for (int n : row) cells.append(n);
    matrix.append(cells);
  }
  QJsonArray curves, hills;
  for (const CurveRow& c : r.curves.rows) {
    curves.append(QJsonObject{{QStringLiteral("id"), c.id},
                              {QStringLiteral("found"), c.found},
                              {QStringLiteral("radius_m"), number(c.radius_m)},
                              {QStringLiteral("radius_mean_m"), number(c.radius_mean_m)},
                              {QStringLiteral("radius_estimated_m"), number(c.radius_estimated_m)},
                              {QStringLiteral("radius_error_pct"), number(c.radius_error_pct)},
                              {QStringLiteral("angle_deg"), number(c.angle_deg)},
                              {QStringLiteral("angle_estimated_deg"), number(c.angle_estimated_deg)},
                              {QStringLiteral("angle_error_pct"), number(c.angle_error_pct)},
                              {QStringLiteral("curviness_estimated_rad"), number(c.curviness_estimated_rad)},
                              {QStringLiteral("pass"), c.pass}});
  }
  for (const HillinessRow& h : r.hilliness) {
    hills.append(QJsonObject{{QStringLiteral("ride"), QString::fromStdString(h.ride)},
                             {QStringLiteral("distance_km"), number(h.distance_km)},
                             {QStringLiteral("hp_true_m"), number(h.hp_true_m)},
                             {QStringLiteral("hp_estimated_m"), number(h.hp_estimated_m)},
                             {QStringLiteral("hp_error_pct"), number(h.hp_error_pct)},
                             {QStringLiteral("hn_true_m"), number(h.hn_true_m)},
                             {QStringLiteral("hn_estimated_m"), number(h.hn_estimated_m)},
                             {QStringLiteral("hn_error_pct"), number(h.hn_error_pct)},
                             {QStringLiteral("pass"), h.pass}});
  }
  const ClassConfusion& m = r.confusion;
  return QJsonObject{
      {QStringLiteral("passed"), r.passed()},
      {QStringLiteral("acceptance"), QJsonObject{{QStringLiteral("class_share"), kClassShare},
                                                 {QStringLiteral("curve_tolerance"), kCurveTolerance},
                                                 {QStringLiteral("hilliness_tolerance"), kHillinessTolerance}}},
      {QStringLiteral("road_classes"), QJsonObject{{QStringLiteral("labels"), labels},
                                                   {QStringLiteral("matrix"), matrix},
                                                   {QStringLiteral("windows"), m.windows},
                                                   {QStringLiteral("correct"), m.correct},
                                                   {QStringLiteral("share"), m.share()},
                                                   {QStringLiteral("far_off"), m.far_off},
                                                   {QStringLiteral("pass"), m.passed()}}},
      {QStringLiteral("curves"), QJsonObject{{QStringLiteral("ride"), QString::fromStdString(r.curves.ride)},
                                             {QStringLiteral("rows"), curves},
                                             {QStringLiteral("spurious"), r.curves.spurious},
                                             {QStringLiteral("pass"), r.curves.passed()}}},
      {QStringLiteral("hilliness"), hills}};
}

// ---- impacts (chapter 4) ----

QString percent(double share, int decimals = 1) { return fixed(100.0 * share, decimals); }

QString className(impact::ImpactClass c) { return QString::fromUtf8(impact::label(c).data(), static_cast<qsizetype>(impact::label(c).size())); }

QString obstaclesText(const ImpactValidation& v) {
  QList<QStringList> rows;
  for (const ObstacleOutcome& o : v.obstacles) {
    rows << QStringList{QStringLiteral("#%1 %2").arg(o.row.number).arg(QString::fromUtf8(o.row.description)),
                        QString::number(o.crossings),
                        QStringLiteral("%1-%2").arg(fixed(o.v_min_mps, 1), fixed(o.v_max_mps, 1)),
                        QString::number(o.labels[0]), QString::number(o.labels[1]), QString::number(o.labels[2]),
                        QStringLiteral("%1 / %2").arg(o.row.thesis_mild).arg(o.row.thesis_severe)};
  }
  return QStringLiteral("Table 4.2, the obstacles as ridden: crossings, speeds and the simulator's judgement "
                        "(docs/simulator.md; the thesis' rider judged mild / severe)\n") +
         table({QStringLiteral("obstacle"), QStringLiteral("runs"), QStringLiteral("v m/s"), QStringLiteral("none"),
                QStringLiteral("mild"), QStringLiteral("severe"), QStringLiteral("thesis")},
               rows);
}

// Table 4.5's layout: rows the predicted class, columns the actual one. Table 4.5 heads its
// last column TPR and its last row PPV; by the definitions of its text (classifier.h) the
// row shares are the PPV and the column shares the TPR, and they are named so here.
QString confusionText(const impact::CrossValidationResult& cv) {
  const impact::ConfusionMatrix& m = cv.confusion;
  QStringList header{QStringLiteral("predicted \\ actual")};
  for (int c = 0; c < impact::kImpactClassCount; ++c) header << className(static_cast<impact::ImpactClass>(c));
  header << QStringLiteral("PPV %");
  QList<QStringList> rows;
  for (int p = 0; p < impact::kImpactClassCount; ++p) {
    const auto pc = static_cast<impact::ImpactClass>(p);
    QStringList row{className(pc)};
    for (int a = 0; a < impact::kImpactClassCount; ++a) {
      row << QString::number(m.counts[static_cast<std::size_t>(a)][static_cast<std::size_t>(p)]);
    }
    row << percent(m.ppv(pc));
    rows << row;
  }
  QStringList tpr{QStringLiteral("TPR %")};
  for (int a = 0; a < impact::kImpactClassCount; ++a) tpr << percent(m.tpr(static_cast<impact::ImpactClass>(a)));
  tpr << percent(m.accuracy(), 2);
  rows << tpr;
  return QStringLiteral("Table 4.5, the decision tree after %1-fold stratified cross-validation (rows: predicted "
                        "class, columns: actual class, as Table 4.5; TPR = found / actual, PPV = right / "
                        "predicted; the corner is the accuracy; acceptance: at least %2 % with every severe "
                        "event found)\n")
             .arg(cv.folds)
             .arg(100.0 * kImpactAccuracy) +
         table(header, rows);
}

QString classifiersText(const ImpactValidation& v) {
  double fastest = 0.0;
  for (const ClassifierAccuracy& c : v.classifiers) {
    if (c.available && c.predict_ns > 0.0 && (fastest == 0.0 || c.predict_ns < fastest)) fastest = c.predict_ns;
  }
  QList<QStringList> rows;
  int no = 0;
  for (const ClassifierAccuracy& c : v.classifiers) {
    const QString name = QString::fromUtf8(impact::displayName(c.kind).data(),
                                           static_cast<qsizetype>(impact::displayName(c.kind).size()));
    rows << QStringList{QStringLiteral("#%1 %2").arg(++no).arg(name), percent(c.thesis_accuracy, 2),
                        c.available ? percent(c.accuracy, 2) : QStringLiteral("-"),
                        c.available && fastest > 0.0 ? fixed(c.predict_ns / fastest, 1) : QStringLiteral("-"),
                        c.available ? fixed(c.predict_ns, 0) : QString::fromStdString(c.note)};
  }
  return QStringLiteral("Table 4.4, %1-fold accuracy of every classifier on the same set (speed: the mean time of "
                        "one prediction relative to the fastest)\n")
             .arg(kImpactFolds) +
         table({QStringLiteral("classifier"), QStringLiteral("thesis %"), QStringLiteral("accuracy %"),
                QStringLiteral("speed"), QStringLiteral("ns")},
               rows);
}

QString treeText(const ImpactValidation& v) {
  QStringList lines{QStringLiteral("Figure 4.14, the decision tree trained on the whole set (thresholds on the "
                                   "standardised features, the raw value in brackets; Figure 4.14: x2 < 2.21, "
                                   "x1 < 3.11, x1 < 9.32)")};
  if (!v.model.classifier) return lines.join(QLatin1Char('\n'));
  const std::vector<TreeNode> nodes = treeNodes(v.model.classifier->parameters(), v.standardisation);
  // Depth first from the root, as Figure 4.14 reads.
  std::function<void(int)> print = [&](int i) {
    const TreeNode& n = nodes[static_cast<std::size_t>(i)];
    const QString indent(2 * n.depth, QLatin1Char(' '));
    if (n.leaf) {
      lines << indent + className(n.label);
      return;
    }
    const QString var = n.feature == 0 ? QStringLiteral("x1") : QStringLiteral("x2");
    const QString raw = n.feature == 0 ? QStringLiteral("alpha_pp %1 rad/s^2").arg(fixed(n.threshold_raw, 1))
                                       : QStringLiteral("sdot_pp %1 m/s").arg(fixed(n.threshold_raw, 3));
    lines << indent + QStringLiteral("%1 < %2 (%3):").arg(var, fixed(n.threshold, 2), raw);
    print(n.left);
    lines << indent + QStringLiteral("%1 >= %2:").arg(var, fixed(n.threshold, 2));
    print(n.right);
  };
  if (!nodes.empty()) print(0);
  lines << QStringLiteral("standardisation (eq. 4.8): mean alpha_pp %1 rad/s^2, sdot_pp %2 m/s; standard deviation "
                          "%3 rad/s^2, %4 m/s; training set %5 service, %6 mild, %7 severe")
               .arg(fixed(v.standardisation.mean[0], 2), fixed(v.standardisation.mean[1], 4),
                    fixed(v.standardisation.stddev[0], 2), fixed(v.standardisation.stddev[1], 4))
               .arg(v.counts[0])
               .arg(v.counts[1])
               .arg(v.counts[2]);
  return lines.join(QLatin1Char('\n'));
}

QJsonArray classJsonArray(const std::array<double, impact::kImpactClassCount>& values) {
  QJsonArray a;
  for (double x : values) a.append(number(x));
  return a;
}

QJsonObject impactsJson(const ImpactValidation& v) {
  QJsonArray obstacles, classifiers, matrix, nodes;
  for (const ObstacleOutcome& o : v.obstacles) {
    obstacles.append(QJsonObject{{QStringLiteral("number"), o.row.number},
                                 {QStringLiteral("obstacle"), QString::fromUtf8(o.row.description)},
                                 {QStringLiteral("crossings"), o.crossings},
                                 {QStringLiteral("v_min_mps"), number(o.v_min_mps)},
                                 {QStringLiteral("v_max_mps"), number(o.v_max_mps)},
                                 {QStringLiteral("none"), o.labels[0]},
                                 {QStringLiteral("mild"), o.labels[1]},
                                 {QStringLiteral("severe"), o.labels[2]},
                                 {QStringLiteral("thesis_mild"), o.row.thesis_mild},
                                 {QStringLiteral("thesis_severe"), o.row.thesis_severe}});
  }
  for (const ClassifierAccuracy& c : v.classifiers) {
    QJsonObject o{{QStringLiteral("classifier"), QString::fromUtf8(impact::name(c.kind).data(),
                                                                   static_cast<qsizetype>(impact::name(c.kind).size()))},
                  {QStringLiteral("available"), c.available},
                  {QStringLiteral("thesis_accuracy"), number(c.thesis_accuracy)}};
    if (c.available) {
      o.insert(QStringLiteral("accuracy"), number(c.accuracy));
      o.insert(QStringLiteral("predict_ns"), number(c.predict_ns));
    } else {
      o.insert(QStringLiteral("note"), QString::fromStdString(c.note));
    }
    classifiers.append(o);
  }
  const impact::ConfusionMatrix& m = v.tree.confusion;
  for (const auto& row : m.counts) {
    QJsonArray cells;
    for (std::size_t n : row) cells.append(static_cast<qint64>(n));
    matrix.append(cells);
  }
  std::array<double, impact::kImpactClassCount> tpr{}, ppv{};
  for (int c = 0; c < impact::kImpactClassCount; ++c) {
    tpr[static_cast<std::size_t>(c)] = m.tpr(static_cast<impact::ImpactClass>(c));
    ppv[static_cast<std::size_t>(c)] = m.ppv(static_cast<impact::ImpactClass>(c));
  }
  if (v.model.classifier) {
    for (const TreeNode& n : treeNodes(v.model.classifier->parameters(), v.standardisation)) {
      QJsonObject o{{QStringLiteral("depth"), n.depth}};
      if (n.leaf) {
        o.insert(QStringLiteral("class"), className(n.label));
      } else {
        o.insert(QStringLiteral("feature"), n.feature == 0 ? QStringLiteral("x1") : QStringLiteral("x2"));
        o.insert(QStringLiteral("threshold"), number(n.threshold));
        o.insert(QStringLiteral("threshold_raw"), number(n.threshold_raw));
        o.insert(QStringLiteral("left"), n.left);
        o.insert(QStringLiteral("right"), n.right);
      }
      nodes.append(o);
    }
  }
  QJsonArray labels;
  for (std::string_view l : impact::kImpactClassLabels) labels.append(QString::fromUtf8(l.data(), static_cast<qsizetype>(l.size())));
  return QJsonObject{
      {QStringLiteral("passed"), v.passed()},
      {QStringLiteral("acceptance"), QJsonObject{{QStringLiteral("tree_accuracy"), kImpactAccuracy},
                                                 {QStringLiteral("severe_tpr"), 1.0},
                                                 {QStringLiteral("folds"), kImpactFolds}}},
      {QStringLiteral("obstacles"), obstacles},
      {QStringLiteral("training_set"),
       QJsonObject{{QStringLiteral("service"), static_cast<qint64>(v.counts[0])},
                   {QStringLiteral("mild"), static_cast<qint64>(v.counts[1])},
                   {QStringLiteral("severe"), static_cast<qint64>(v.counts[2])},
                   {QStringLiteral("mean"), QJsonArray{v.standardisation.mean[0], v.standardisation.mean[1]}},
                   {QStringLiteral("stddev"), QJsonArray{v.standardisation.stddev[0], v.standardisation.stddev[1]}}}},
      {QStringLiteral("tree"), QJsonObject{{QStringLiteral("labels"), labels},
                                           {QStringLiteral("matrix_actual_by_predicted"), matrix},
                                           {QStringLiteral("accuracy"), number(m.accuracy())},
                                           {QStringLiteral("tpr"), classJsonArray(tpr)},
                                           {QStringLiteral("ppv"), classJsonArray(ppv)},
                                           {QStringLiteral("nodes"), nodes}}},
      {QStringLiteral("classifiers"), classifiers},
      {QStringLiteral("rides"), v.rides},
      {QStringLiteral("simulated_s"), v.simulated_s}};
}

}  // namespace

int validateCommand(const Context& ctx) {
  const Arguments& a = ctx.args;
  if (a.positionals.size() > 1) return ctx.fail(kExitUsage, QStringLiteral("validate: give at most one of loads, road, impacts, all"));
  const QString what = a.positionals.value(0, QStringLiteral("all"));
  if (what != QLatin1String("loads") && what != QLatin1String("road") && what != QLatin1String("impacts") &&
      what != QLatin1String("all")) {
    return ctx.fail(kExitUsage, QStringLiteral("validate: unknown validation '%1' (loads, road, impacts or all)").arg(what));
  }
  if (!a.options.contains(QStringLiteral("--out"))) return ctx.fail(kExitUsage, QStringLiteral("validate: --out DIR is required"));
  const bool all = what == QLatin1String("all");
  const bool run_loads = all || what == QLatin1String("loads");
  const bool run_road = all || what == QLatin1String("road");
  const bool run_impacts = all || what == QLatin1String("impacts");
  const QStringList skipped;

  VehicleFile vehicle;
  std::vector<LoadsScenario> scenarios;
  std::vector<sim::Scenario> curvy, hilly;
  try {
    vehicle = loadVehicleFile(kVehicle);
    if (run_loads) scenarios = loadLoadsValidationScenarios();
    if (run_road) {
      curvy = loadValidationScenarios("curves");
      hilly = loadValidationScenarios("elevation");
    }
  } catch (const ImportError& e) {
    return ctx.fail(kExitBadInput, QString::fromStdString(e.what()));
  }

  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  QElapsedTimer clock;
  clock.start();
  LoadsValidation result;
  RoadResult road;
  ImpactValidation impacts;
  try {
    const auto progress = ctx.progress(QStringLiteral("validating"));
    // Shares of the progress: loads and road about equal, impacts a tenth of them.
    const double w_loads = run_loads ? 1.0 : 0.0, w_road = run_road ? 1.0 : 0.0, w_impacts = run_impacts ? 0.2 : 0.0;
    const double total = w_loads + w_road + w_impacts;
    auto part = [&progress, total](double from, double weight) {
      return [&progress, from, weight, total](double f) { return progress((from + weight * f) / total); };
    };
    if (run_loads) {
      result = validateLoads(scenarios, vehicle.vehicle, vehicle.tuning, addGpsChannels, threads, part(0.0, w_loads));
    }
    if (run_road) {
      if (ctx.interrupted.load()) throw sim::SimulationCanceled();
      road = validateRoad(vehicle, curvy.front(), hilly, part(w_loads, w_road));
      if (ctx.interrupted.load()) throw sim::SimulationCanceled();
    }
    if (run_impacts) {
      if (ctx.interrupted.load()) throw sim::SimulationCanceled();
      const ImpactSet set = simulateImpactSet(impactScenarios(), vehicle.vehicle, {}, threads,
                                              part(w_loads + w_road, 0.7 * w_impacts));
      impacts = validateImpacts(set, {}, part(w_loads + w_road + 0.7 * w_impacts, 0.3 * w_impacts));
      if (ctx.interrupted.load()) throw sim::SimulationCanceled();
    }
  } catch (const impact::CrossValidationCanceled&) {
    return ctx.fail(kExitFailure, QStringLiteral("interrupted; nothing written"));
  } catch (const sim::SimulationCanceled&) {
    return ctx.fail(kExitFailure, QStringLiteral("interrupted; nothing written"));
  } catch (const sim::ScenarioError& e) {
    return ctx.fail(kExitBadInput, QStringLiteral("validation ride: key '%1': %2")
                                       .arg(QString::fromStdString(e.fault().key), QString::fromStdString(e.fault().problem)));
  }
  const double seconds = static_cast<double>(clock.elapsed()) / 1000.0;
  const bool passed = (!run_loads || result.passed()) && (!run_road || road.passed()) &&
                      (!run_impacts || impacts.passed());
  const int rides = static_cast<int>(scenarios.size()) + (run_road ? road.rides : 0) + (run_impacts ? impacts.rides : 0);
  const double simulated_s = result.simulated_s + road.simulated_s + (run_impacts ? impacts.simulated_s : 0.0);

  QJsonObject validations;
  if (run_loads) validations.insert(QStringLiteral("loads"), loadsJson(result));
  if (run_road) validations.insert(QStringLiteral("road"), roadJson(road));
  if (run_impacts) validations.insert(QStringLiteral("impacts"), impactsJson(impacts));
  QJsonObject document{
      {QStringLiteral("schema"), QStringLiteral("ridescope.validation/1")},
      {QStringLiteral("software"), QJsonObject{{QStringLiteral("version"), softwareVersion()},
                                               {QStringLiteral("vehicle"), QString::fromStdString(vehicle.vehicle.name)},
                                               {QStringLiteral("tuning"), tuningToJson(vehicle.tuning)}}},
      {QStringLiteral("validations"), validations},
      {QStringLiteral("skipped"), QJsonArray::fromStringList(skipped)},
      {QStringLiteral("passed"), passed},
      {QStringLiteral("rides"), rides},
      {QStringLiteral("simulated_s"), simulated_s},
      {QStringLiteral("run_time_s"), seconds},
  };
  const QString out_dir = a.value(QStringLiteral("--out"));
  if (!QDir().mkpath(out_dir)) return ctx.fail(kExitFailure, QStringLiteral("%1: cannot create the folder").arg(out_dir));
  const QString path = QDir(out_dir).filePath(QStringLiteral("validation.json"));
  const QString model_path = QDir(out_dir).filePath(QStringLiteral("impact_model.json"));
  try {
    writeFileAtomically(path, QJsonDocument(document).toJson(QJsonDocument::Indented));
    if (run_impacts) {
      saveImpactModelFile(QFile::encodeName(model_path).toStdString(), impacts.model,
                          validationTrainingSummary(impacts));
    }
  } catch (const WriteError& e) {
    return ctx.fail(kExitFailure, QString::fromStdString(e.what()));
  }

  QStringList text;
  if (run_loads) text << plateauText(result) << elevationText(result) << massText(result) << damageText(result);
  if (run_road) text << confusionText(road) << curvesText(road) << hillinessText(road);
  if (run_impacts) {
    text << obstaclesText(impacts) << confusionText(impacts.tree) << classifiersText(impacts) << treeText(impacts)
         << QStringLiteral("impacts: %1").arg(verdict(impacts.passed()));
  }
  QString summary = QStringLiteral("%1 simulated rides (%2 min of riding) with the vehicle '%3', %4 threads: %5 s. %6")
                        .arg(rides)
                        .arg(fixed(simulated_s / 60.0, 1), QString::fromStdString(vehicle.vehicle.name))
                        .arg(threads)
                        .arg(fixed(seconds, 1),
                             passed ? QStringLiteral("Every acceptance is met.")
                                    : QStringLiteral("Some acceptance is not met (FAIL above)."));
  text << summary << QStringLiteral("wrote %1").arg(path);
  if (run_impacts) text << QStringLiteral("wrote %1").arg(model_path);
  QJsonObject printed = document;
  printed.insert(QStringLiteral("output"), path);
  if (run_impacts) printed.insert(QStringLiteral("model"), model_path);
  ctx.result(printed, text.join(QStringLiteral("\n\n")));
  return passed ? kExitOk : kExitFailure;
}

}  // namespace ridescope::cli
