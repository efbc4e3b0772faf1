#pragma once
// Impact detection of section 4.5: features of a sliding window on the front wheel's
// angular velocity ω_ft and the front suspension travel s_ft, standardised by eq. 4.8 and
// classified online into service loads, mild and severe special events.
//
//   α = dω_ft/dt (eq. 4.7),  ṡ_ft = ds_ft/dt         numerical time derivatives
//   peak-to-peak of α and of ṡ_ft over Δt_buf = 1 s   (section 4.5.2)
//   x1 = (α_pp − µ_α) / σ_α,  x2 = (ṡ_pp − µ_ṡ) / σ_ṡ  (eq. 4.8; µ, σ of the training set)
//
// Online: one sample in, the state updated (monotonic queues keep the window's extremes in
// O(1) a sample; no allocation after construction). Every hop a window is complete and
// classified; neighbouring windows classified as one special event merge into one event
// at its peak.
//
// The derivatives are backward differences at the nominal sample interval Δt = 1 / f_s,
//   α_k = (ω_k − ω_{k−1}) / Δt,   ṡ_k = (s_k − s_{k−1}) / Δt,
// each the slope over [t_{k−1}, t_k] (the derivative at the interval's middle; for a sine of
// frequency f its amplitude is sin(π f Δt) / (π f Δt) of the true one: −0.016 % at 1 Hz,
// −0.4 % at 5 Hz and 100 Hz). A window is the N = round(Δt_buf f_s) differences of the raw
// samples k−N … k, so it spans t_{k−N} … t_k, exactly Δt_buf.

#include "ridescope/engine/impact/classifier.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace ridescope::impact {

struct ImpactTuning {
  double window_s = 1.0;   // Δt_buf (section 4.5.2)
  double hop_s = 0.1;      // a window is classified every hop
  // Windows classified as special events whose spans overlap or lie at most this far apart
  // merge into one event. Two hops: a NaN sample drops the windows holding it, which leaves
  // up to two hops between the last window before it and the first after it, and an impact
  // around a dropout stays one event.
  double merge_gap_s = 0.2;
};

// The window's features before standardisation.
struct RawFeatures {
  double alpha_pp_radps2 = 0.0;  // peak-to-peak of the angular wheel acceleration
  double sdot_pp_mps = 0.0;      // peak-to-peak of the suspension travel velocity
};

struct FeatureWindow {
  double t_start_s = 0.0;
  double t_end_s = 0.0;
  double t_peak_s = 0.0;  // where |ṡ_ft − mean| is largest in the window: the event's time
  RawFeatures raw;
  // Raw sample indices (counted from the first step() after construction or reset()): the
  // window spans samples first_sample … last_sample; peak_sample is the later sample of the
  // difference at t_peak_s.
  std::size_t first_sample = 0;
  std::size_t last_sample = 0;
  std::size_t peak_sample = 0;
};

// eq. 4.8's µ and σ, one pair per feature, from the training set's raw features.
struct Standardisation {
  std::array<double, 2> mean{0.0, 0.0};
  std::array<double, 2> stddev{1.0, 1.0};
  Features apply(const RawFeatures& raw) const;
  // The inverse of apply(): the raw features of standardised ones (for thresholds).
  RawFeatures unapply(const Features& x) const;
  // Mean and sample standard deviation (n − 1) of each feature (MATLAB's zscore). Throws
  // std::invalid_argument for fewer than two windows, a non-finite value or a feature
  // without spread.
  static Standardisation fit(const std::vector<RawFeatures>& raw);
};

// What a model file holds: the feature settings, the standardisation and the classifier.
struct ImpactModel {
  ImpactTuning tuning;
  Standardisation standardisation;
  std::shared_ptr<const Classifier> classifier;
};

// Throws std::invalid_argument for a sample rate, window or hop that cannot be used
// (non-positive, or a window shorter than two samples).
class ImpactFeatureExtractor {
 public:
  ImpactFeatureExtractor(double sample_rate_hz, const ImpactTuning& tuning = {});
  // One sample. Returns true when a window is complete (every hop once the buffer is
  // full); window() then holds it. A NaN input invalidates the windows that contain it:
  // their step() returns false (the hop's rhythm is kept, the windows are skipped).
  bool step(double t_s, double omega_ft_radps, double s_ft_m);
  const FeatureWindow& window() const;
  void reset();

  std::size_t windowSamples() const { return n_; }  // N differences a window
  std::size_t hopSamples() const { return hop_; }
  double sampleRate_hz() const { return rate_hz_; }
  // Samples stepped since construction or reset().
  std::size_t samples() const { return samples_; }

 private:
  // The extreme of the last N differences: a monotonic queue in a fixed ring (values
  // decreasing from the front for the maximum, increasing for the minimum).
  class ExtremeQueue {
   public:
    ExtremeQueue(std::size_t capacity, bool maximum);
    void push(std::uint64_t index, double value);
    void expire(std::uint64_t oldest_kept);
    void clear() { head_ = size_ = 0; }
    bool empty() const { return size_ == 0; }
    double value() const { return value_[head_]; }
    std::uint64_t index() const { return index_[head_]; }

   private:
    std::vector<std::uint64_t> index_;
    std::vector<double> value_;
    std::size_t head_ = 0, size_ = 0;
    bool maximum_;
  };

  double rate_hz_;
  double dt_s_;
  std::size_t n_;    // differences per window
  std::size_t hop_;  // samples per hop
  std::vector<double> time_ring_;   // t of the last N + 1 raw samples, by sample index
  std::vector<double> sdot_ring_;   // the last N differences ṡ (NaN stored as 0)
  ExtremeQueue alpha_max_, alpha_min_, sdot_max_, sdot_min_;
  double sdot_sum_ = 0.0;           // of the finite differences in the window
  std::size_t samples_ = 0;         // raw samples seen
  std::size_t time_pos_ = 0;        // samples_ − 1 mod N + 1: the newest sample's slot
  std::size_t sdot_pos_ = 0;        // samples_ − 1 mod N: the newest difference's slot
  std::size_t hop_phase_ = 0;       // windows complete since the first, mod the hop
  std::uint64_t last_invalid_ = 0;  // the newest invalid difference (they count from 1; 0: none)
  double prev_omega_ = 0.0, prev_s_ = 0.0;
  FeatureWindow window_;
};

struct ImpactWindowResult {
  FeatureWindow window;
  Features x{};
  Prediction prediction;
};

struct ImpactEvent {
  double t_s = 0.0;  // the peak of the strongest window of the event
  double t_start_s = 0.0;  // the union of its special windows' spans
  double t_end_s = 0.0;
  ImpactClass label = ImpactClass::Mild;  // the most severe class among its windows
  Features x{};                           // of that strongest window
  double confidence = 0.0;
  RawFeatures raw;                        // of that strongest window
  // The span all its special windows share: where the impact that made them special lies.
  // When they share none (several impacts merged), the strongest window's peak sample.
  double core_start_s = 0.0;
  double core_end_s = 0.0;
  std::size_t windows = 0;  // special windows merged
};

// Throws std::invalid_argument for a model without a classifier, and as the extractor.
class ImpactDetector {
 public:
  ImpactDetector(const ImpactModel& model, double sample_rate_hz);
  // One sample; returns the window result when a window was classified.
  std::optional<ImpactWindowResult> step(double t_s, double omega_ft_radps, double s_ft_m);
  // Closes an open event at the end of the ride.
  void finish();
  // Events closed so far, in time order.
  const std::vector<ImpactEvent>& events() const;
  void reset();

 private:
  void close();

  ImpactModel model_;
  ImpactFeatureExtractor extractor_;
  std::optional<ImpactEvent> open_;
  double open_core_end_s_ = 0.0;  // the event's smallest window end so far
  double open_core_start_s_ = 0.0;
  std::vector<ImpactEvent> events_;
};

// ---- batch views (the same online code over a whole sampled ride) ----

// ω_ft and s_ft of a ride on a uniform time base (SampledRide's columns), of equal length.
struct RideSignals {
  double sample_rate_hz = 100.0;
  std::span<const double> t_s;
  std::span<const double> omega_ft_radps;
  std::span<const double> s_ft_m;
  // Throws std::invalid_argument naming the lengths when the three differ.
  void check() const;
};

// Every hop's window of the ride (raw features; windows holding a NaN left out).
std::vector<FeatureWindow> featureWindows(const RideSignals& ride, const ImpactTuning& tuning = {});

// The detector run over a ride: every classified window (the candidates, each with its
// features and prediction) and the merged events. What the labelling tool's review queue
// and the analysis read.
struct ImpactDetection {
  std::vector<ImpactWindowResult> windows;
  std::vector<ImpactEvent> events;
};
ImpactDetection detectImpacts(const ImpactModel& model, const RideSignals& ride);

// A time the user (or the simulator's truth) marked as a special event or a service load.
struct LabelledTime {
  double t_s = 0.0;
  ImpactClass label = ImpactClass::Mild;
};

struct LabelledWindow {
  FeatureWindow window;
  ImpactClass label = ImpactClass::Service;
  // Index into the labelled times; kServiceWindow for a service window of the ride.
  std::size_t source = 0;
};
inline constexpr std::size_t kServiceWindow = static_cast<std::size_t>(-1);

struct TrainingWindowOptions {
  // The peak is looked for within ±search_s of a labelled time: the sample of the largest
  // |ṡ_ft − mean| there (the mark need not hit the impact to the sample).
  double search_s = 0.5;
  // Also the ride's non-overlapping Δt_buf windows (from its first sample on) that keep
  // `clearance_s` from every labelled time and every span in `exclude`, labelled service
  // (section 4.5.3: the test tracks' windows as service loads).
  bool service_windows = true;
  double clearance_s = 1.0;
  std::vector<std::pair<double, double>> exclude;  // [t_start, t_end] spans, seconds
};

// The training observations of one ride (section 4.5.3): for each labelled time the window
// centred on its peak (Δt_buf wide, first … last sample of N differences around the peak
// difference), labelled as marked, then the service windows. A labelled time too close to
// the ride's ends for a whole window, or whose window holds a NaN, gives none (the
// `source` of the others tells which). Throws std::invalid_argument when the signals
// differ in length or the tuning cannot be used.
std::vector<LabelledWindow> trainingWindows(const RideSignals& ride, const std::vector<LabelledTime>& labels,
                                            const TrainingWindowOptions& options = {},
                                            const ImpactTuning& tuning = {});

// The raw features of labelled windows as a training set once standardised: the
// Standardisation fitted on their raw features, and the set.
struct StandardisedSet {
  Standardisation standardisation;
  TrainingSet set;
};
StandardisedSet standardise(const std::vector<LabelledWindow>& windows);

// The model a classifier trained on the windows makes (Standardisation::fit, then fit()).
ImpactModel trainModel(const std::vector<LabelledWindow>& windows, ClassifierKind kind = ClassifierKind::DecisionTree,
                       const ClassifierOptions& options = {}, const ImpactTuning& tuning = {});

}  // namespace ridescope::impact
