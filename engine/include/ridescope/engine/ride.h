#pragma once
// The ride model: a set of named channels, each on its own time base, with the metadata of
// the file it came from and a place for annotations and events.
//
// Class invariant of Channel: time_s() is strictly increasing and as long as values();
// values are in the unit unit() (SI for canonical channels, channels.md); NaN marks a
// sample without a value.

#include "ridescope/engine/channel_catalog.h"
#include "ridescope/engine/sample_vector.h"

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace ridescope {

// Many channels of one file share one clock; they share the vector too.
using TimeBase = std::shared_ptr<const SampleVector>;

class Channel {
 public:
  // Throws std::invalid_argument when the invariant does not hold.
  Channel(std::string name, std::string unit, TimeBase time_s, SampleVector values,
          ChannelGroup group, Interpolation interpolation);

  const std::string& name() const { return name_; }
  const std::string& unit() const { return unit_; }
  ChannelGroup group() const { return group_; }
  Interpolation interpolation() const { return interpolation_; }
  std::span<const double> time_s() const { return *time_; }
  const TimeBase& timeBase() const { return time_; }
  std::span<const double> values() const { return values_; }
  std::size_t size() const { return values_.size(); }

  // Labels of a categorical channel: value k means categories()[k]; empty otherwise.
  const std::vector<std::string>& categories() const { return categories_; }
  void setCategories(std::vector<std::string> labels) { categories_ = std::move(labels); }
  bool isCategorical() const { return !categories_.empty(); }

 private:
  std::string name_;
  std::string unit_;
  TimeBase time_;
  SampleVector values_;
  ChannelGroup group_;
  Interpolation interpolation_;
  std::vector<std::string> categories_;
};

struct RideMetadata {
  std::string source_path;    // the file as the user named it
  std::string source_sha256;  // lower-case hex of the file's bytes
  std::string format;         // "csv", …
  std::optional<std::string> start_time_utc;  // ISO 8601, when the file says
  std::string vehicle;        // vehicle name, when known
};

// Something a person or an estimator marks on a ride: a span of time (t_end_s == t_s for an
// instant) with a kind ("label", "impact", "note", …) and a free text.
struct Annotation {
  double t_s = 0.0;
  double t_end_s = 0.0;
  std::string kind;
  std::string text;
};

class Ride {
 public:
  RideMetadata metadata;
  std::vector<Annotation> annotations;

  // Adds a channel; throws std::invalid_argument if one of that name exists.
  void addChannel(Channel channel);
  const std::vector<Channel>& channels() const { return channels_; }
  const Channel* find(std::string_view name) const;
  bool has(std::string_view name) const { return find(name) != nullptr; }

  // The channels of `names` that this ride does not have (to name them in one message).
  std::vector<std::string> missing(std::span<const std::string_view> names) const;

  // Earliest and latest sample over all channels; 0 for an empty ride.
  double startTime_s() const;
  double endTime_s() const;

 private:
  std::vector<Channel> channels_;
};

}  // namespace ridescope
