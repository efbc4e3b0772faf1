#pragma once
// A virtual test ride simulated in a worker thread, handed over as an immutable ride with
// its GPS channels and ground truth. The ride's source is the scenario: its metadata name
// the scenario (source_path) and the sha256 of the scenario as simulated, the scenario file's
// JSON with its vehicle and seed (scenarioToJson; source_sha256). The simulator being
// deterministic, the same scenario gives the same ride and the same sha256, by which labels
// and workspaces recognise it.

#include "app/task.h"
#include "ridescope/engine/sim/simulation.h"

#include <memory>

namespace ridescope {

class SimulateTask : public Task {
  Q_OBJECT
 public:
  // The vehicle is the scenario's (a preset name, or a path relative to `scenario_dir`).
  SimulateTask(sim::Scenario scenario, QString scenario_dir, QObject* parent = nullptr);

  const sim::Scenario& scenario() const { return scenario_; }
  std::shared_ptr<const Ride> ride() const { return ride_; }
  const std::vector<sim::TruthEvent>& events() const { return events_; }

 protected:
  bool run(QString& error) override;

 private:
  sim::Scenario scenario_;
  QString scenario_dir_;
  std::shared_ptr<const Ride> ride_;
  std::vector<sim::TruthEvent> events_;
};

}  // namespace ridescope
