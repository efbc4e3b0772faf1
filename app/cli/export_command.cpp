// `ridescope export RIDE --rpc FILE.rsp` (cli.md): the estimated wheel forces of a ride as
// an MTS RPC III drive file for a durability test rig.
//
// The ride is analysed as `analyze` analyses it (analyzeRide of engine/analysis.h with the
// vehicle file's parameters and tuning), and the wheel-force estimates of section 2.3.4 on
// the 100 Hz analysis time base are written, in this order: FX_ft, FY_ft, FZ_ft, FX_rr,
// FY_rr, FZ_rr (N; profile.md names them), TIME_TYPE DRIVE. The estimates have no value
// before the estimators have data (the first samples) and after the last; those rows are
// left out, and t = 0 of the file is the first row kept. A gap inside the ride cannot be
// played out on a rig: it is refused (exit 3) with its time.

#include "app/cli/command.h"
#include "app/cli/table_options.h"
#include "importers/atomic_file.h"
#include "importers/vehicle_file.h"
#include "ridescope/engine/analysis.h"

#include <QFileInfo>
#include <QJsonArray>

#include <array>
#include <cmath>

namespace ridescope::cli {
namespace {

constexpr std::array<const char*, 6> kForces{"FX_ft", "FY_ft", "FZ_ft", "FX_rr", "FY_rr", "FZ_rr"};

}  // namespace

int exportCommand(const Context& ctx) {
  const Arguments& a = ctx.args;
  const auto usage = [&ctx](const QString& what) { return ctx.fail(kExitUsage, QStringLiteral("export: ") + what); };
  if (a.positionals.size() != 1) return usage(QStringLiteral("give exactly one RIDE"));
  if (!a.options.contains(QStringLiteral("--rpc"))) return usage(QStringLiteral("--rpc FILE.rsp is required"));
  const QString out = a.value(QStringLiteral("--rpc"));
  if (!isRpc3Suffix(QFileInfo(out).suffix().toLower())) {
    return usage(QStringLiteral("--rpc names an RPC III file: .rsp, .drv, .tim or .rpc, not '%1'").arg(out));
  }
  Rpc3WriteOptions rpc;
  rpc.time_type = "DRIVE";
  rpc.operation = "ridescope export";
  QString error;
  if (!parseRpc3DataType(a, rpc, error)) return usage(error);

  const QString path = a.positionals.first();
  int status = kExitOk;
  const std::optional<LoadedRide> loaded = loadRideForCommand(ctx, path, status);
  if (!loaded) return status;
  AnalysisOptions options;
  try {
    VehicleFile vehicle = loadVehicleFile(a.value(QStringLiteral("--vehicle"), QStringLiteral("reference")).toStdString());
    options.vehicle = std::move(vehicle.vehicle);
    options.loads = vehicle.tuning;
  } catch (const ImportError& e) {
    return ctx.fail(kExitBadInput, QString::fromStdString(e.what()));
  }
  AnalysisResult result;
  try {
    result = analyzeRide(loaded->ride, options, ctx.progress(QStringLiteral("analysing")));
  } catch (const AnalysisCanceled&) {
    return ctx.fail(kExitFailure, QStringLiteral("interrupted; nothing written"));
  } catch (const MissingChannels& e) {
    return ctx.fail(kExitBadInput, QStringLiteral("%1: %2").arg(path, QString::fromStdString(e.what())));
  }

  std::array<const EstimatedSeries*, kForces.size()> forces{};
  for (std::size_t c = 0; c < kForces.size(); ++c) {
    forces[c] = result.estimate(kForces[c]);
    if (!forces[c]) {
      QString why;
      for (const std::string& note : result.notes) {
        if (note.find("wheel forces") != std::string::npos) why = QString::fromStdString(note);
      }
      return ctx.fail(kExitBadInput, QStringLiteral("%1: %2").arg(path, why.isEmpty() ? QStringLiteral("wheel forces not estimated") : why));
    }
  }
  // The rows where every force has a value, from the first to the last such row.
  const std::vector<double>& t = result.series.t_s;
  const auto complete = [&forces](std::size_t k) {
    for (const EstimatedSeries* f : forces) {
      if (!std::isfinite(f->values[k])) return false;
    }
    return true;
  };
  std::size_t first = 0, last = t.size();
  while (first < last && !complete(first)) ++first;
  while (last > first && !complete(last - 1)) --last;
  if (last - first < 2) return ctx.fail(kExitBadInput, QStringLiteral("%1: no wheel forces were estimated").arg(path));
  for (std::size_t k = first; k < last; ++k) {
    if (!complete(k)) {
      std::size_t end = k;
      while (end < last && !complete(end)) ++end;
      return ctx.fail(kExitBadInput,
                      QStringLiteral("%1: the wheel forces have a gap from t = %2 s to %3 s (%4 samples); a drive file "
                                     "cannot hold one (a gap in the ride's channels: convert the parts before and after)")
                          .arg(path)
                          .arg(t[k], 0, 'g', 10)
                          .arg(t[end], 0, 'g', 10)
                          .arg(end - k));
    }
  }
  // The ride's times: the writer puts the ride's start + t[first] in the file, whose t = 0 is t[first].
  ChannelTable table;
  for (std::size_t k = first; k < last; ++k) table.t_s.push_back(t[k]);
  rpc.start_time_utc = loaded->ride.metadata.start_time_utc;
  for (const EstimatedSeries* f : forces) {
    table.columns.push_back({f->name, f->unit, std::vector<double>(f->values.begin() + static_cast<std::ptrdiff_t>(first),
                                                                    f->values.begin() + static_cast<std::ptrdiff_t>(last)),
                             {}});
  }
  try {
    writeRpc3File(out, table, rpc);
  } catch (const Rpc3TableError& e) {
    return ctx.fail(kExitBadInput, QStringLiteral("%1: %2").arg(path, QString::fromStdString(e.what())));
  } catch (const WriteError& e) {
    return ctx.fail(kExitFailure, QString::fromStdString(e.what()));
  }

  QJsonArray channels;
  for (const char* name : kForces) channels.append(QLatin1String(name));
  const double duration = table.t_s.back() - table.t_s.front();
  const QJsonObject doc{{QStringLiteral("ride"), path},
                        {QStringLiteral("output"), out},
                        {QStringLiteral("channels"), channels},
                        {QStringLiteral("samples"), static_cast<qint64>(table.t_s.size())},
                        {QStringLiteral("delta_t"), 1.0 / result.series.rate_hz},
                        {QStringLiteral("ride_t0"), t[first]},
                        {QStringLiteral("duration"), duration},
                        {QStringLiteral("data_type"), rpc.data_type == Rpc3DataType::ShortInteger
                                                          ? QStringLiteral("SHORT_INTEGER")
                                                          : QStringLiteral("FLOATING_POINT")}};
  ctx.result(doc, QStringLiteral("wrote %1: FX, FY, FZ front and rear, %2 samples at %3 Hz (%4 s; t = 0 is t = %5 s "
                                 "of the ride)")
                      .arg(out)
                      .arg(table.t_s.size())
                      .arg(result.series.rate_hz, 0, 'g', 6)
                      .arg(duration, 0, 'g', 6)
                      .arg(t[first], 0, 'g', 10));
  return kExitOk;
}

}  // namespace ridescope::cli
