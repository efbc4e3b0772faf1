#include "ridescope/engine/ride.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ridescope {

Channel::Channel(std::string name, std::string unit, TimeBase time_s, SampleVector values,
                 ChannelGroup group, Interpolation interpolation)
    : name_(std::move(name)),
      unit_(std::move(unit)),
      time_(std::move(time_s)),
      values_(std::move(values)),
      group_(group),
      interpolation_(interpolation) {
  if (!time_) throw std::invalid_argument("channel '" + name_ + "' has no time base");
  if (time_->size() != values_.size()) {
    throw std::invalid_argument("channel '" + name_ + "': " + std::to_string(values_.size()) +
                                " values on " + std::to_string(time_->size()) + " time stamps");
  }
  const auto bad = std::adjacent_find(time_->begin(), time_->end(),
                                      [](double a, double b) { return !(b > a); });
  if (bad != time_->end()) {
    throw std::invalid_argument("channel '" + name_ + "': time is not strictly increasing at index " +
                                std::to_string(bad - time_->begin() + 1));
  }
}

void Ride::addChannel(Channel channel) {
  if (has(channel.name())) throw std::invalid_argument("duplicate channel '" + channel.name() + "'");
  channels_.push_back(std::move(channel));
}

const Channel* Ride::find(std::string_view name) const {
  const auto it = std::find_if(channels_.begin(), channels_.end(),
                               [name](const Channel& c) { return c.name() == name; });
  return it == channels_.end() ? nullptr : &*it;
}

std::vector<std::string> Ride::missing(std::span<const std::string_view> names) const {
  std::vector<std::string> out;
  for (std::string_view n : names) {
    if (!has(n)) out.emplace_back(n);
  }
  return out;
}

double Ride::startTime_s() const {
  double t = std::numeric_limits<double>::infinity();
  for (const Channel& c : channels_) {
    if (c.size() > 0) t = std::min(t, c.time_s().front());
  }
  return std::isfinite(t) ? t : 0.0;
}

double Ride::endTime_s() const {
  double t = -std::numeric_limits<double>::infinity();
  for (const Channel& c : channels_) {
    if (c.size() > 0) t = std::max(t, c.time_s().back());
  }
  return std::isfinite(t) ? t : 0.0;
}

}  // namespace ridescope
