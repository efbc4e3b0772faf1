#pragma once
// The training set of section 4.5.3 from a label set (labels_file.h): every labelled ride
// read from its file (refused when its bytes are no longer the labelled ones), ω_ft and s_ft
// carried onto the 100 Hz base, and the engine's training windows (impact_detector.h,
// trainingWindows) at the labelled times, with the ride's other windows as service loads
// (the thesis labelled its test tracks' windows so) except where a candidate that nobody
// labelled lies: a window that looks like an event is not made a service load unseen.

#include "importers/import_error.h"
#include "importers/labels_file.h"
#include "ridescope/engine/impact/impact_detector.h"
#include "ridescope/engine/ride.h"

#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace ridescope {

struct LabelTrainingOptions {
  impact::ImpactTuning tuning;
  double sample_rate_hz = 100.0;
  double search_s = 0.5;  // a labelled time finds its peak within ± this (TrainingWindowOptions)
  // The labelled rides' other Δt_buf windows as service loads, `clearance_s` from every label.
  bool service_windows = true;
  double clearance_s = 1.0;
  // … and clear of the candidates above this z-score (label_candidates.h) left unlabelled.
  bool exclude_unlabelled_candidates = true;
  double candidate_threshold_z = 2.0;
};

struct LabelTrainingSet {
  std::vector<impact::LabelledWindow> windows;
  std::vector<std::size_t> ride;  // per window, the index into LabelSet::rides
  std::size_t labels_used = 0;    // labelled events that gave a window
  std::vector<std::string> notes; // rides and labels left out, and why ("FILE: …")

  std::array<std::size_t, impact::kImpactClassCount> classCounts() const;
};

// The ride of a labelled ride; throws ImportError (e.g. for a file that has changed).
using LabelledRideSource = std::function<std::shared_ptr<const Ride>(const LabelledRide&)>;
// Reads the file and checks that its sha256 is the labelled one.
std::shared_ptr<const Ride> loadLabelledRide(const LabelledRide& ride);

// `source` defaults to loadLabelledRide. `progress(fraction)` returning false cancels
// (ImportCanceled). Rides that cannot be read are left out with a note.
LabelTrainingSet trainingSetFromLabels(const LabelSet& set, const LabelTrainingOptions& options = {},
                                       const LabelledRideSource& source = {},
                                       const std::function<bool(double)>& progress = {});

}  // namespace ridescope
