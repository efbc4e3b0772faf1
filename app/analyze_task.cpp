#include "app/analyze_task.h"

#include "importers/bundled_impact_model.h"
#include "importers/import_error.h"
#include "importers/vehicle_file.h"

namespace ridescope {

Ride withEstimates(const Ride& ride, const AnalysisResult& result) {
  Ride out;
  out.metadata = ride.metadata;
  out.annotations = ride.annotations;
  for (const Channel& c : ride.channels()) out.addChannel(c);
  const TimeBase base = std::make_shared<const SampleVector>(toSamples(result.series.t_s));
  for (const auto* list : {&result.estimates, &result.details}) {
    for (const EstimatedSeries& e : *list) {
      if (out.has(e.name)) continue;  // a ride analysed before keeps its first estimates
      // The estimator's on/off flags, the road class and the curve id are held between
      // samples, like the gear.
      const bool flag = e.name == "mass_active" || e.name == "mass_converged" || e.name == "road_class" ||
                        e.name == "curve_id" || e.name == "impact";
      Channel channel(e.name, e.unit, base, toSamples(e.values), ChannelGroup::Derived,
                      flag ? Interpolation::Step : Interpolation::Linear);
      if (e.name == "impact") channel.setCategories({kImpactLabels.begin(), kImpactLabels.end()});
      out.addChannel(std::move(channel));
    }
  }
  return out;
}

AnalyzeTask::AnalyzeTask(std::shared_ptr<const Ride> ride, QString name, QString vehicle,
                         std::shared_ptr<const impact::ImpactModel> impact_model, QObject* parent)
    : Task(tr("Analysing %1").arg(name), parent),
      input_(std::move(ride)),
      vehicle_(std::move(vehicle)),
      impact_model_(std::move(impact_model)) {}

bool AnalyzeTask::run(QString& error) {
  try {
    AnalysisOptions options;
    // The vehicle and its estimators' tuning (vehicle.md): the file's `tuning` object.
    VehicleFile vehicle = loadVehicleFile(vehicle_.toStdString());
    options.vehicle = std::move(vehicle.vehicle);
    options.loads = vehicle.tuning;
    options.details = true;  // the views' slope band, mass pauses and force parts
    // The bundled impact model, as `ridescope analyze` without --model (docs/impacts.md).
    std::string model_note;
    try {
      options.impact_model = impact_model_ ? impact_model_ : bundledImpactModel();
    } catch (const ImportError& e) {
      model_note = std::string("impacts not detected: the bundled model cannot be read: ") + e.what();
    }
    AnalysisResult result = analyzeRide(*input_, options, [this](double fraction) { return setProgress(fraction); });
    if (!model_note.empty()) result.notes.push_back(model_note);
    notes_ = result.notes;
    if (result.estimates.empty()) {
      error = notes_.empty() ? tr("nothing could be estimated") : QString::fromStdString(notes_.front());
      return false;
    }
    result_ = std::make_shared<const Ride>(withEstimates(*input_, result));
    auto analysis = std::make_shared<RideAnalysis>();
    // The ride carries the series and the estimates as channels; the summaries stay here.
    result.series = {};
    result.estimates = {};
    result.details = {};
    analysis->result = std::move(result);
    analysis->vehicle = *options.vehicle;
    analysis->config = options.loads;
    analysis_ = std::move(analysis);
    return true;
  } catch (const AnalysisCanceled&) {
    return false;
  } catch (const MissingChannels& e) {
    error = QString::fromStdString(e.what());
    return false;
  } catch (const ImportError& e) {
    error = QString::fromStdString(e.what());
    return false;
  }
}

}  // namespace ridescope
