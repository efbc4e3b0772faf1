#include "ridescope/engine/impact/impact_detector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ridescope::impact {
namespace {

int severity(ImpactClass c) { return static_cast<int>(c); }

// The window that should stand for an event: the most severe class, then the one reaching
// furthest into the feature space (x1 + x2, both standardised).
bool stronger(ImpactClass label, const Features& x, const ImpactEvent& than) {
  if (severity(label) != severity(than.label)) return severity(label) > severity(than.label);
  return x[0] + x[1] > than.x[0] + than.x[1];
}

}  // namespace

// ---- the detector ----

ImpactDetector::ImpactDetector(const ImpactModel& model, double sample_rate_hz)
    : model_(model), extractor_(sample_rate_hz, model.tuning) {
  if (!model_.classifier) throw std::invalid_argument("impact detection: the model has no classifier");
  events_.reserve(64);
}

const std::vector<ImpactEvent>& ImpactDetector::events() const { return events_; }

void ImpactDetector::reset() {
  extractor_.reset();
  open_.reset();
  events_.clear();
}

void ImpactDetector::close() {
  if (!open_) return;
  ImpactEvent& e = *open_;
  if (open_core_start_s_ <= open_core_end_s_) {
    e.core_start_s = open_core_start_s_;
    e.core_end_s = open_core_end_s_;
  } else {
    const double half = 0.5 / extractor_.sampleRate_hz();
    e.core_start_s = e.t_s - half;
    e.core_end_s = e.t_s + half;
  }
  events_.push_back(e);
  open_.reset();
}

void ImpactDetector::finish() { close(); }

std::optional<ImpactWindowResult> ImpactDetector::step(double t_s, double omega_ft_radps, double s_ft_m) {
  if (!extractor_.step(t_s, omega_ft_radps, s_ft_m)) return std::nullopt;
  ImpactWindowResult r;
  r.window = extractor_.window();
  r.x = model_.standardisation.apply(r.window.raw);
  r.prediction = model_.classifier->predict(r.x);
  const FeatureWindow& w = r.window;
  // Half a sample of slack: window times are sample times, sums of rounded steps.
  const double slack = 0.5 / extractor_.sampleRate_hz();
  if (open_ && w.t_start_s > open_->t_end_s + model_.tuning.merge_gap_s + slack) close();
  if (r.prediction.label != ImpactClass::Service) {
    if (!open_) {
      ImpactEvent e;
      e.t_s = w.t_peak_s;
      e.t_start_s = w.t_start_s;
      e.t_end_s = w.t_end_s;
      e.label = r.prediction.label;
      e.x = r.x;
      e.raw = w.raw;
      e.confidence = r.prediction.confidence();
      e.windows = 1;
      open_ = e;
      open_core_start_s_ = w.t_start_s;
      open_core_end_s_ = w.t_end_s;
    } else {
      ImpactEvent& e = *open_;
      e.t_end_s = std::max(e.t_end_s, w.t_end_s);
      open_core_start_s_ = std::max(open_core_start_s_, w.t_start_s);
      open_core_end_s_ = std::min(open_core_end_s_, w.t_end_s);
      ++e.windows;
      if (stronger(r.prediction.label, r.x, e)) {
        e.t_s = w.t_peak_s;
        e.label = r.prediction.label;
        e.x = r.x;
        e.raw = w.raw;
        e.confidence = r.prediction.confidence();
      }
    }
  }
  return r;
}

ImpactDetection detectImpacts(const ImpactModel& model, const RideSignals& ride) {
  ride.check();
  ImpactDetector d(model, ride.sample_rate_hz);
  ImpactDetection out;
  for (std::size_t k = 0; k < ride.t_s.size(); ++k) {
    if (auto r = d.step(ride.t_s[k], ride.omega_ft_radps[k], ride.s_ft_m[k])) out.windows.push_back(*r);
  }
  d.finish();
  out.events = d.events();
  return out;
}

ImpactModel trainModel(const std::vector<LabelledWindow>& windows, ClassifierKind kind, const ClassifierOptions& options,
                       const ImpactTuning& tuning) {
  StandardisedSet s = standardise(windows);
  std::unique_ptr<Classifier> c = makeClassifier(kind, options);
  c->fit(s.set);
  ImpactModel model;
  model.tuning = tuning;
  model.standardisation = s.standardisation;
  model.classifier = std::move(c);
  return model;
}

}  // namespace ridescope::impact
