#pragma once
// What the labelling tool offers a person to judge (section 4.5.3, the training set of
// Figure 4.10): the windows of a ride whose standardised features (eq. 4.8) exceed a
// service-load threshold, or that the current model flags as special events. Overlapping
// qualifying windows make one candidate, stood for by its strongest window (as the detector
// ranks an event's windows: the most severe class the model gives, then the largest
// x1 + x2); its peak is the time a label is given at.
//
// Without a model the features are standardised by the ride's own windows (most of a ride
// is service load, so a z-score says how unusual a window is); with one by the model's
// training set, the space its thresholds live in (Figure 4.14: x2 ≥ 2.21 for a special
// event).
//
// The windows come from the online extractor and detector (impact_detector.h), one hop
// apart, over ω_ft and s_ft carried onto a uniform time base.

#include "ridescope/engine/impact/impact_detector.h"
#include "ridescope/engine/ride.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace ridescope::impact {

// ω_ft and s_ft of a ride on a uniform time base over the span both channels cover.
struct SampledSignals {
  double sample_rate_hz = 100.0;
  std::vector<double> t_s, omega_ft_radps, s_ft_m;
  RideSignals view() const { return {sample_rate_hz, t_s, omega_ft_radps, s_ft_m}; }
};
// Throws std::invalid_argument naming the channel a ride lacks (or that is empty).
SampledSignals sampleImpactSignals(const Ride& ride, double sample_rate_hz = 100.0);

struct CandidateOptions {
  // A window qualifies when x1 or x2 reaches this z-score (standard deviations above the mean).
  double threshold_z = 2.0;
};

// A classified window: its features standardised, and the model's prediction (none
// without a model).
struct ReviewWindow {
  FeatureWindow window;
  Features x{};
  std::optional<Prediction> prediction;
};

struct LabelCandidate {
  std::size_t window = 0;  // the strongest window, into CandidateSearch::windows
  double t_s = 0.0;        // its peak
  double t_start_s = 0.0;  // its span
  double t_end_s = 0.0;
  bool above_threshold = false;  // some window of the candidate reaches the threshold
  bool flagged = false;          // the model classifies some window of it as special
  std::size_t windows = 0;       // qualifying windows merged
};

struct CandidateSearch {
  Standardisation standardisation;
  bool model_standardisation = false;  // the model's µ, σ (else the ride's own)
  std::vector<ReviewWindow> windows;   // every window of the ride, in time order
  std::vector<LabelCandidate> candidates;  // in time order
  // Why there are no windows (e.g. a ride shorter than a window, or features without spread).
  std::string problem;

  // The window whose peak lies nearest t_s, within `tolerance_s`; of several with that peak
  // (the windows holding one impact) the strongest, as a candidate's.
  const ReviewWindow* nearestPeak(double t_s, double tolerance_s) const;
};

// `model` may be null. Throws std::invalid_argument as detectImpacts() does.
CandidateSearch findLabelCandidates(const RideSignals& ride, const ImpactModel* model, const CandidateOptions& options = {},
                                    const ImpactTuning& tuning = {});

}  // namespace ridescope::impact
