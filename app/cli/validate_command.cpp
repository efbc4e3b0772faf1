// `ridescope validate` (cli.md): the thesis' validations rerun on the shipped simulated
// rides (resources/validation), with the product's analysis path, printed as tables and
// written to DIR/validation.json.
//
// Exit status: 0 when every acceptance is met; 1 when one is not (the tables and the file
// are written all the same: they are the result); 2 for a usage error and for `road` and
// `impacts`, which this version does not have; 3 when a shipped ride or the vehicle cannot
// be read. `all` runs what this version has and names what it skipped.

#include "app/app_info.h"
#include "app/cli/command.h"
#include "importers/atomic_file.h"
#include "importers/simulation_files.h"
#include "importers/tuning_file.h"
#include "importers/validation_scenarios.h"
#include "importers/vehicle_file.h"
#include "ridescope/engine/sim/simulation.h"
#include "ridescope/engine/validation/loads_validation.h"

#include <QDir>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <cmath>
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

}  // namespace

int validateCommand(const Context& ctx) {
  const Arguments& a = ctx.args;
  if (a.positionals.size() > 1) return ctx.fail(kExitUsage, QStringLiteral("validate: give at most one of loads, road, impacts, all"));
  const QString what = a.positionals.value(0, QStringLiteral("all"));
  if (what == QLatin1String("road") || what == QLatin1String("impacts")) {
    return ctx.fail(kExitUsage, QStringLiteral("validate: '%1' is not available in this version").arg(what));
  }
  if (what != QLatin1String("loads") && what != QLatin1String("all")) {
    return ctx.fail(kExitUsage, QStringLiteral("validate: unknown validation '%1' (loads, road, impacts or all)").arg(what));
  }
  if (!a.options.contains(QStringLiteral("--out"))) return ctx.fail(kExitUsage, QStringLiteral("validate: --out DIR is required"));
  const QStringList skipped = what == QLatin1String("all") ? QStringList{QStringLiteral("road"), QStringLiteral("impacts")}
                                                           : QStringList{};

  VehicleFile vehicle;
  std::vector<LoadsScenario> scenarios;
  try {
    vehicle = loadVehicleFile(kVehicle);
    scenarios = loadLoadsValidationScenarios();
  } catch (const ImportError& e) {
    return ctx.fail(kExitBadInput, QString::fromStdString(e.what()));
  }

  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  QElapsedTimer clock;
  clock.start();
  LoadsValidation result;
  try {
    result = validateLoads(scenarios, vehicle.vehicle, vehicle.tuning, addGpsChannels, threads,
                           ctx.progress(QStringLiteral("validating")));
  } catch (const sim::SimulationCanceled&) {
    return ctx.fail(kExitFailure, QStringLiteral("interrupted; nothing written"));
  } catch (const sim::ScenarioError& e) {
    return ctx.fail(kExitBadInput, QStringLiteral("validation ride: key '%1': %2")
                                       .arg(QString::fromStdString(e.fault().key), QString::fromStdString(e.fault().problem)));
  }
  const double seconds = static_cast<double>(clock.elapsed()) / 1000.0;

  QJsonObject document{
      {QStringLiteral("schema"), QStringLiteral("ridescope.validation/1")},
      {QStringLiteral("software"), QJsonObject{{QStringLiteral("version"), softwareVersion()},
                                               {QStringLiteral("vehicle"), QString::fromStdString(vehicle.vehicle.name)},
                                               {QStringLiteral("tuning"), tuningToJson(vehicle.tuning)}}},
      {QStringLiteral("validations"), QJsonObject{{QStringLiteral("loads"), loadsJson(result)}}},
      {QStringLiteral("skipped"), QJsonArray::fromStringList(skipped)},
      {QStringLiteral("passed"), result.passed()},
      {QStringLiteral("rides"), static_cast<int>(scenarios.size())},
      {QStringLiteral("simulated_s"), result.simulated_s},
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

  QStringList text{plateauText(result), elevationText(result), massText(result), damageText(result)};
  QString summary = QStringLiteral("%1 simulated rides (%2 min of riding) with the vehicle '%3', %4 threads: %5 s. %6")
                        .arg(scenarios.size())
                        .arg(fixed(result.simulated_s / 60.0, 1), QString::fromStdString(vehicle.vehicle.name))
                        .arg(threads)
                        .arg(fixed(seconds, 1),
                             result.passed() ? QStringLiteral("Every acceptance is met.")
                                             : QStringLiteral("Some acceptance is not met (FAIL above)."));
  if (!skipped.isEmpty()) summary += QStringLiteral("\nskipped, not in this version: %1").arg(skipped.join(QStringLiteral(", ")));
  text << summary << QStringLiteral("wrote %1").arg(path);
  QJsonObject printed = document;
  printed.insert(QStringLiteral("output"), path);
  ctx.result(printed, text.join(QStringLiteral("\n\n")));
  return result.passed() ? kExitOk : kExitFailure;
}

}  // namespace ridescope::cli
