#pragma once
// The analysis of an open ride (engine/analysis.h) in a worker thread: the ride comes back
// with the estimates beside its own channels, as derived channels on the analysis time
// base, so that every view can show estimate and truth together.

#include "app/task.h"
#include "ridescope/engine/analysis.h"
#include "widgets/ride_collection.h"

#include <memory>

namespace ridescope {

class AnalyzeTask : public Task {
  Q_OBJECT
 public:
  // `vehicle` is a preset name or a vehicle file (importers/vehicle_file.h); `impact_model`
  // detects the special events (the bundled model when null).
  AnalyzeTask(std::shared_ptr<const Ride> ride, QString name, QString vehicle,
              std::shared_ptr<const impact::ImpactModel> impact_model = nullptr, QObject* parent = nullptr);

  std::shared_ptr<const Ride> ride() const { return result_; }
  // The summaries, vehicle and tuning of the analysis (series left out).
  std::shared_ptr<const RideAnalysis> analysis() const { return analysis_; }
  const std::vector<std::string>& notes() const { return notes_; }

 protected:
  bool run(QString& error) override;

 private:
  std::shared_ptr<const Ride> input_;
  QString vehicle_;
  std::shared_ptr<const impact::ImpactModel> impact_model_;
  std::shared_ptr<const Ride> result_;
  std::shared_ptr<const RideAnalysis> analysis_;
  std::vector<std::string> notes_;
};

// The ride with the analysis' estimates added as ChannelGroup::Derived channels.
Ride withEstimates(const Ride& ride, const AnalysisResult& result);

}  // namespace ridescope
