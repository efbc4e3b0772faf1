#include "ridescope/engine/impact/label_candidates.h"

#include "ridescope/engine/resample.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ridescope::impact {
namespace {

const Channel& required(const Ride& ride, const char* name) {
  const Channel* c = ride.find(name);
  if (!c) throw std::invalid_argument(std::string("impact detection needs the channel ") + name);
  if (c->size() < 2) throw std::invalid_argument(std::string("impact detection: the channel ") + name + " is empty");
  return *c;
}

// How far a window reaches into the feature space (as the detector ranks an event's windows).
double strength(const Features& x) { return x[0] + x[1]; }

int severity(const ReviewWindow& w) { return w.prediction ? static_cast<int>(w.prediction->label) : 0; }

// The window that stands for a candidate: the most severe class the model gives, then the
// one reaching furthest; of equals the earliest.
bool stronger(const ReviewWindow& w, const ReviewWindow& than) {
  if (severity(w) != severity(than)) return severity(w) > severity(than);
  return strength(w.x) > strength(than.x);
}

}  // namespace

SampledSignals sampleImpactSignals(const Ride& ride, double sample_rate_hz) {
  const Channel& omega = required(ride, "omega_ft");
  const Channel& s = required(ride, "s_ft");
  const double t0 = std::max(omega.time_s().front(), s.time_s().front());
  const double t1 = std::min(omega.time_s().back(), s.time_s().back());
  SampledSignals out;
  out.sample_rate_hz = sample_rate_hz;
  if (!(t1 > t0)) return out;
  out.t_s = analysisTimes(t0, t1, sample_rate_hz);
  out.omega_ft_radps = resampleChannel(omega, out.t_s);
  out.s_ft_m = resampleChannel(s, out.t_s);
  return out;
}

const ReviewWindow* CandidateSearch::nearestPeak(double t_s, double tolerance_s) const {
  // Peaks are not sorted strictly with the windows, but they lie inside them: look among the
  // windows whose span reaches t_s ± tolerance.
  const auto first = std::lower_bound(windows.begin(), windows.end(), t_s - tolerance_s,
                                      [](const ReviewWindow& w, double t) { return w.window.t_end_s < t; });
  const ReviewWindow* best = nullptr;
  double best_d = tolerance_s;
  for (auto it = first; it != windows.end() && it->window.t_start_s <= t_s + tolerance_s; ++it) {
    const double d = std::abs(it->window.t_peak_s - t_s);
    // Windows that hold the same impact share its peak: the strongest of them stands for it.
    if (d < best_d || (d == best_d && (!best || stronger(*it, *best)))) {
      best = &*it;
      best_d = d;
    }
  }
  return best;
}

CandidateSearch findLabelCandidates(const RideSignals& ride, const ImpactModel* model, const CandidateOptions& options,
                                    const ImpactTuning& tuning) {
  ride.check();
  CandidateSearch out;
  if (model && model->classifier) {
    ImpactDetection detected = detectImpacts(*model, ride);
    out.standardisation = model->standardisation;
    out.model_standardisation = true;
    out.windows.reserve(detected.windows.size());
    for (const ImpactWindowResult& r : detected.windows) out.windows.push_back({r.window, r.x, r.prediction});
  } else {
    const std::vector<FeatureWindow> windows = featureWindows(ride, tuning);
    std::vector<RawFeatures> raw;
    raw.reserve(windows.size());
    for (const FeatureWindow& w : windows) raw.push_back(w.raw);
    try {
      out.standardisation = Standardisation::fit(raw);
    } catch (const std::invalid_argument& e) {
      out.problem = e.what();
      return out;
    }
    out.windows.reserve(windows.size());
    for (const FeatureWindow& w : windows) out.windows.push_back({w, out.standardisation.apply(w.raw), std::nullopt});
  }
  if (out.windows.empty()) {
    out.problem = "the ride is shorter than one window of the impact detection";
    return out;
  }

  // Qualifying windows whose spans overlap make one candidate.
  std::optional<LabelCandidate> open;
  double open_end = 0.0;
  for (std::size_t i = 0; i < out.windows.size(); ++i) {
    const ReviewWindow& w = out.windows[i];
    const bool above = w.x[0] >= options.threshold_z || w.x[1] >= options.threshold_z;
    const bool flagged = w.prediction && w.prediction->label != ImpactClass::Service;
    if (!above && !flagged) continue;
    if (open && w.window.t_start_s > open_end) {
      out.candidates.push_back(*open);
      open.reset();
    }
    if (!open) {
      open = LabelCandidate{};
      open->window = i;
    } else if (stronger(w, out.windows[open->window])) {
      open->window = i;
    }
    open->above_threshold = open->above_threshold || above;
    open->flagged = open->flagged || flagged;
    ++open->windows;
    open_end = w.window.t_end_s;
  }
  if (open) out.candidates.push_back(*open);
  for (LabelCandidate& c : out.candidates) {
    const FeatureWindow& w = out.windows[c.window].window;
    c.t_s = w.t_peak_s;
    c.t_start_s = w.t_start_s;
    c.t_end_s = w.t_end_s;
  }
  return out;
}

}  // namespace ridescope::impact
