#include "importers/label_training.h"

#include "importers/ride_loader.h"
#include "ridescope/engine/impact/label_candidates.h"

#include <QString>

#include <stdexcept>

namespace ridescope {

std::array<std::size_t, impact::kImpactClassCount> LabelTrainingSet::classCounts() const {
  std::array<std::size_t, impact::kImpactClassCount> n{};
  for (const impact::LabelledWindow& w : windows) ++n[static_cast<std::size_t>(w.label)];
  return n;
}

std::shared_ptr<const Ride> loadLabelledRide(const LabelledRide& labelled) {
  LoadedRide loaded = loadRideFile(labelled.path);
  if (loaded.ride.metadata.source_sha256 != labelled.sha256) {
    throw ImportError(labelled.path, "changed since it was labelled (sha256 " + loaded.ride.metadata.source_sha256 +
                                         ", labelled " + labelled.sha256 + ")");
  }
  return std::make_shared<const Ride>(std::move(loaded.ride));
}

LabelTrainingSet trainingSetFromLabels(const LabelSet& set, const LabelTrainingOptions& options,
                                       const LabelledRideSource& source, const std::function<bool(double)>& progress) {
  LabelTrainingSet out;
  const LabelledRideSource read = source ? source : LabelledRideSource(loadLabelledRide);
  for (std::size_t r = 0; r < set.rides.size(); ++r) {
    if (progress && !progress(static_cast<double>(r) / static_cast<double>(set.rides.size()))) throw ImportCanceled();
    const LabelledRide& labelled = set.rides[r];
    if (labelled.events.empty()) continue;
    std::shared_ptr<const Ride> ride;
    impact::SampledSignals signals;
    try {
      ride = read(labelled);
      signals = impact::sampleImpactSignals(*ride, options.sample_rate_hz);
    } catch (const ImportError& e) {
      out.notes.push_back(e.what());
      continue;
    } catch (const std::invalid_argument& e) {
      out.notes.push_back(labelled.path + ": " + e.what());
      continue;
    }

    std::vector<impact::LabelledTime> times;
    for (const ImpactLabel& e : labelled.events) times.push_back({e.t_s, e.label});
    impact::TrainingWindowOptions windows;
    windows.search_s = options.search_s;
    windows.service_windows = options.service_windows;
    windows.clearance_s = options.clearance_s;
    if (options.service_windows && options.exclude_unlabelled_candidates) {
      const impact::CandidateSearch candidates = impact::findLabelCandidates(
          signals.view(), nullptr, {options.candidate_threshold_z}, options.tuning);
      for (const impact::LabelCandidate& c : candidates.candidates) {
        if (!labelled.near(c.t_s, 0.5 * options.tuning.window_s)) windows.exclude.emplace_back(c.t_start_s, c.t_end_s);
      }
    }
    const std::vector<impact::LabelledWindow> found =
        impact::trainingWindows(signals.view(), times, windows, options.tuning);
    std::vector<bool> used(times.size(), false);
    for (const impact::LabelledWindow& w : found) {
      if (w.source != impact::kServiceWindow && w.source < used.size()) used[w.source] = true;
      out.windows.push_back(w);
      out.ride.push_back(r);
    }
    for (std::size_t i = 0; i < used.size(); ++i) {
      if (used[i]) {
        ++out.labels_used;
      } else {
        out.notes.push_back(labelled.path + ": the label at " + QString::number(times[i].t_s, 'g', 12).toStdString() +
                            " s has no whole window (too near the ride's ends or a gap)");
      }
    }
  }
  if (progress) progress(1.0);
  return out;
}

}  // namespace ridescope
