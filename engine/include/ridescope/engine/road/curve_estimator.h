#pragma once
// Road curve estimator of section 3.3: curves from the banking angle of a lumped-mass
// motorcycle in steady cornering (Figure 3.1a).
//
//   κ = g tan|φ| / v²,   r_c = 1 / κ                                   (eq. 3.1–3.3)
//
// A curve starts when |φ| rises above `start_roll_deg` while v ≥ `min_speed_mps` (no
// banking while parking) and ends when |φ| falls below `end_roll_deg` or v below the speed
// threshold, or when the roll changes side (an S-bend is two curves). Meanwhile the
// running means v̄ and φ̄ and the timespan Δt = t1 − t0 are kept; at its end
//   r̄_c = v̄² / (g tan|φ̄|),   γ̄ = v̄ Δt / r̄_c                          (eq. 3.3, 3.4)
//   c = ∫ κ dx over the curve path l_c = x1 − x0                       (eq. 3.5)
// and the curve is kept when γ̄ > `min_mean_angle_deg` (60°: small curves and overtaking
// manoeuvres are dropped, section 3.3).
//
// Road curviness C (eq. 3.7): κ integrated over each l = 1 km of the distance travelled.
// On a straight the roll angle is only the rider's noise, and g tan|φ| / v² of a few tenths
// of a degree would add up over a kilometre; so κ enters C while the estimator is inside a
// curve (kept or dropped: a dropped curve is still curvature the vehicle went through) and
// is 0 elsewhere. The two-dimensional count of r̄_c against γ̄ (section 3.3) uses fixed bin
// edges so that the counts of many rides add up (fleet.md).
//
// Online: one sample in, the state updated; an ECU could run it.

#include <cstddef>
#include <optional>
#include <vector>

namespace ridescope::road {

struct CurveEstimatorTuning {
  // The vehicle must be faster than this for banking to count (section 3.3: "the vehicle
  // velocity must exceed a given threshold to omit the detection of banking during parking").
  double min_speed_mps = 5.0;
  // A curve starts above this |φ| and ends below `end_roll_deg` (hysteresis against the
  // rider's roll noise at the threshold).
  double start_roll_deg = 5.0;
  double end_roll_deg = 3.0;
  // Curves with a smaller mean curve angle γ̄ are dropped (section 3.3: > 60°).
  double min_mean_angle_deg = 60.0;
  // Scoring length of the road curviness C (eq. 3.7: l = 1 km).
  double scoring_length_m = 1000.0;
};

// One detected curve (profile.md `curves.events`, Table 3.4).
struct CurveEvent {
  int id = 0;                       // 1, 2, … in order of the kept curves (curve_id)
  std::size_t first_sample = 0;     // samples of the curve, [first, last]
  std::size_t last_sample = 0;
  double t_start_s = 0.0, t_end_s = 0.0;
  double x_start_m = 0.0, x_end_m = 0.0;
  double mean_speed_mps = 0.0;      // v̄
  double mean_roll_rad = 0.0;       // φ̄, signed as the `roll` channel: the sign tells the side
  double mean_radius_m = 0.0;       // r̄_c, eq. 3.3
  double mean_angle_rad = 0.0;      // γ̄, eq. 3.4
  double curviness_rad = 0.0;       // c, eq. 3.5
};

// The road curviness C of one scoring segment (eq. 3.7).
struct CurvinessSegment {
  double start_m = 0.0;
  double length_m = 0.0;            // l, shorter for the last, unfinished segment
  double curviness_rad = 0.0;       // C
};

// Fixed bin edges of the r̄_c–γ̄ count; values beyond the last edge go into the last bin.
struct RadiusAngleEdges {
  std::vector<double> radius_m{0, 25, 50, 75, 100, 150, 200, 300, 500, 1000};
  std::vector<double> angle_deg{60, 90, 120, 150, 180, 240, 300, 360};
};

// counts[i][j]: curves with radius in [radius_m[i], radius_m[i+1]) and angle in
// [angle_deg[j], angle_deg[j+1]); the last bins are open to the top.
struct RadiusAngleCounts {
  RadiusAngleEdges edges;
  std::vector<std::vector<double>> counts;
  explicit RadiusAngleCounts(RadiusAngleEdges e = {});
  void add(double radius_m, double angle_deg);
  double total() const;
};

struct CurveSample {
  double dt_s = 0.01;
  double v_mps = 0.0;
  double roll_rad = 0.0;
};

class CurveEstimator {
 public:
  explicit CurveEstimator(const CurveEstimatorTuning& tuning = {}, RadiusAngleEdges edges = {});

  // One sample in; returns the curve that ended with this sample, if one was kept.
  std::optional<CurveEvent> step(const CurveSample& s);
  // Closes a curve still open at the end of the ride and the last curviness segment.
  std::optional<CurveEvent> finish();

  bool in_curve() const { return in_curve_; }
  double curvature_per_m() const { return kappa_; }  // κ of the last sample (0 outside curves)
  const std::vector<CurveEvent>& curves() const { return curves_; }
  // Finished segments; after finish() also the last one.
  const std::vector<CurvinessSegment>& segments() const { return segments_; }
  const RadiusAngleCounts& counts() const { return counts_; }
  double distance_m() const { return x_; }
  const CurveEstimatorTuning& tuning() const { return tuning_; }

 private:
  std::optional<CurveEvent> endCurve();
  void accumulateSegment(double dx, double dc);

  CurveEstimatorTuning tuning_;
  RadiusAngleCounts counts_;
  std::vector<CurveEvent> curves_;
  std::vector<CurvinessSegment> segments_;
  std::size_t k_ = 0;      // index of the next sample
  double t_ = 0.0, x_ = 0.0, kappa_ = 0.0;
  bool in_curve_ = false, finished_ = false;
  // The open curve.
  CurveEvent open_;
  double side_ = 0.0;  // sign of the open curve's roll
  double duration_s_ = 0.0;
  double sum_v_ = 0.0, sum_roll_ = 0.0, c_ = 0.0;
  // The open scoring segment.
  double seg_start_m_ = 0.0, seg_c_ = 0.0;
};

// The whole ride at once, on the same estimator: the kept curves, the curve id of every
// sample (0 outside kept curves; profile.md `curve_id`), C per segment and the counts.
struct CurveAnalysis {
  std::vector<CurveEvent> curves;
  std::vector<int> curve_id;
  std::vector<CurvinessSegment> segments;
  RadiusAngleCounts counts;
};
CurveAnalysis estimateCurves(const std::vector<double>& t_s, const std::vector<double>& v_mps,
                             const std::vector<double>& roll_rad, const CurveEstimatorTuning& tuning = {});

}  // namespace ridescope::road
