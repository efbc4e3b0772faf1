// `ridescope validate` (cli.md): the thesis' validations rerun on the shipped simulated
// rides (resources/validation), with the product's analysis path, printed as tables and
// written to DIR/validation.json.
//
// loads: Figures 2.9-2.11 and Table 2.2 (validation/loads_validation.h). road: Table 3.5 on
// the linear model's A-H track, the Table 3.4 curves and the mountain ride's hilliness
// (validation/road_validation.h).
//
// Exit status: 0 when every acceptance is met; 1 when one is not (the tables and the file
// are written all the same: they are the result); 2 for a usage error and for `impacts`,
// which this version does not have; 3 when a shipped ride or the vehicle cannot be read.
// `all` runs what this version has (loads and road) and names what it skipped.

#include "app/app_info.h"
#include "app/cli/command.h"
#include "importers/atomic_file.h"
#include "importers/simulation_files.h"
#include "importers/tuning_file.h"
#include "importers/validation_scenarios.h"
#include "importers/vehicle_file.h"
#include "ridescope/engine/sim/simulation.h"
#include "ridescope/engine/validation/loads_validation.h"
#include "ridescope/engine/validation/road_validation.h"

#include <QDir>
#include <QElapsedTimer>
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

}  // namespace

int validateCommand(const Context& ctx) {
  const Arguments& a = ctx.args;
  if (a.positionals.size() > 1) return ctx.fail(kExitUsage, QStringLiteral("validate: give at most one of loads, road, impacts, all"));
  const QString what = a.positionals.value(0, QStringLiteral("all"));
  if (what == QLatin1String("impacts")) {
    return ctx.fail(kExitUsage, QStringLiteral("validate: '%1' is not available in this version").arg(what));
  }
  if (what != QLatin1String("loads") && what != QLatin1String("road") && what != QLatin1String("all")) {
    return ctx.fail(kExitUsage, QStringLiteral("validate: unknown validation '%1' (loads, road, impacts or all)").arg(what));
  }
  if (!a.options.contains(QStringLiteral("--out"))) return ctx.fail(kExitUsage, QStringLiteral("validate: --out DIR is required"));
  const bool run_loads = what != QLatin1String("road");
  const bool run_road = what != QLatin1String("loads");
  const QStringList skipped = what == QLatin1String("all") ? QStringList{QStringLiteral("impacts")} : QStringList{};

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
  try {
    const auto progress = ctx.progress(QStringLiteral("validating"));
    const double loads_share = run_loads && run_road ? 0.5 : 1.0;
    if (run_loads) {
      result = validateLoads(scenarios, vehicle.vehicle, vehicle.tuning, addGpsChannels, threads,
                             [&progress, loads_share](double f) { return progress(loads_share * f); });
    }
    if (run_road) {
      if (ctx.interrupted.load()) throw sim::SimulationCanceled();
      const double from = run_loads ? loads_share : 0.0;
      road = validateRoad(vehicle, curvy.front(), hilly,
                          [&progress, from](double f) { return progress(from + (1.0 - from) * f); });
      if (ctx.interrupted.load()) throw sim::SimulationCanceled();
    }
  } catch (const sim::SimulationCanceled&) {
    return ctx.fail(kExitFailure, QStringLiteral("interrupted; nothing written"));
  } catch (const sim::ScenarioError& e) {
    return ctx.fail(kExitBadInput, QStringLiteral("validation ride: key '%1': %2")
                                       .arg(QString::fromStdString(e.fault().key), QString::fromStdString(e.fault().problem)));
  }
  const double seconds = static_cast<double>(clock.elapsed()) / 1000.0;
  const bool passed = (!run_loads || result.passed()) && (!run_road || road.passed());
  const int rides = static_cast<int>(scenarios.size()) + (run_road ? road.rides : 0);
  const double simulated_s = result.simulated_s + road.simulated_s;

  QJsonObject validations;
  if (run_loads) validations.insert(QStringLiteral("loads"), loadsJson(result));
  if (run_road) validations.insert(QStringLiteral("road"), roadJson(road));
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
  try {
    writeFileAtomically(path, QJsonDocument(document).toJson(QJsonDocument::Indented));
  } catch (const WriteError& e) {
    return ctx.fail(kExitFailure, QString::fromStdString(e.what()));
  }

  QStringList text;
  if (run_loads) text << plateauText(result) << elevationText(result) << massText(result) << damageText(result);
  if (run_road) text << confusionText(road) << curvesText(road) << hillinessText(road);
  QString summary = QStringLiteral("%1 simulated rides (%2 min of riding) with the vehicle '%3', %4 threads: %5 s. %6")
                        .arg(rides)
                        .arg(fixed(simulated_s / 60.0, 1), QString::fromStdString(vehicle.vehicle.name))
                        .arg(threads)
                        .arg(fixed(seconds, 1),
                             passed ? QStringLiteral("Every acceptance is met.")
                                    : QStringLiteral("Some acceptance is not met (FAIL above)."));
  if (!skipped.isEmpty()) summary += QStringLiteral("\nskipped, not in this version: %1").arg(skipped.join(QStringLiteral(", ")));
  text << summary << QStringLiteral("wrote %1").arg(path);
  QJsonObject printed = document;
  printed.insert(QStringLiteral("output"), path);
  ctx.result(printed, text.join(QStringLiteral("\n\n")));
  return passed ? kExitOk : kExitFailure;
}

}  // namespace ridescope::cli
