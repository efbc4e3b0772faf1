#include "ridescope/engine/loads/rainflow.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace ridescope::loads {

BinGrid::BinGrid(std::size_t bins, double lower, double upper)
    : bins_(bins), lower_(lower), upper_(upper), width_(0.0), inverse_width_(0.0) {
  if (bins == 0) throw std::invalid_argument("rainflow: at least one bin");
  if (!std::isfinite(lower) || !std::isfinite(upper) || !(lower < upper)) {
    throw std::invalid_argument("rainflow: the bins need finite lower < upper");
  }
  width_ = (upper - lower) / static_cast<double>(bins);
  inverse_width_ = static_cast<double>(bins) / (upper - lower);
}

std::uint32_t BinGrid::bin(double value) const {
  const double k = (value - lower_) * inverse_width_;
  if (!(k > 0.0)) return 0;  // below lower (and NaN): the first bin
  const auto last = static_cast<std::uint32_t>(bins_ - 1);
  if (k >= static_cast<double>(last)) return last;
  return static_cast<std::uint32_t>(k);
}

TurningPointDetector::TurningPointDetector(double hysteresis) : hysteresis_(hysteresis) {
  if (!(hysteresis >= 0.0) || !std::isfinite(hysteresis)) {
    throw std::invalid_argument("rainflow: the hysteresis must be finite and >= 0");
  }
}

bool TurningPointDetector::pending(double& point) const {
  if (state_ != State::kRising && state_ != State::kFalling) return false;
  point = extreme_;
  return true;
}

std::string_view residueMethodName(ResidueMethod method) {
  switch (method) {
    case ResidueMethod::kIgnore: return "ignore";
    case ResidueMethod::kHalfCycles: return "half cycles";
    case ResidueMethod::kRepeated: return "repeated";
  }
  return "?";
}

FromToMatrix::FromToMatrix(const BinGrid& grid) : grid_(grid), counts_(grid.bins() * grid.bins(), 0.0) {}

FromToMatrix& FromToMatrix::operator+=(const FromToMatrix& other) {
  if (!(grid_ == other.grid_)) throw std::invalid_argument("rainflow: matrices of different bins cannot be added");
  for (std::size_t i = 0; i < counts_.size(); ++i) counts_[i] += other.counts_[i];
  return *this;
}

double FromToMatrix::total() const { return std::accumulate(counts_.begin(), counts_.end(), 0.0); }

RangeMeanMatrix rangeMeanMatrix(const FromToMatrix& matrix) {
  const std::size_t n = matrix.bins();
  RangeMeanMatrix out{matrix.grid(), std::vector<double>(n * (2 * n - 1), 0.0)};
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      const double c = matrix(i, j);
      if (c == 0.0) continue;
      const std::size_t r = i > j ? i - j : j - i;
      out.counts[r * out.meanClasses() + (i + j)] += c;
    }
  }
  return out;
}

LevelCrossings levelCrossings(const FromToMatrix& matrix) {
  const std::size_t n = matrix.bins();
  LevelCrossings out;
  out.levels.resize(n > 0 ? n - 1 : 0);
  out.upward.assign(out.levels.size(), 0.0);
  for (std::size_t k = 0; k < out.levels.size(); ++k) out.levels[k] = matrix.grid().boundary(k + 1);
  // A loop between bins a < b crosses the boundaries a+1..b: a difference array over k.
  std::vector<double> step(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      const double c = matrix(i, j);
      if (c == 0.0 || i == j) continue;
      step[std::min(i, j)] += c;  // boundary min+1 is index min
      step[std::max(i, j)] -= c;
    }
  }
  double running = 0.0;
  for (std::size_t k = 0; k < out.upward.size(); ++k) {
    running += step[k];
    out.upward[k] = running;
  }
  return out;
}

void FourPointStack::add(const TurningPoint& point, std::vector<Cycle>& closed) {
  residue_.push_back(point);
  std::size_t size = residue_.size();
  while (size >= 4) {
    TurningPoint* const p = residue_.data() + (size - 4);
    const std::uint32_t a = p[0].bin, b = p[1].bin, c = p[2].bin, d = p[3].bin;
    const std::uint32_t lo_bc = std::min(b, c), hi_bc = std::max(b, c);
    if (std::min(a, d) > lo_bc || hi_bc > std::max(a, d)) break;
    closed.push_back(Cycle{p[1].value, p[2].value, b, c, 1.0});
    p[1] = p[3];  // B and C leave the residue
    size -= 2;
    residue_.resize(size);
  }
}

RainflowCounter::RainflowCounter(const BinGrid& grid, double hysteresis)
    : detector_(hysteresis < 0.0 ? grid.width() : hysteresis), matrix_(grid), stack_(grid.bins()) {
  closed_.reserve(grid.bins() + 2);
}

RainflowCounter::RainflowCounter(const RainflowConfig& config)
    : RainflowCounter(BinGrid(config.bins, config.lower, config.upper), config.hysteresis) {}

void RainflowCounter::addTurningPoint(double value) {
  const BinGrid& g = matrix_.grid();
  if (!g.contains(value)) ++out_of_range_;
  ++turning_points_;
  const std::size_t before = closed_.size();
  stack_.add(TurningPoint{value, g.bin(value)}, closed_);
  for (std::size_t k = before; k < closed_.size(); ++k) matrix_.add(closed_[k]);
}

void RainflowCounter::pushedAfterFinish() { throw std::logic_error("rainflow: push() after finish()"); }

std::span<const Cycle> RainflowCounter::push(std::span<const double> samples) {
  closed_.clear();
  if (finished_) pushedAfterFinish();
  double point;
  for (const double sample : samples) {
    if (std::isfinite(sample) && detector_.push(sample, point)) addTurningPoint(point);
  }
  return closed_;
}

const std::vector<TurningPoint>& RainflowCounter::finish() {
  closed_.clear();
  if (!finished_) {
    finished_ = true;
    double point;
    if (detector_.pending(point)) addTurningPoint(point);
  }
  return stack_.residue();
}

std::vector<Cycle> residueCycles(std::span<const TurningPoint> residue, ResidueMethod method) {
  std::vector<Cycle> out;
  if (residue.size() < 2) return out;
  switch (method) {
    case ResidueMethod::kIgnore:
      break;
    case ResidueMethod::kHalfCycles:
      for (std::size_t k = 0; k + 1 < residue.size(); ++k) {
        out.push_back(Cycle{residue[k].value, residue[k + 1].value, residue[k].bin, residue[k + 1].bin, 0.5});
      }
      break;
    case ResidueMethod::kRepeated: {
      // Residue + residue. Where the two copies meet, a point through which the history
      // runs on in one direction is no turning point: the end of the first copy and the
      // start of the second are dropped until both turn.
      const auto turns = [](double before, double at, double after) { return (at - before) * (after - at) < 0.0; };
      std::size_t first_end = residue.size(), second_begin = 0;
      while (true) {
        if (first_end >= 2 && second_begin < residue.size() &&
            !turns(residue[first_end - 2].value, residue[first_end - 1].value, residue[second_begin].value)) {
          --first_end;
        } else if (first_end >= 1 && second_begin + 1 < residue.size() &&
                   !turns(residue[first_end - 1].value, residue[second_begin].value, residue[second_begin + 1].value)) {
          ++second_begin;
        } else {
          break;
        }
      }
      FourPointStack stack(residue.size());
      // The first copy closes nothing: any four neighbours of a residue were checked.
      for (std::size_t k = 0; k < first_end; ++k) stack.add(residue[k], out);
      for (std::size_t k = second_begin; k < residue.size(); ++k) stack.add(residue[k], out);
      break;
    }
  }
  return out;
}

RainflowResult rainflow(std::span<const double> samples, const RainflowConfig& config) {
  RainflowCounter counter(config);
  const std::span<const Cycle> during = counter.push(samples);
  RainflowResult result{std::vector<Cycle>(during.begin(), during.end()), {}, {}, FromToMatrix(counter.grid()), 0.0,
                        0, 0};
  result.residue = counter.finish();
  result.cycles.insert(result.cycles.end(), counter.closed().begin(), counter.closed().end());
  result.residue_cycles = residueCycles(result.residue, config.residue);
  result.matrix = counter.matrix();
  for (const Cycle& c : result.residue_cycles) result.matrix.add(c);
  result.hysteresis = counter.hysteresis();
  result.turning_points = counter.turningPoints();
  result.out_of_range = counter.outOfRange();
  return result;
}

}  // namespace ridescope::loads
