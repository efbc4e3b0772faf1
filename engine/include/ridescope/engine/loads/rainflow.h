#pragma once
// Rainflow counting by the four-point method of Clormann and Seeger (thesis section 2.3.5),
// sample by sample, as the wheel-force chain of Figure 2.8 runs it on the vehicle.
//
// The chain, in the thesis' order (section 2.4.3: "first discretises the signal levels of
// the load in n equidistant bins and subsequently counts the hysteresis loops"):
//  1. a turning-point detector with hysteresis: a reversal counts only once the signal has
//     moved back from the last extreme by at least `hysteresis` (default: one bin width, so
//     reversals smaller than a bin are discarded);
//  2. each turning point is put into one of n equidistant bins over [lower, upper], fixed in
//     advance so that the from-to matrices of many rides add up (profile.md, fleet.md);
//  3. the four-point rule on the binned turning points: with A, B, C, D the last four, the
//     loop B-C closes when min(A, D) <= min(B, C) and max(B, C) <= max(A, D); it is counted
//     once (from B to C) and B and C leave the residue.
// Comparing bins rather than raw values is what the thesis describes, and it is what the
// published reference (a-ma72/rainflow, 4-point method) does: its long series gives 640
// cycles that way.
//
// The hysteresis should be at least one bin width. A smaller one is allowed (0 counts every
// reversal), but then a loop can start and end in one bin: it is counted on the diagonal,
// and the values of the residue need no longer alternate where bins tie.
//
// Memory is bounded by the bins, not by the history: the residue holds at most about 2n
// turning points, so a counter runs in fixed memory on an ECU. Non-finite samples (gaps)
// are skipped.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace ridescope::loads {

inline constexpr std::size_t kDefaultBins = 100;  // Figure 2.15: n = 100

// n equidistant bins over [lower, upper]; bin k holds [lower + k·w, lower + (k+1)·w), the
// last one includes `upper`. Values outside are put into the first or last bin.
// Invariant: bins >= 1, lower < upper, both finite (checked; std::invalid_argument).
class BinGrid {
 public:
  BinGrid(std::size_t bins, double lower, double upper);

  std::size_t bins() const { return bins_; }
  double lower() const { return lower_; }
  double upper() const { return upper_; }
  double width() const { return width_; }
  std::uint32_t bin(double value) const;
  bool contains(double value) const { return value >= lower_ && value <= upper_; }
  double midpoint(std::uint32_t bin) const { return lower_ + (bin + 0.5) * width_; }
  // Boundary k (0..bins) at lower + k·w.
  double boundary(std::size_t k) const { return lower_ + static_cast<double>(k) * width_; }

  bool operator==(const BinGrid& other) const = default;

 private:
  std::size_t bins_;
  double lower_;
  double upper_;
  double width_;
  double inverse_width_;
};

struct TurningPoint {
  double value = 0.0;
  std::uint32_t bin = 0;
  bool operator==(const TurningPoint&) const = default;
};

// One counted hysteresis loop (or half of one, for a residue counted as half cycles).
struct Cycle {
  double from = 0.0;  // the turning point where the loop starts (B) …
  double to = 0.0;    // … and the one where it turns back (C)
  std::uint32_t from_bin = 0;
  std::uint32_t to_bin = 0;
  double count = 1.0;

  double range() const { return from < to ? to - from : from - to; }
  double mean() const { return 0.5 * (from + to); }
  double amplitude() const { return 0.5 * range(); }
  bool operator==(const Cycle&) const = default;
};

// Streaming turning points with hysteresis. push() returns true when `sample` confirms the
// previous extreme as a turning point (then `point` is set); the extreme still open is
// pending() and becomes the last turning point at the end of the history.
// The first turning point is the extreme opposite to the first move that exceeds the
// hysteresis, so a history starting at its minimum keeps its first sample.
class TurningPointDetector {
 public:
  explicit TurningPointDetector(double hysteresis);

  bool push(double sample, double& point);  // inline below: it runs for every sample
  // The open extreme, if any (after the first move of at least the hysteresis).
  bool pending(double& point) const;
  double hysteresis() const { return hysteresis_; }

 private:
  enum class State : std::uint8_t { kEmpty, kSearching, kRising, kFalling };
  double hysteresis_;
  State state_ = State::kEmpty;
  double low_ = 0.0;   // while searching: the band of the samples so far
  double high_ = 0.0;
  double extreme_ = 0.0;  // while rising or falling: the open extreme
};

// What becomes of the residue (the turning points no loop closed) at the end of a history.
enum class ResidueMethod : std::uint8_t {
  kIgnore,      // left out of the matrix (a-ma72 "NONE"; the reference's 640 cycles)
  kHalfCycles,  // each slope r_k → r_{k+1} counted as half a cycle (ASTM E1049 style)
  kRepeated,    // the residue followed by itself is counted again; the loops that close
                // in the second pass are the residue's cycles (DIN 45667 / a-ma72
                // "repeated", fatpack's concatenated residue)
};
// The default for durability work: a ride is extrapolated to a life by repeating it, and
// when a block is repeated its residue does close into full loops, the largest one from
// the global minimum to the global maximum. Ignoring the residue drops exactly that loop,
// the most damaging of all; half cycles count it half. "Repeated" gives the counts per
// block of the repeated history.
inline constexpr ResidueMethod kDefaultResidueMethod = ResidueMethod::kRepeated;

std::string_view residueMethodName(ResidueMethod method);

// The from-to matrix (Figure 2.15): rows the bin where a loop starts (From), columns the
// bin where it turns back (To); counts may be halves.
class FromToMatrix {
 public:
  explicit FromToMatrix(const BinGrid& grid);

  const BinGrid& grid() const { return grid_; }
  std::size_t bins() const { return grid_.bins(); }
  double operator()(std::size_t from, std::size_t to) const { return counts_[from * bins() + to]; }
  void add(std::uint32_t from_bin, std::uint32_t to_bin, double count) {
    counts_[from_bin * bins() + to_bin] += count;
  }
  void add(const Cycle& c) { add(c.from_bin, c.to_bin, c.count); }
  // Adds another matrix of the same grid (std::invalid_argument otherwise): how the fleet
  // merges rides.
  FromToMatrix& operator+=(const FromToMatrix& other);
  double total() const;
  std::span<const double> counts() const { return counts_; }  // row-major, from × to

 private:
  BinGrid grid_;
  std::vector<double> counts_;
};

// The range-mean matrix derived from the from-to matrix (section 2.3.5). Cell (i, j) of the
// from-to matrix has range |i − j|·w and mean lower + (i + j + 1)·w/2, so the range classes
// are r = 0..n−1 and the mean classes m = i + j = 0..2n−2 (half-bin steps); nothing is lost
// but the direction of the loop.
struct RangeMeanMatrix {
  BinGrid grid;
  std::vector<double> counts;  // row-major, range class × mean class: (n) × (2n − 1)
  std::size_t rangeClasses() const { return grid.bins(); }
  std::size_t meanClasses() const { return 2 * grid.bins() - 1; }
  double operator()(std::size_t r, std::size_t m) const { return counts[r * meanClasses() + m]; }
  double range(std::size_t r) const { return static_cast<double>(r) * grid.width(); }
  double mean(std::size_t m) const { return grid.lower() + 0.5 * static_cast<double>(m + 1) * grid.width(); }
};
RangeMeanMatrix rangeMeanMatrix(const FromToMatrix& matrix);

// Level crossings derived from the from-to matrix (section 2.3.5): a closed loop between
// bins a < b crosses each boundary between them once upwards (and once downwards).
// upward[k] counts the upward crossings of the inner boundary k + 1, at levels[k].
struct LevelCrossings {
  std::vector<double> levels;  // lower + (k + 1)·w, k = 0..n−2
  std::vector<double> upward;
};
LevelCrossings levelCrossings(const FromToMatrix& matrix);

struct RainflowConfig {
  std::size_t bins = kDefaultBins;
  double lower = 0.0;
  double upper = 1.0;
  double hysteresis = -1.0;  // negative: one bin width
  ResidueMethod residue = kDefaultResidueMethod;
};

// The four-point rule alone, on turning points already found: add() one at a time; the
// loops it closes are appended to `closed`. Used by RainflowCounter and for the residue.
class FourPointStack {
 public:
  explicit FourPointStack(std::size_t bins) { residue_.reserve(2 * bins + 4); }
  void add(const TurningPoint& point, std::vector<Cycle>& closed);
  const std::vector<TurningPoint>& residue() const { return residue_; }

 private:
  std::vector<TurningPoint> residue_;
};

// The online counter: the detector, the bins and the four-point rule. push() one sample at
// a time; the loops it closes are returned (and added to matrix()) at once. finish() ends
// the history and returns the residue; the loops closed by the last turning point are then
// in closed(). The matrix holds the closed loops only; residueCycles() gives the residue's.
class RainflowCounter {
 public:
  RainflowCounter(const BinGrid& grid, double hysteresis);
  explicit RainflowCounter(const RainflowConfig& config);

  std::span<const Cycle> push(double sample);                     // inline below
  std::span<const Cycle> push(std::span<const double> samples);  // all loops these close
  const std::vector<TurningPoint>& finish();

  std::span<const Cycle> closed() const { return closed_; }  // by the last push / finish
  const std::vector<TurningPoint>& residue() const { return stack_.residue(); }
  const FromToMatrix& matrix() const { return matrix_; }
  const BinGrid& grid() const { return matrix_.grid(); }
  double hysteresis() const { return detector_.hysteresis(); }
  std::size_t turningPoints() const { return turning_points_; }
  std::size_t outOfRange() const { return out_of_range_; }  // turning points put into an edge bin
  bool finished() const { return finished_; }

 private:
  void addTurningPoint(double value);
  [[noreturn]] static void pushedAfterFinish();

  TurningPointDetector detector_;
  FromToMatrix matrix_;
  FourPointStack stack_;
  std::vector<Cycle> closed_;
  std::size_t turning_points_ = 0;
  std::size_t out_of_range_ = 0;
  bool finished_ = false;
};

// The residue's contribution by `method`: none, half cycles of its slopes, or the loops that
// close when it is followed by itself (a FourPointStack over residue + residue; where the
// history runs on in one direction through the end of the first copy or the start of the
// second, those points are no turning points and are dropped, as fatpack's
// concatenate_reversals does).
std::vector<Cycle> residueCycles(std::span<const TurningPoint> residue, ResidueMethod method);

struct RainflowResult {
  std::vector<Cycle> cycles;          // closed loops, in the order they closed
  std::vector<TurningPoint> residue;  // the turning points left over, in time order
  std::vector<Cycle> residue_cycles;  // the residue by config.residue
  FromToMatrix matrix;                // cycles + residue_cycles
  double hysteresis = 0.0;
  std::size_t turning_points = 0;
  std::size_t out_of_range = 0;
};

// A whole history at once, through a RainflowCounter.
RainflowResult rainflow(std::span<const double> samples, const RainflowConfig& config);

// ---- inline: the per-sample path ----

inline bool TurningPointDetector::push(double sample, double& point) {
  switch (state_) {
    case State::kRising:
      if (sample > extreme_) {
        extreme_ = sample;
      } else if (sample < extreme_ && extreme_ - sample >= hysteresis_) {
        point = extreme_;
        extreme_ = sample;
        state_ = State::kFalling;
        return true;
      }
      return false;
    case State::kFalling:
      if (sample < extreme_) {
        extreme_ = sample;
      } else if (sample > extreme_ && sample - extreme_ >= hysteresis_) {
        point = extreme_;
        extreme_ = sample;
        state_ = State::kRising;
        return true;
      }
      return false;
    case State::kSearching:
      // Until the band of the samples so far spans the hysteresis, no direction is known.
      if (sample < low_) {
        low_ = sample;
        if (high_ - low_ >= hysteresis_) {
          point = high_;
          extreme_ = sample;
          state_ = State::kFalling;
          return true;
        }
      } else if (sample > high_) {
        high_ = sample;
        if (high_ - low_ >= hysteresis_) {
          point = low_;
          extreme_ = sample;
          state_ = State::kRising;
          return true;
        }
      }
      return false;
    case State::kEmpty:
      low_ = high_ = sample;
      state_ = State::kSearching;
      return false;
  }
  return false;
}

inline std::span<const Cycle> RainflowCounter::push(double sample) {
  closed_.clear();
  if (finished_) pushedAfterFinish();
  double point;
  if (std::isfinite(sample) && detector_.push(sample, point)) addTurningPoint(point);
  return closed_;
}

}  // namespace ridescope::loads
