#pragma once
// The rides open in the application, shared by the views. Rides are immutable once loaded;
// views hold them through shared pointers, so a view never sees half a ride.

#include "ridescope/engine/analysis.h"
#include "ridescope/engine/ride.h"
#include "ridescope/engine/vehicle.h"

#include <QList>
#include <QObject>
#include <QString>

#include <map>
#include <memory>
#include <vector>

namespace ridescope {

// What the analysis of a ride found beside its series (engine/analysis.h), for the views of
// the road and of the loads: the curves, hilliness and roughness summaries, and the vehicle
// and tuning it ran with (the Bode view draws that vehicle's transfer functions).
struct RideAnalysis {
  // Without `series`, `estimates` and `details`: the ride carries them as channels.
  AnalysisResult result;
  VehicleParameters vehicle;
  loads::LoadsConfig config;
};

struct OpenRide {
  int id = 0;
  QString name;  // what the views call it (the file's base name)
  std::shared_ptr<const Ride> ride;
  // Distance travelled along the ride's `v` channel (its own time base), for the distance
  // x-axis; empty when the ride has no `v`.
  std::vector<double> distance_t_s;
  std::vector<double> distance_m;
  // Set for a ride that came out of the analysis; nullptr for a ride as loaded.
  std::shared_ptr<const RideAnalysis> analysis;

  // Distance at time t (linear between samples, held beyond the ends); NaN without `v`.
  double distanceAt(double t_s) const;
};

class RideCollection : public QObject {
  Q_OBJECT
 public:
  using QObject::QObject;

  // Takes the ride in, computes its distance, and returns its id (ids are never reused).
  int add(std::shared_ptr<const Ride> ride, const QString& name,
          std::shared_ptr<const RideAnalysis> analysis = nullptr);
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
