#pragma once
// The fleet store (fleet.md): usage profiles and their vehicles' metadata in a database
// through Qt SQL — an SQLite file by default, PostgreSQL for a team's shared store — with one
// schema and one set of queries for both (docs/fleet.md). Every aggregate is a fixed-point
// integer (fleet_profile.h), so that the database's GROUP BY sums the profiles of a vehicle
// exactly, in any order, and SQLite and PostgreSQL give the same numbers.

#include "importers/fleet_profile.h"

#include <QString>

#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ridescope {

// The database cannot be opened or a statement fails: what() names the URL and the
// database's message.
class FleetStoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A profile the store refuses (its histogram edges or rainflow bins differ from the
// store's, a vehicle field that contradicts the store's): what() says which.
class FleetProfileRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One cell of a rainflow matrix summed over profiles: cell = from_bin × bins + to_bin.
struct RainflowCellSum {
  std::int32_t cell = 0;
  std::int64_t half_cycles = 0;
  bool operator==(const RainflowCellSum&) const = default;
};

// One vehicle's profiles merged by the database: sums, counts, summed histograms and
// rainflow matrices, in the store's fixed point.
struct VehicleAggregate {
  std::string vehicle_id;
  std::map<std::string, std::string> fields;  // grouping fields (region, segment, …)
  std::int64_t profiles = 0;
  std::int64_t duration_us = 0;
  std::int64_t distance_mm = 0;
  std::vector<double> converged_masses_kg;  // ascending
  // Each with the distance of the profiles that have it.
  std::optional<std::int64_t> hp_mm, hn_mm;
  std::int64_t hilliness_distance_mm = 0;
  std::optional<std::int64_t> curviness_urad;
  std::int64_t curves_distance_mm = 0;
  std::optional<std::int64_t> mild_events, severe_events;
  std::int64_t impacts_distance_mm = 0;
  std::map<std::string, std::int64_t> class_distance_mm;
  std::map<std::string, std::vector<std::int64_t>> seconds_us_at_level;  // by variable, per bin
  // By component, the non-zero cells in ascending order (a ride fills some hundreds of a
  // matrix's 10 000, so a fleet of single-ride vehicles is held in megabytes, not gigabytes).
  std::map<std::string, std::vector<RainflowCellSum>> half_cycles;
};

// What the store's histograms and matrices look like (the first profile fixed them).
struct FleetLayout {
  std::map<std::string, std::vector<double>> level_edges;  // by variable
  struct Bins {
    int bins = 0;
    double lower_N = 0.0;
    double upper_N = 0.0;
  };
  std::map<std::string, Bins> rainflow;  // by component
};

// `url` as it may be shown: a postgresql:// URL without its password, any other unchanged.
// Every FleetStoreError names the store so.
QString fleetUrlWithoutPassword(const QString& url);

// How a store is opened. ReadOnly: nothing is ever written (an SQLite file is opened
// read-only, QSQLITE_OPEN_READONLY), the schema must be there, and what would need a write
// (an ingest, a group to split) throws FleetStoreError naming the store.
enum class FleetStoreMode { ReadWrite, ReadOnly };

class FleetStore {
 public:
  // `url`: "sqlite:PATH" or "postgresql://USER[:PASSWORD]@HOST[:PORT]/DBNAME". Creates the
  // schema where it is missing. Throws FleetStoreError, also for a store of another schema
  // version (naming the URL and the version). An SQLite file that is not writable is
  // opened read-only whatever `mode` says.
  explicit FleetStore(const QString& url, FleetStoreMode mode = FleetStoreMode::ReadWrite);
  ~FleetStore();
  FleetStore(const FleetStore&) = delete;
  FleetStore& operator=(const FleetStore&) = delete;

  const QString& url() const { return url_; }
  bool readOnly() const;

  // Many ingests in one transaction: far faster, and all or nothing.
  void begin();
  void commit();
  void rollback();

  // Adds the profile to vehicle `vehicle_id` with its grouping fields. false: a profile of
  // the same input_sha256 is in the store already, and nothing was added. Throws
  // FleetProfileRefused (nothing added) or FleetStoreError. Within a transaction the
  // histograms and matrices of profiles of one vehicle ingested one after the other are
  // summed into one group, written when another vehicle's profile comes or at the commit;
  // without one, each ingest is a transaction of its own.
  bool ingest(const FleetProfile& profile, const std::string& vehicle_id,
              const std::map<std::string, std::string>& fields);

  // The vehicles of the profiles `only` (input_sha256; nullopt: the whole store), merged by
  // GROUP BY, in vehicle_id order (bytewise). A group of which `only` has some profiles but
  // not all is first split into one group a profile (a write to the store).
  std::vector<VehicleAggregate> vehicles(const std::optional<std::vector<std::string>>& only) const;

  FleetLayout layout() const;
  std::int64_t profileCount() const;

 private:
  struct Impl;
  QString url_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ridescope
