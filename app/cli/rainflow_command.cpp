// `ridescope rainflow` (cli.md): four-point rainflow counting of one column of a CSV file
// (thesis section 2.3.5), its cycles, its residue and its from-to matrix.
//
// A ride log (a header with `t` and `v`) is read by the ride importer, so the column is
// the channel the analysis sees, in SI units. The ride importer refuses anything without
// `t` and `v`, so a single series with a header row is read here by a small column reader:
// the named column in file order, `,` or `;` separated (with `;` a decimal comma), an empty
// cell or `nan` a gap, anything else that is not a number refused with FILE:LINE.

#include "app/cli/command.h"
#include "importers/import_error.h"
#include "importers/ride_loader.h"
#include "ridescope/engine/loads/damage.h"
#include "ridescope/engine/loads/rainflow.h"

#include <QFileInfo>
#include <QJsonArray>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace ridescope::cli {
namespace {

constexpr std::size_t kMaxBins = 1000;

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::string_view unquote(std::string_view s) {
  s = trim(s);
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
  return trim(s);
}

std::vector<std::string_view> split(std::string_view line, char separator) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = std::min(line.find(separator, start), line.size());
    out.push_back(line.substr(start, end - start));
    if (end == line.size()) return out;
    start = end + 1;
  }
}

// The channel name of a header cell: `v[km/h]` is `v`.
std::string_view channelName(std::string_view cell) {
  cell = unquote(cell);
  return trim(cell.substr(0, cell.find('[')));
}

struct CsvText {
  std::string text;
  std::vector<std::string_view> lines;  // without line ends; trailing empty lines dropped
  char separator = ',';
  std::vector<std::string_view> header;
};

CsvText readCsv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ImportError(path, "cannot open the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  CsvText csv{ss.str(), {}, ',', {}};
  std::string_view all = csv.text;
  if (all.starts_with("\xEF\xBB\xBF")) all.remove_prefix(3);
  while (!all.empty()) {
    const std::size_t end = std::min(all.find('\n'), all.size());
    std::string_view line = all.substr(0, end);
    if (line.ends_with('\r')) line.remove_suffix(1);
    csv.lines.push_back(line);
    all.remove_prefix(std::min(end + 1, all.size()));
  }
  while (!csv.lines.empty() && trim(csv.lines.back()).empty()) csv.lines.pop_back();
  if (csv.lines.empty()) throw ImportError(path, 1, "empty file: a header row is needed");
  const std::string_view head = csv.lines.front();
  if (head.find('\0') != std::string_view::npos) throw ImportError(path, 1, "binary data, not a CSV text file");
  csv.separator = std::count(head.begin(), head.end(), ';') > std::count(head.begin(), head.end(), ',') ? ';' : ',';
  for (std::string_view cell : split(head, csv.separator)) csv.header.push_back(channelName(cell));
  return csv;
}

bool isRideLog(const CsvText& csv) {
  const auto has = [&csv](std::string_view n) { return std::find(csv.header.begin(), csv.header.end(), n) != csv.header.end(); };
  return has("t") && has("v");
}

std::string columnList(const std::vector<std::string_view>& names) {
  std::string out;
  for (std::string_view n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

ImportError missingColumn(const std::string& path, const std::string& name, const std::vector<std::string_view>& header) {
  return ImportError(path, 1, "no column '" + name + "' (the columns are " + columnList(header) + ")");
}

// The named column of a single-series CSV, in file order, gaps left out.
std::vector<double> readColumn(const std::string& path, const CsvText& csv, const std::string& name) {
  const auto it = std::find(csv.header.begin(), csv.header.end(), std::string_view(name));
  if (it == csv.header.end()) throw missingColumn(path, name, csv.header);
  const auto column = static_cast<std::size_t>(it - csv.header.begin());
  std::vector<double> values;
  std::string cell_text;
  for (std::size_t k = 1; k < csv.lines.size(); ++k) {
    const std::size_t line = k + 1;
    const std::vector<std::string_view> cells = split(csv.lines[k], csv.separator);
    if (cells.size() != csv.header.size()) {
      throw ImportError(path, line, std::to_string(cells.size()) + " fields where the header has " +
                                        std::to_string(csv.header.size()));
    }
    const std::string_view cell = unquote(cells[column]);
    if (cell.empty() || cell == "nan" || cell == "NaN" || cell == "NAN") continue;
    cell_text.assign(cell);
    if (csv.separator == ';') std::replace(cell_text.begin(), cell_text.end(), ',', '.');
    const char* first = cell_text.data();
    const char* last = first + cell_text.size();
    if (*first == '+') ++first;
    double value = 0.0;
    const auto [end, error] = std::from_chars(first, last, value);
    if (error != std::errc() || end != last || !std::isfinite(value)) {
      throw ImportError(path, line, "column '" + name + "': '" + std::string(cell) + "' is not a number");
    }
    values.push_back(value);
  }
  return values;
}

std::vector<double> loadColumn(const std::string& path, const std::string& name) {
  const CsvText csv = readCsv(path);
  if (!isRideLog(csv)) return readColumn(path, csv, name);
  const LoadedRide loaded = loadRideFile(path);
  const Channel* channel = loaded.ride.find(name);
  if (!channel) throw missingColumn(path, name, csv.header);
  std::vector<double> values;
  for (double v : channel->values()) {
    if (std::isfinite(v)) values.push_back(v);
  }
  return values;
}

QString number(double v) { return QString::number(v, 'g', 6); }

QString textSummary(const QString& path, const QString& column, std::size_t samples, const loads::RainflowResult& r) {
  const loads::BinGrid& g = r.matrix.grid();
  double residue_total = 0.0;
  for (const loads::Cycle& c : r.residue_cycles) residue_total += c.count;
  QStringList lines;
  lines << QStringLiteral("%1, column %2: %3 samples, %4 turning points (hysteresis %5)")
               .arg(path, column)
               .arg(samples)
               .arg(r.turning_points)
               .arg(number(r.hysteresis));
  lines << QStringLiteral("closed cycles (four-point method): %1; residue: %2 turning points")
               .arg(r.cycles.size())
               .arg(r.residue.size());
  lines << QStringLiteral("from-to matrix: %1 bins over [%2, %3], width %4; %5 cycles, of them %6 from the residue (%7)")
               .arg(g.bins())
               .arg(number(g.lower()), number(g.upper()), number(g.width()), number(r.matrix.total()))
               .arg(number(residue_total), QString::fromLatin1(loads::residueMethodName(loads::kDefaultResidueMethod).data()));
  lines << QStringLiteral("pseudo-damage (eq. 2.56, beta %1, bin amplitudes): %2")
               .arg(number(loads::kDefaultDamageExponent), number(loads::pseudoDamage(r.matrix)));
  std::vector<loads::Cycle> largest = r.cycles;
  std::stable_sort(largest.begin(), largest.end(), [](const auto& a, const auto& b) { return a.range() > b.range(); });
  if (largest.size() > 10) largest.resize(10);
  if (!largest.empty()) lines << QStringLiteral("largest closed cycles:");
  for (const loads::Cycle& c : largest) {
    lines << QStringLiteral("  from %1 to %2   range %3   mean %4")
                 .arg(number(c.from), number(c.to), number(c.range()), number(c.mean()));
  }
  QStringList residue;
  for (const loads::TurningPoint& p : r.residue) residue << number(p.value);
  lines << QStringLiteral("residue: %1").arg(residue.join(QLatin1Char(' ')));
  return lines.join(QLatin1Char('\n'));
}

QJsonObject jsonResult(const loads::RainflowResult& r) {
  QJsonArray cycles;
  for (const loads::Cycle& c : r.cycles) {
    cycles.append(QJsonObject{{QStringLiteral("from"), c.from},
                              {QStringLiteral("to"), c.to},
                              {QStringLiteral("range"), c.range()},
                              {QStringLiteral("mean"), c.mean()},
                              {QStringLiteral("count"), c.count}});
  }
  QJsonArray residue;
  for (const loads::TurningPoint& p : r.residue) residue.append(p.value);
  const std::size_t n = r.matrix.bins();
  QJsonArray rows;
  for (std::size_t i = 0; i < n; ++i) {
    QJsonArray row;
    for (std::size_t j = 0; j < n; ++j) row.append(r.matrix(i, j));
    rows.append(row);
  }
  const loads::BinGrid& g = r.matrix.grid();
  return QJsonObject{{QStringLiteral("cycles"), cycles},
                     {QStringLiteral("residue"), residue},
                     {QStringLiteral("matrix"), QJsonObject{{QStringLiteral("bins"), static_cast<qint64>(n)},
                                                            {QStringLiteral("lower"), g.lower()},
                                                            {QStringLiteral("upper"), g.upper()},
                                                            {QStringLiteral("from_to"), rows}}}};
}

}  // namespace

int rainflowCommand(const Context& ctx) {
  const Arguments& a = ctx.args;
  if (a.positionals.size() != 1) return ctx.fail(kExitUsage, QStringLiteral("rainflow: give exactly one FILE"));
  if (!a.options.contains(QStringLiteral("--column"))) {
    return ctx.fail(kExitUsage, QStringLiteral("rainflow: --column NAME is required"));
  }
  std::size_t bins = loads::kDefaultBins;
  if (a.options.contains(QStringLiteral("--bins"))) {
    bool ok = false;
    const qulonglong n = a.value(QStringLiteral("--bins")).toULongLong(&ok);
    if (!ok || n < 1 || n > kMaxBins) {
      return ctx.fail(kExitUsage, QStringLiteral("rainflow: --bins takes a whole number from 1 to %1").arg(kMaxBins));
    }
    bins = static_cast<std::size_t>(n);
  }
  const QString path = a.positionals.first();
  const QString column = a.value(QStringLiteral("--column"));
  if (!QFileInfo::exists(path)) return ctx.fail(kExitBadInput, QStringLiteral("%1: no such file").arg(path));

  std::vector<double> values;
  try {
    values = loadColumn(path.toStdString(), column.toStdString());
  } catch (const ImportError& e) {
    return ctx.fail(kExitBadInput, QString::fromStdString(e.what()));
  }
  if (values.empty()) return ctx.fail(kExitBadInput, QStringLiteral("%1: column '%2' has no values").arg(path, column));

  // The bins span the column; a constant column gets one unit around its value.
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  loads::RainflowConfig config;
  config.bins = bins;
  config.lower = *lo;
  config.upper = *hi;
  if (!(config.lower < config.upper)) {
    config.lower -= 0.5;
    config.upper += 0.5;
  }
  const loads::RainflowResult result = loads::rainflow(values, config);
  ctx.result(jsonResult(result), textSummary(path, column, values.size(), result));
  return kExitOk;
}

}  // namespace ridescope::cli
