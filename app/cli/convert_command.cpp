// `ridescope convert` (cli.md): any readable ride or time-history file written as CSV,
// MATLAB or RPC III, the chosen channels over the chosen range.
//
// The output's suffix chooses its format: .csv (the CSV table writer of series.csv and
// ride.csv: `t`, then one column per channel, a unit in brackets; a gap is an empty cell),
// .mat (mat_writer.h) or .rsp/.drv/.tim/.rpc (RPC III, rpc3_file.h). Channels on different
// clocks are carried onto one even base (channel_table.h), and so is an uneven clock for
// RPC III, which has one DELTA_T; RPC III has no gaps, so a channel with one is refused.

#include "app/cli/command.h"
#include "app/cli/table_options.h"
#include "importers/atomic_file.h"
#include "importers/channel_table.h"
#include "importers/csv_table_writer.h"
#include "importers/mat_writer.h"
#include "importers/ride_loader.h"
#include "importers/rpc3_file.h"

#include <QFileInfo>
#include <QJsonArray>

namespace ridescope::cli {
namespace {

enum class Output { Csv, Mat, Rpc3 };

std::optional<Output> outputOf(const QString& path) {
  const QString suffix = QFileInfo(path).suffix().toLower();
  if (suffix == QLatin1String("csv")) return Output::Csv;
  if (suffix == QLatin1String("mat")) return Output::Mat;
  if (isRpc3Suffix(suffix)) return Output::Rpc3;
  return std::nullopt;
}

void writeCsv(const QString& path, const ChannelTable& table) {
  std::vector<CsvColumn> columns;
  for (const TableColumn& c : table.columns) {
    // A unit in brackets, as the CSV importer reads it back (channels.md).
    columns.push_back({c.unit.empty() ? c.name : c.name + "[" + c.unit + "]", c.values,
                       c.categories.empty() ? nullptr : &c.categories});
  }
  writeFileAtomically(path, [&](QIODevice& out) { writeCsvTable(out, table.t_s, columns); });
}

}  // namespace

int convertCommand(const Context& ctx) {
  const Arguments& a = ctx.args;
  const auto usage = [&ctx](const QString& what) { return ctx.fail(kExitUsage, QStringLiteral("convert: ") + what); };
  if (a.positionals.size() != 1) return usage(QStringLiteral("give exactly one FILE"));
  if (!a.options.contains(QStringLiteral("--out"))) return usage(QStringLiteral("--out FILE.csv|.mat|.rsp is required"));
  const QString out = a.value(QStringLiteral("--out"));
  const std::optional<Output> output = outputOf(out);
  if (!output) {
    return usage(QStringLiteral("--out names the format by its suffix: .csv, .mat or .rsp (.drv, .tim, .rpc), not '%1'")
                     .arg(out));
  }
  TableSelection selection;
  Rpc3WriteOptions rpc;
  QString error;
  if (!parseTableOptions(a, selection, error) || !parseRpc3DataType(a, rpc, error)) return usage(error);
  if (*output != Output::Rpc3 && a.options.contains(QStringLiteral("--data-type"))) {
    return usage(QStringLiteral("--data-type is for RPC III outputs (.rsp, .drv, .tim, .rpc)"));
  }
  selection.uniform = *output == Output::Rpc3;

  const QString path = a.positionals.first();
  int status = kExitOk;
  const std::optional<LoadedRide> loaded = loadRideForCommand(ctx, path, status);
  if (!loaded) return status;

  ChannelTable table;
  try {
    table = channelTable(loaded->ride, selection);
  } catch (const TableSelectionError& e) {
    return ctx.fail(kExitBadInput, QStringLiteral("%1: %2").arg(path, QString::fromStdString(e.what())));
  }
  if (table.resampled_rate_hz > 0.0) {
    ctx.streams.err << "ridescope: note: the channels were carried onto one even time base of "
                    << QString::number(table.resampled_rate_hz, 'g', 6).toStdString() << " Hz\n";
  }
  QString format;
  QJsonArray names;
  try {
    switch (*output) {
      case Output::Csv:
        format = QStringLiteral("csv");
        writeCsv(out, table);
        for (const TableColumn& c : table.columns) names.append(QString::fromStdString(c.name));
        break;
      case Output::Mat:
        format = QStringLiteral("mat");
        writeMatFile(out, table);
        for (const std::string& n : matVariableNames(table)) names.append(QString::fromStdString(n));
        break;
      case Output::Rpc3:
        format = QStringLiteral("rpc3");
        rpc.start_time_utc = loaded->ride.metadata.start_time_utc;  // the file's t = 0 is the table's first row
        writeRpc3File(out, table, rpc);
        for (const TableColumn& c : table.columns) names.append(QString::fromStdString(c.name));
        break;
    }
  } catch (const Rpc3TableError& e) {
    return ctx.fail(kExitBadInput, QStringLiteral("%1: %2").arg(path, QString::fromStdString(e.what())));
  } catch (const WriteError& e) {
    return ctx.fail(kExitFailure, QString::fromStdString(e.what()));
  }

  const QJsonObject doc{{QStringLiteral("input"), path},
                        {QStringLiteral("output"), out},
                        {QStringLiteral("format"), format},
                        {QStringLiteral("channels"), names},
                        {QStringLiteral("samples"), static_cast<qint64>(table.t_s.size())},
                        {QStringLiteral("t0"), table.t_s.front()},
                        {QStringLiteral("t1"), table.t_s.back()},
                        {QStringLiteral("resampled_hz"),
                         table.resampled_rate_hz > 0.0 ? QJsonValue(table.resampled_rate_hz) : QJsonValue()}};
  ctx.result(doc, QStringLiteral("wrote %1: %2 channels, %3 samples from t = %4 to %5 s")
                      .arg(out)
                      .arg(table.columns.size())
                      .arg(table.t_s.size())
                      .arg(table.t_s.front(), 0, 'g', 10)
                      .arg(table.t_s.back(), 0, 'g', 10));
  return kExitOk;
}

}  // namespace ridescope::cli
