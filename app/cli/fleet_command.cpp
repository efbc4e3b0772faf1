// `ridescope fleet` (fleet.md): profiles, or ride logs analysed in parallel, into the fleet
// store, and the fleet's statistics of thesis section 5.3 from the store's GROUP BY.

#include "app/cli/command.h"
#include "app/fleet_report.h"
#include "app/fleet_rides.h"
#include "importers/atomic_file.h"
#include "importers/fleet_profile.h"
#include "importers/fleet_store.h"
#include "importers/fleet_summary.h"
#include "importers/import_error.h"
#include "importers/json_object.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <map>
#include <mutex>
#include <thread>

namespace ridescope::cli {
namespace {

// An input's vehicle and grouping fields (--meta); without a row, the input is its own vehicle.
struct Vehicle {
  std::string id;
  std::map<std::string, std::string> fields;
};

struct Input {
  QString path;  // as given
  Vehicle vehicle;
  std::optional<FleetProfile> profile;
  QString error;  // why it was skipped
};

// --meta META.csv: one row per input (column `file`, as given or relative to META's folder),
// `vehicle_id`, and grouping fields. Returns an error naming the file and line, or empty.
QString readMeta(const QString& meta_path, std::vector<Input>& inputs) {
  QFile f(meta_path);
  if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) return QStringLiteral("%1: cannot open: %2").arg(meta_path, f.errorString());
  const QStringList lines = QString::fromUtf8(f.readAll()).split(QLatin1Char('\n'));
  const QStringList header = lines.value(0).trimmed().split(QLatin1Char(','));
  const auto file_col = header.indexOf(QStringLiteral("file"));
  const auto id_col = header.indexOf(QStringLiteral("vehicle_id"));
  if (file_col < 0 || id_col < 0) return QStringLiteral("%1:1: the header needs the columns file and vehicle_id").arg(meta_path);
  const QDir folder = QFileInfo(meta_path).absoluteDir();
  std::map<std::string, std::map<std::string, std::string>> fields_of;  // a vehicle's fields so far
  // The inputs by their path as given and as an absolute path (a fleet has thousands).
  std::multimap<QString, Input*> by_path;
  for (Input& in : inputs) {
    by_path.emplace(in.path, &in);
    const QString absolute = QFileInfo(in.path).absoluteFilePath();
    if (absolute != in.path) by_path.emplace(absolute, &in);
  }
  for (qsizetype n = 1; n < lines.size(); ++n) {
    const QString line = lines[n].trimmed();
    if (line.isEmpty()) continue;
    const QStringList cells = line.split(QLatin1Char(','));
    const QString where = QStringLiteral("%1:%2").arg(meta_path).arg(n + 1);
    if (cells.size() != header.size()) {
      return QStringLiteral("%1: %2 cells, the header has %3").arg(where).arg(cells.size()).arg(header.size());
    }
    const QString file = cells[file_col].trimmed();
    Vehicle v{cells[id_col].trimmed().toStdString(), {}};
    if (v.id.empty()) return QStringLiteral("%1: no vehicle_id").arg(where);
    for (qsizetype c = 0; c < header.size(); ++c) {
      if (c == file_col || c == id_col) continue;
      const std::string field = header[c].trimmed().toStdString(), value = cells[c].trimmed().toStdString();
      auto& known = fields_of[v.id];
      const auto it = known.find(field);
      if (it != known.end() && it->second != value) {
        return QStringLiteral("%1: vehicle %2 has %3 '%4' in an earlier row, not '%5'")
            .arg(where, QString::fromStdString(v.id), QString::fromStdString(field), QString::fromStdString(it->second),
                 QString::fromStdString(value));
      }
      known[field] = value;
      v.fields[field] = value;
    }
    bool named = false;
    const QString absolute = folder.absoluteFilePath(file);
    for (const QString& key : absolute == file ? QStringList{file} : QStringList{file, absolute}) {
      const auto [first, last] = by_path.equal_range(key);
      for (auto it = first; it != last; ++it) {
        it->second->vehicle = v;
        named = true;
      }
    }
    if (!named) return QStringLiteral("%1: %2 is not among the inputs").arg(where, file);
  }
  return {};
}

// The ride logs among the inputs analysed on all cores (fleet_rides.h); each profile is
// also written to DIR/profiles/. A ride that fails is the input's error; the others go on.
bool analyseRides(const Context& ctx, std::vector<Input*>& rides, const QString& out_dir) {
  if (rides.empty()) return true;
  QStringList paths;
  for (const Input* in : rides) paths << in->path;
  const QString profiles_dir = QDir(out_dir).filePath(QStringLiteral("profiles"));
  QDir().mkpath(profiles_dir);
  const auto progress = ctx.progress(QStringLiteral("analysing %1 rides").arg(rides.size()));
  const std::vector<ProfiledRide> profiled = profileRides(paths, 0, progress);
  if (ctx.interrupted) return false;
  for (std::size_t i = 0; i < rides.size(); ++i) {
    Input& in = *rides[i];
    const ProfiledRide& r = profiled[i];
    if (r.profile_json.isEmpty()) {
      in.error = r.error;
      continue;
    }
    try {
      in.profile = parseFleetProfile(std::string_view(r.profile_json.constData(), static_cast<std::size_t>(r.profile_json.size())),
                                     in.path.toStdString());
      const QString name = QFileInfo(in.path).completeBaseName() +
                           QStringLiteral("-%1.json").arg(QString::fromStdString(in.profile->input_sha256.substr(0, 8)));
      writeFileAtomically(QDir(profiles_dir).filePath(name), r.profile_json);
    } catch (const std::exception& e) {
      in.error = in.path + QStringLiteral(": ") + QString::fromStdString(e.what());
    }
  }
  return true;
}

bool isProfile(const Input& in) { return in.path.endsWith(QLatin1String(".json"), Qt::CaseInsensitive); }

// The profile.json files `files` read on all cores (one worker a core, each taking the next
// file in the order given) while the caller ingests those read: a large fleet's files take
// about as long to read as to store. Each file's profile, or the error that skips it.
class ProfileReader {
 public:
  explicit ProfileReader(std::vector<Input*> files) : files_(std::move(files)), done_(files_.size(), 0) {
    const std::size_t workers = std::min<std::size_t>(std::max(1U, std::thread::hardware_concurrency()), files_.size());
    for (std::size_t w = 0; w < workers; ++w) pool_.emplace_back([this] { work(); });
  }
  ProfileReader(const ProfileReader&) = delete;
  ProfileReader& operator=(const ProfileReader&) = delete;
  ~ProfileReader() {
    next_ = files_.size();  // the files not yet taken stay unread
    for (std::thread& t : pool_) t.join();
  }

  // Returns once `in`, one of the files, is read; they are read in their order.
  void wait(const Input* in) {
    while (waited_ < files_.size() && files_[waited_] != in) ++waited_;
    if (waited_ == files_.size()) return;
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [this] { return done_[waited_] != 0; });
  }

 private:
  void work() {
    for (std::size_t i = next_++; i < files_.size(); i = next_++) {
      Input& in = *files_[i];
      QFile f(in.path);
      if (!f.open(QIODevice::ReadOnly)) {
        in.error = QStringLiteral("%1: cannot open: %2").arg(in.path, f.errorString());
      } else {
        const QByteArray bytes = f.readAll();
        try {
          in.profile = parseFleetProfile(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())),
                                         in.path.toStdString());
        } catch (const std::exception& e) {
          in.error = QString::fromStdString(e.what());
        }
      }
      {
        const std::lock_guard lock(mutex_);
        done_[i] = 1;
      }
      ready_.notify_all();
    }
  }

  std::vector<Input*> files_;
  std::vector<char> done_;  // by file, under mutex_
  std::atomic<std::size_t> next_{0};
  std::size_t waited_ = 0;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::vector<std::thread> pool_;
};

template <typename T>
bool parseNumber(const Context& ctx, const QString& option, T& value) {
  if (!ctx.args.options.contains(option)) return true;
  bool ok = false;
  const double v = ctx.args.value(option).toDouble(&ok);
  if (!ok || !(v > 0.0)) return false;
  value = static_cast<T>(v);
  return static_cast<double>(value) == v || std::is_floating_point_v<T>;
}

}  // namespace

int fleetCommand(const Context& ctx) {
  const Arguments& a = ctx.args;
  if (a.positionals.isEmpty()) return ctx.fail(kExitUsage, QStringLiteral("fleet: give at least one profile or ride log"));
  if (!a.options.contains(QStringLiteral("--out"))) return ctx.fail(kExitUsage, QStringLiteral("fleet: --out DIR is required"));
  const QStringList formats = a.value(QStringLiteral("--format"), QStringLiteral("json,html")).split(QLatin1Char(','), Qt::SkipEmptyParts);
  for (const QString& f : formats) {
    if (f != QLatin1String("json") && f != QLatin1String("html") && f != QLatin1String("pdf")) {
      return ctx.fail(kExitUsage, QStringLiteral("fleet: unknown format '%1' (json, html, pdf)").arg(f));
    }
  }
  if (formats.isEmpty()) return ctx.fail(kExitUsage, QStringLiteral("fleet: --format needs json, html or pdf"));
  FleetSummaryOptions options;
  std::uint64_t seed = options.bootstrap.seed;
  int k = 0;
  if (!parseNumber(ctx, QStringLiteral("--seed"), seed)) return ctx.fail(kExitUsage, QStringLiteral("fleet: --seed needs a whole number above 0"));
  if (!parseNumber(ctx, QStringLiteral("--bootstrap"), options.bootstrap.resamples)) {
    return ctx.fail(kExitUsage, QStringLiteral("fleet: --bootstrap needs a whole number of resamples"));
  }
  if (!parseNumber(ctx, QStringLiteral("--target-km"), options.target_km)) {
    return ctx.fail(kExitUsage, QStringLiteral("fleet: --target-km needs a distance above 0"));
  }
  if (!parseNumber(ctx, QStringLiteral("--k"), k) || (a.has(QStringLiteral("--k")) && k < 2)) {
    return ctx.fail(kExitUsage, QStringLiteral("fleet: --k needs a whole number of clusters, 2 or more"));
  }
  options.bootstrap.seed = seed;
  if (k) options.k = k;

  std::vector<Input> inputs;
  for (const QString& path : a.positionals) {
    if (!QFileInfo::exists(path)) return ctx.fail(kExitUsage, QStringLiteral("%1: no such file").arg(path));
    inputs.push_back({path, {path.toStdString(), {}}, std::nullopt, {}});
  }
  if (a.has(QStringLiteral("--meta"))) {
    const QString error = readMeta(a.value(QStringLiteral("--meta")), inputs);
    if (!error.isEmpty()) return ctx.fail(kExitBadInput, error);
  }
  const QString out_dir = a.value(QStringLiteral("--out"));
  if (!QDir().mkpath(out_dir)) return ctx.fail(kExitFailure, QStringLiteral("%1: cannot create the folder").arg(out_dir));

  // Ride logs are analysed first, on all cores; profiles are read while they are ingested.
  std::vector<Input*> rides;
  for (Input& in : inputs) {
    if (!isProfile(in)) rides.push_back(&in);
  }
  try {
    if (!analyseRides(ctx, rides, out_dir)) return ctx.fail(kExitFailure, QStringLiteral("interrupted; nothing written"));
  } catch (const ImportError& e) {  // the reference vehicle or the bundled model
    return ctx.fail(kExitFailure, QString::fromStdString(e.what()));
  }

  const QString url = a.value(QStringLiteral("--db"), QStringLiteral("sqlite:") + QDir(out_dir).filePath(QStringLiteral("fleet.sqlite")));
  QJsonObject fleet;
  QJsonArray skipped;
  std::vector<VehicleFeatures> features;  // for the report's figures
  try {
    FleetStore store(url);
    // In vehicle_id order, so that any two stores hold the same (fleet.md).
    std::vector<Input*> order;
    for (Input& in : inputs) order.push_back(&in);
    std::stable_sort(order.begin(), order.end(), [](const Input* x, const Input* y) { return x->vehicle.id < y->vehicle.id; });
    std::vector<Input*> files;
    for (Input* in : order) {
      if (isProfile(*in)) files.push_back(in);
    }
    ProfileReader reader(files);
    std::vector<std::string> run;
    // Progress as the profiles are read and stored; interrupted, the transaction is rolled
    // back and the store is as it was.
    const auto progress = ctx.progress(QStringLiteral("storing %1 profiles").arg(order.size()));
    std::size_t stored = 0;
    store.begin();
    for (Input* in : order) {
      if (!progress(static_cast<double>(stored++) / static_cast<double>(order.size()))) {
        store.rollback();
        return ctx.fail(kExitFailure, QStringLiteral("interrupted; nothing written"));
      }
      if (isProfile(*in)) reader.wait(in);
      if (!in->profile) continue;
      try {
        if (!store.ingest(*in->profile, in->vehicle.id, in->vehicle.fields)) {
          ctx.streams.err << "ridescope: note: " << in->path.toStdString() << ": in the store already, counted once\n";
        }
        run.push_back(in->profile->input_sha256);
      } catch (const FleetProfileRefused& e) {
        in->error = in->path + QStringLiteral(": ") + QString::fromStdString(e.what());
      }
    }
    store.commit();
    progress(1.0);
    const std::vector<VehicleAggregate> vehicles = store.vehicles(a.has(QStringLiteral("--all")) ? std::nullopt : std::optional(run));
    fleet = fleetJson(vehicles, store.layout(), options);
    // Which profiles the numbers are of: the run's own, or the whole store's (--all), so
    // that the fleet window reads the same vehicles back.
    if (a.has(QStringLiteral("--all"))) {
      fleet.insert(QStringLiteral("scope"), QStringLiteral("store"));
    } else {
      QJsonArray shas;
      for (const std::string& s : run) shas.append(QString::fromStdString(s));
      fleet.insert(QStringLiteral("scope"), QStringLiteral("run"));
      fleet.insert(QStringLiteral("inputs_sha256"), shas);
    }
    features = vehicleFeatures(vehicles);
  } catch (const FleetStoreError& e) {
    return ctx.fail(kExitFailure, QString::fromStdString(e.what()));
  } catch (const std::invalid_argument& e) {
    return ctx.fail(kExitBadInput, QStringLiteral("fleet: %1").arg(QString::fromStdString(e.what())));
  }
  for (const Input& in : inputs) {
    if (in.error.isEmpty()) continue;
    ctx.streams.err << "ridescope: " << in.error.toStdString() << " (skipped)\n";
    skipped.append(QJsonObject{{QStringLiteral("file"), in.path}, {QStringLiteral("error"), in.error}});
  }
  fleet.insert(QStringLiteral("skipped"), skipped);
  fleet.insert(QStringLiteral("store"), url.startsWith(QLatin1String("sqlite:")) ? url : QStringLiteral("postgresql"));
  const QString path = QDir(out_dir).filePath(QStringLiteral("fleet.json"));
  QJsonArray written;
  try {
    if (formats.contains(QStringLiteral("json"))) {
      writeFileAtomically(path, readableJson(fleet));
      written.append(path);
    }
    const bool html = formats.contains(QStringLiteral("html")), pdf = formats.contains(QStringLiteral("pdf"));
    if (html || pdf) {
      const auto progress = ctx.progress(QStringLiteral("report"));
      const FleetReport report(fleet, std::move(features));
      for (const auto& [wanted, name] : {std::pair{html, QStringLiteral("fleet.html")}, std::pair{pdf, QStringLiteral("fleet.pdf")}}) {
        if (!wanted) continue;
        const QString report_path = QDir(out_dir).filePath(name);
        writeFileAtomically(report_path, name.endsWith(QLatin1String(".pdf")) ? report.pdf() : report.html());
        written.append(report_path);
      }
      progress(1.0);
    }
  } catch (const WriteError& e) {
    return ctx.fail(kExitFailure, QString::fromStdString(e.what()));
  }
  QStringList names;
  for (const QJsonValue& w : written) names << w.toString();
  ctx.result(QJsonObject{{QStringLiteral("outputs"), written}, {QStringLiteral("fleet"), fleet}},
             QStringLiteral("wrote %1 (%2 vehicles, %3 profiles, %4 skipped)")
                 .arg(names.join(QStringLiteral(", ")))
                 .arg(fleet.value(QStringLiteral("vehicles")).toInt())
                 .arg(fleet.value(QStringLiteral("profiles")).toInt())
                 .arg(skipped.size()));
  return skipped.isEmpty() ? kExitOk : kExitBadInput;
}

}  // namespace ridescope::cli
