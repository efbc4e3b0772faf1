#pragma once
// The rides open in the application, shared by the views. Rides are immutable once loaded;
// views hold them through shared pointers, so a view never sees half a ride.

#include "ridescope/engine/ride.h"

#include <QList>
#include <QObject>
#include <QString>

#include <map>
#include <memory>
#include <vector>

namespace ridescope {

struct OpenRide {
  int id = 0;
  QString name;  // what the views call it (the file's base name)
  std::shared_ptr<const Ride> ride;
  // Distance travelled along the ride's `v` channel (its own time base), for the distance
  // x-axis; empty when the ride has no `v`.
  std::vector<double> distance_t_s;
  std::vector<double> distance_m;

  // Distance at time t (linear between samples, held beyond the ends); NaN without `v`.
  double distanceAt(double t_s) const;
};

class RideCollection : public QObject {
  Q_OBJECT
 public:
  using QObject::QObject;

  // Takes the ride in, computes its distance, and returns its id (ids are never reused).
  int add(std::shared_ptr<const Ride> ride, const QString& name);
  void remove(int id);
  const OpenRide* find(int id) const;
  QList<int> ids() const;
  int count() const { return static_cast<int>(rides_.size()); }

 Q_SIGNALS:
  void rideAdded(int id);
  void rideRemoved(int id);

 private:
  std::map<int, OpenRide> rides_;
  int next_id_ = 1;
};

}  // namespace ridescope
