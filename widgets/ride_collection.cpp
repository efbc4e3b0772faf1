#include "widgets/ride_collection.h"

#include "ridescope/engine/resample.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ridescope {

double OpenRide::distanceAt(double t_s) const {
  if (distance_t_s.empty()) return std::numeric_limits<double>::quiet_NaN();
  if (t_s <= distance_t_s.front()) return distance_m.front();
  if (t_s >= distance_t_s.back()) return distance_m.back();
  const auto hi = std::upper_bound(distance_t_s.begin(), distance_t_s.end(), t_s);
  const auto i = static_cast<std::size_t>(hi - distance_t_s.begin());
  const double t0 = distance_t_s[i - 1];
  const double t1 = distance_t_s[i];
  return distance_m[i - 1] + (distance_m[i] - distance_m[i - 1]) * (t_s - t0) / (t1 - t0);
}

int RideCollection::add(std::shared_ptr<const Ride> ride, const QString& name,
                        std::shared_ptr<const RideAnalysis> analysis) {
  OpenRide open;
  open.id = next_id_++;
  open.name = name;
  open.ride = std::move(ride);
  open.analysis = std::move(analysis);
  if (const Channel* v = open.ride->find("v")) {
    open.distance_t_s.assign(v->time_s().begin(), v->time_s().end());
    open.distance_m = distanceTravelled_m(v->time_s(), v->values());
  }
  const int id = open.id;
  rides_.emplace(id, std::move(open));
  Q_EMIT rideAdded(id);
  return id;
}

void RideCollection::remove(int id) {
  if (rides_.erase(id) > 0) Q_EMIT rideRemoved(id);
}

const OpenRide* RideCollection::find(int id) const {
  const auto it = rides_.find(id);
  return it == rides_.end() ? nullptr : &it->second;
}

QList<int> RideCollection::ids() const {
  QList<int> out;
  for (const auto& [id, _] : rides_) out.append(id);
  return out;
}

}  // namespace ridescope
