#include "importers/fleet_summary.h"

#include "ridescope/engine/fleet/personas.h"

#include <QJsonArray>

#include <cmath>
#include <future>
#include <set>

namespace ridescope {
namespace {

constexpr const char* kClasses[] = {"A", "B", "C", "D", "E", "F", "G", "H"};

QJsonArray numbers(const std::vector<double>& values) {
  QJsonArray a;
  for (double v : values) a.append(v);
  return a;
}

QJsonArray interval(const fleet::Interval& i) { return QJsonArray{i.lo, i.hi}; }

QString q(const std::string& s) { return QString::fromStdString(s); }

// The vehicles' values of one feature, those that have it.
std::vector<double> valuesOf(const std::vector<VehicleFeatures>& vehicles, const std::string& feature) {
  std::vector<double> out;
  for (const VehicleFeatures& v : vehicles) {
    const auto it = v.values.find(feature);
    if (it != v.values.end()) out.push_back(it->second);
  }
  return out;
}

QJsonObject featuresJson(const std::vector<VehicleFeatures>& vehicles, const fleet::BootstrapOptions& bootstrap) {
  // Each feature's bootstrap on a thread of its own (each draws from its own seeded
  // generator, so the numbers are those of one thread).
  std::vector<std::future<fleet::FeatureSummary>> summaries;
  for (const std::string& name : fleetFeatureNames()) {
    summaries.push_back(std::async(std::launch::async, [&vehicles, &bootstrap, name] {
      const std::vector<double> values = valuesOf(vehicles, name);
      return values.empty() ? fleet::FeatureSummary{} : fleet::summariseFeature(values, bootstrap);
    }));
  }
  QJsonObject out;
  for (std::size_t f = 0; f < summaries.size(); ++f) {
    const std::string& name = fleetFeatureNames()[f];
    const fleet::FeatureSummary s = summaries[f].get();
    if (s.n == 0) continue;
    out.insert(q(name), QJsonObject{{QStringLiteral("n"), static_cast<qint64>(s.n)},
                                    {QStringLiteral("mean"), s.mean},
                                    {QStringLiteral("q50"), s.q50},
                                    {QStringLiteral("q95"), s.q95},
                                    {QStringLiteral("q99"), s.q99},
                                    {QStringLiteral("ci95"), QJsonObject{{QStringLiteral("q50"), interval(s.ci_q50)},
                                                                         {QStringLiteral("q95"), interval(s.ci_q95)},
                                                                         {QStringLiteral("q99"), interval(s.ci_q99)}}}});
  }
  return out;
}

// Figure 5.4 for every grouping field and value.
QJsonObject groupsJson(const std::vector<VehicleFeatures>& vehicles) {
  std::set<std::string> fields;
  for (const VehicleFeatures& v : vehicles) {
    for (const auto& [field, value] : v.fields) fields.insert(field);
  }
  QJsonObject out;
  for (const std::string& field : fields) {
    std::map<std::string, std::vector<VehicleFeatures>> by_value;
    for (const VehicleFeatures& v : vehicles) {
      const auto it = v.fields.find(field);
      if (it != v.fields.end()) by_value[it->second].push_back(v);
    }
    QJsonObject values;
    for (const auto& [value, members] : by_value) {
      QJsonObject features;
      for (const std::string& name : fleetFeatureNames()) {
        const std::vector<double> x = valuesOf(members, name);
        if (x.empty()) continue;
        const fleet::BoxStats b = fleet::boxStats(x);
        features.insert(q(name), QJsonObject{{QStringLiteral("n"), static_cast<qint64>(b.n)},
                                             {QStringLiteral("q01"), b.q01},
                                             {QStringLiteral("q25"), b.q25},
                                             {QStringLiteral("q50"), b.q50},
                                             {QStringLiteral("q75"), b.q75},
                                             {QStringLiteral("q99"), b.q99}});
      }
      values.insert(q(value), features);
    }
    out.insert(q(field), values);
  }
  return out;
}

// Figure 5.5: per variable, each vehicle's seconds per bin at the mileage target.
QJsonObject distributionsJson(const std::vector<VehicleAggregate>& vehicles, const FleetLayout& layout, double target_km) {
  QJsonObject out;
  for (const auto& [name, edges] : layout.level_edges) {
    std::vector<std::vector<double>> rows;
    for (const VehicleAggregate& v : vehicles) {
      const auto it = v.seconds_us_at_level.find(name);
      if (it == v.seconds_us_at_level.end() || v.distance_mm <= 0) continue;
      std::vector<double> seconds;
      for (std::int64_t us : it->second) seconds.push_back(static_cast<double>(us) / kStoreMicrosecondsPerSecond);
      rows.push_back(fleet::scaledToTarget(seconds, static_cast<double>(v.distance_mm) / 1e6, target_km));
    }
    if (rows.empty()) continue;
    out.insert(q(name), QJsonObject{{QStringLiteral("edges"), numbers(edges)},
                                    {QStringLiteral("vehicles"), static_cast<qint64>(rows.size())},
                                    {QStringLiteral("median_vehicle_seconds"), numbers(fleet::binwiseQuantile(rows, 0.5))},
                                    {QStringLiteral("summed_seconds_at_target_km"), numbers(fleet::binwiseSum(rows))}});
  }
  return out;
}

// Section 5.2: per component, the given quantile over the vehicles of the cycles per cell at
// the mileage target. A vehicle's matrix is its non-zero cells; the others count as zeros.
QJsonObject rainflowTargetsJson(const std::vector<VehicleAggregate>& vehicles, const FleetLayout& layout,
                                const FleetSummaryOptions& options) {
  QJsonObject out;
  for (const auto& [name, bins] : layout.rainflow) {
    const auto cells = static_cast<std::size_t>(bins.bins * bins.bins);
    std::vector<fleet::BinValue> nonzero;
    std::vector<double> cycles;
    std::size_t rows = 0;
    for (const VehicleAggregate& v : vehicles) {
      if (v.distance_mm <= 0) continue;
      ++rows;
      const auto it = v.half_cycles.find(name);
      if (it == v.half_cycles.end()) continue;
      cycles.clear();
      for (const RainflowCellSum& c : it->second) cycles.push_back(static_cast<double>(c.half_cycles) / kStoreHalfCyclesPerCycle);
      const std::vector<double> at_target = fleet::scaledToTarget(cycles, static_cast<double>(v.distance_mm) / 1e6, options.target_km);
      for (std::size_t c = 0; c < at_target.size(); ++c) {
        const auto cell = static_cast<std::size_t>(it->second[c].cell);
        if (cell < cells) nonzero.push_back({cell, at_target[c]});
      }
    }
    if (rows == 0) continue;
    const std::vector<double> target = fleet::sparseBinwiseQuantile(nonzero, cells, rows, options.rainflow_quantile);
    QJsonArray matrix;
    for (int i = 0; i < bins.bins; ++i) {
      QJsonArray row;
      for (int j = 0; j < bins.bins; ++j) row.append(target[static_cast<std::size_t>(i * bins.bins + j)]);
      matrix.append(row);
    }
    out.insert(q(name), QJsonObject{{QStringLiteral("quantile"), options.rainflow_quantile},
                                    {QStringLiteral("bins"), bins.bins},
                                    {QStringLiteral("lower_N"), bins.lower_N},
                                    {QStringLiteral("upper_N"), bins.upper_N},
                                    {QStringLiteral("from_to"), matrix}});
  }
  return out;
}

// Section 5.6: the usage features every vehicle has (the vehicle's own mass is not usage),
// standardised and clustered. Empty where fewer than three vehicles have them.
QJsonObject personasJson(const std::vector<VehicleFeatures>& vehicles, const FleetSummaryOptions& options) {
  std::vector<std::string> features;
  for (const std::string& name : fleetFeatureNames()) {
    if (name == "mass_kg") continue;
    const std::vector<double> x = valuesOf(vehicles, name);
    if (x.size() == vehicles.size() && !x.empty() && *std::min_element(x.begin(), x.end()) != *std::max_element(x.begin(), x.end())) {
      features.push_back(name);
    }
  }
  const int min_vehicles = options.k ? *options.k : 3;
  if (features.empty() || static_cast<int>(vehicles.size()) < std::max(min_vehicles, 3)) return {};
  Eigen::MatrixXd x(static_cast<Eigen::Index>(vehicles.size()), static_cast<Eigen::Index>(features.size()));
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    for (std::size_t j = 0; j < features.size(); ++j) {
      x(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = vehicles[i].values.at(features[j]);
    }
  }
  fleet::KMeansOptions kmeans;
  kmeans.seed = options.bootstrap.seed;
  const fleet::Personas p = fleet::findPersonas(x, options.k, kmeans);
  QJsonArray clusters;
  for (int c = 0; c < p.clustering.k; ++c) {
    QJsonObject centre;
    for (std::size_t j = 0; j < features.size(); ++j) centre.insert(q(features[j]), p.feature_means(c, static_cast<Eigen::Index>(j)));
    QJsonArray members;
    for (std::size_t i = 0; i < vehicles.size(); ++i) {
      if (p.clustering.labels[i] == c) members.append(q(vehicles[i].vehicle_id));
    }
    clusters.append(QJsonObject{{QStringLiteral("size"), members.size()},
                                {QStringLiteral("centre"), centre},
                                {QStringLiteral("vehicles"), members}});
  }
  QJsonArray names;
  for (const std::string& f : features) names.append(q(f));
  QJsonObject out{{QStringLiteral("k"), p.clustering.k},
                  {QStringLiteral("silhouette"), p.silhouette},
                  {QStringLiteral("features"), names},
                  {QStringLiteral("clusters"), clusters}};
  if (!p.silhouette_by_k.empty()) out.insert(QStringLiteral("silhouette_by_k"), numbers(p.silhouette_by_k));
  return out;
}

}  // namespace

const std::vector<std::string>& fleetFeatureNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {"mass_kg", "distance_km", "elevation_gain_m_per_100km", "curviness_rad_per_km"};
    for (const char* c : kClasses) n.push_back(std::string("share_class_") + c);
    n.push_back("special_events_per_1000km");
    n.push_back("severe_events_per_1000km");
    return n;
  }();
  return names;
}

std::vector<VehicleFeatures> vehicleFeatures(const std::vector<VehicleAggregate>& vehicles) {
  std::vector<VehicleFeatures> out;
  for (const VehicleAggregate& a : vehicles) {
    VehicleFeatures f{a.vehicle_id, a.fields, {}};
    auto km = [](std::int64_t mm) { return static_cast<double>(mm) / 1e6; };
    if (!a.converged_masses_kg.empty()) f.values["mass_kg"] = fleet::quantileOfSorted(a.converged_masses_kg, 0.5);
    f.values["distance_km"] = km(a.distance_mm);
    if (a.hp_mm && a.hilliness_distance_mm > 0) {
      f.values["elevation_gain_m_per_100km"] = static_cast<double>(*a.hp_mm) / 1e3 / (km(a.hilliness_distance_mm) / 100.0);
    }
    if (a.curviness_urad && a.curves_distance_mm > 0) {
      f.values["curviness_rad_per_km"] = static_cast<double>(*a.curviness_urad) / kStoreMicroradiansPerRadian / km(a.curves_distance_mm);
    }
    std::int64_t classified = 0;
    for (const char* c : kClasses) {
      const auto it = a.class_distance_mm.find(c);
      if (it != a.class_distance_mm.end()) classified += it->second;
    }
    if (classified > 0) {
      for (const char* c : kClasses) {
        const auto it = a.class_distance_mm.find(c);
        f.values[std::string("share_class_") + c] =
            it == a.class_distance_mm.end() ? 0.0 : static_cast<double>(it->second) / static_cast<double>(classified);
      }
    }
    if (a.mild_events && a.severe_events && a.impacts_distance_mm > 0) {
      const double per_1000km = 1000.0 / km(a.impacts_distance_mm);
      f.values["special_events_per_1000km"] = static_cast<double>(*a.mild_events + *a.severe_events) * per_1000km;
      f.values["severe_events_per_1000km"] = static_cast<double>(*a.severe_events) * per_1000km;
    }
    out.push_back(std::move(f));
  }
  return out;
}

QJsonObject fleetJson(const std::vector<VehicleAggregate>& vehicles, const FleetLayout& layout,
                      const FleetSummaryOptions& options) {
  const std::vector<VehicleFeatures> features = vehicleFeatures(vehicles);
  // The bootstrap of the features and the personas' k-means and silhouettes are the two
  // large parts of a large fleet: each on a core of its own (each deterministic for its seed).
  auto summaries = std::async(std::launch::async, [&] { return featuresJson(features, options.bootstrap); });
  auto personas = std::async(std::launch::async, [&] { return personasJson(features, options); });
  std::int64_t profiles = 0;
  for (const VehicleAggregate& v : vehicles) profiles += v.profiles;
  QJsonObject out{
      {QStringLiteral("schema"), QString::fromLatin1(kFleetSchema)},
      {QStringLiteral("vehicles"), static_cast<qint64>(vehicles.size())},
      {QStringLiteral("profiles"), static_cast<qint64>(profiles)},
      {QStringLiteral("quantile_method"), QStringLiteral("linear")},
      {QStringLiteral("bootstrap"), QJsonObject{{QStringLiteral("resamples"), options.bootstrap.resamples},
                                                {QStringLiteral("seed"), static_cast<qint64>(options.bootstrap.seed)},
                                                {QStringLiteral("method"), QStringLiteral("percentile")}}},
      {QStringLiteral("target_km"), options.target_km},
      {QStringLiteral("groups"), groupsJson(features)},
      {QStringLiteral("distributions"), distributionsJson(vehicles, layout, options.target_km)},
      {QStringLiteral("rainflow_targets"), rainflowTargetsJson(vehicles, layout, options)},
  };
  out.insert(QStringLiteral("features"), summaries.get());
  const QJsonObject found = personas.get();
  if (!found.isEmpty()) out.insert(QStringLiteral("personas"), found);
  return out;
}

}  // namespace ridescope
