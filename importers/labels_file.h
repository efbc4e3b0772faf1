#pragma once
// The labels of impact events (section 4.5.3, the training set of Figure 4.10): which
// moments of which rides a person judged a service load, a mild or a severe special event.
// Labels are data: one file holds the labels of several rides, each ride named by its path
// and the sha256 of its bytes, each event with its time, label, author and when it was set.
//
//   {"format": "ridescope-labels", "version": 1,
//    "rides": [{"path": "rides/kerb.csv", "sha256": "3f…",
//               "events": [{"t_s": 12.34, "label": "mild", "author": "kg",
//                           "timestamp": "2024-05-01T10:00:00Z"}]}]}
//
// A ride's path is stored relative to the labels file's folder where the two share a folder
// below the root, absolute otherwise; in memory it is always absolute. A ride whose file has
// changed since it was labelled (same path, other sha256) is told apart from the one that
// was labelled (lookup()), so its labels are never attached to other bytes.
//
// A bad file is refused whole with the file and the key at fault:
//   "labels.json: key 'rides[0].events[2].label': unknown label 'medium' (service, mild or severe)".
// Writes are atomic (atomic_file.h): a crash leaves the old file or the new one, never half.

#include "importers/import_error.h"
#include "ridescope/engine/impact/classifier.h"

#include <QByteArray>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ridescope {

inline constexpr std::string_view kLabelsFormat = "ridescope-labels";
inline constexpr int kLabelsVersion = 1;

// One labelled event: t_s on the ride's clock (the peak of the window the person judged).
struct ImpactLabel {
  double t_s = 0.0;
  impact::ImpactClass label = impact::ImpactClass::Service;
  std::string author;
  std::string timestamp;  // ISO 8601 in UTC, "2024-05-01T10:00:00Z"
  bool operator==(const ImpactLabel&) const = default;
};

struct LabelledRide {
  std::string path;    // absolute
  std::string sha256;  // lower-case hex of the file's bytes when it was labelled
  std::vector<ImpactLabel> events;  // in time order, at most one at a time
  bool operator==(const LabelledRide&) const = default;

  // The event at exactly t_s, or the nearest within `tolerance_s`; nullptr when none.
  const ImpactLabel* near(double t_s, double tolerance_s = 0.0) const;
};

// How an open ride file relates to a label set.
enum class RideMatch {
  None,     // the set has no labels for it
  Same,     // the same bytes were labelled (a moved file included)
  Changed,  // its path was labelled, but the bytes differ now: the labels are stale
};

struct RideLookup {
  RideMatch match = RideMatch::None;
  std::size_t index = 0;  // into LabelSet::rides, unless None
};

struct LabelSet {
  // One per sha256. A file labelled again after it changed has one entry a version, all
  // with its path (the earlier ones kept as they were).
  std::vector<LabelledRide> rides;
  bool operator==(const LabelSet&) const = default;

  // By sha256 first (bytes that were labelled, wherever they lie now), then by path (the
  // entry added last of that path).
  RideLookup lookup(std::string_view path, std::string_view sha256) const;
  // The ride of that sha256; -1 when none.
  int indexOf(std::string_view sha256) const;
  std::size_t eventCount() const;

  // Adds `event` to the ride of `sha256` (made, with `path`, if the set has none), replacing
  // an event at the same t_s; returns the replaced one.
  std::optional<ImpactLabel> put(std::string_view path, std::string_view sha256, const ImpactLabel& event);
  // Removes the event at exactly t_s of the ride of `sha256`; returns it. A ride left without
  // events stays in the set (an empty ride) unless `drop_empty_ride`.
  std::optional<ImpactLabel> remove(std::string_view sha256, double t_s, bool drop_empty_ride = false);
};

// Reads a labels file held in memory; relative ride paths are resolved against `base_dir`
// (the labels file's folder). `source_name` names the file in messages. Throws ImportError.
LabelSet parseLabelsJson(std::string_view json_text, const std::string& source_name, const std::string& base_dir);
// The file's bytes, ride paths written relative to `base_dir` where possible.
QByteArray labelsJson(const LabelSet& set, const std::string& base_dir);

// Throws ImportError for an unreadable or a bad file.
LabelSet loadLabelsFile(const std::string& path);
// Writes atomically (temp file + rename); throws WriteError naming the path.
void saveLabelsFile(const std::string& path, const LabelSet& set);

// `ride_path` as the file beside `base_dir` stores it: relative when the two share a folder
// below the root, else absolute.
std::string storedRidePath(const std::string& ride_path, const std::string& base_dir);
// `path` made absolute against `base_dir` and cleaned.
std::string absoluteRidePath(const std::string& path, const std::string& base_dir);

// Now, as an event's timestamp ("2024-05-01T10:00:00Z").
std::string currentLabelTimestamp();

}  // namespace ridescope
