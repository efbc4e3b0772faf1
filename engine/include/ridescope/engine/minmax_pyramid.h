#pragma once
// Min-max decimation for drawing long traces: a pyramid of per-block minima and maxima
// (blocks of 8, 64, 512 … samples) built once per channel, so that a view of any range is
// reduced to a few points per pixel column without touching every sample, and a spike is
// never lost however far the view is zoomed out. A block that holds a gap (NaN) says so, and
// the reduced trace carries the gap on.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace ridescope {

class MinMaxPyramid {
 public:
  static constexpr std::size_t kFanOut = 8;

  MinMaxPyramid() = default;
  // The pyramid refers to `values`, which must outlive it and stay unchanged.
  explicit MinMaxPyramid(std::span<const double> values);

  std::size_t size() const { return values_.size(); }

  // One reduced point: the sample index where it lies and its value.
  struct Point {
    std::size_t index;
    double value;
  };

  // The samples [first, last) reduced to at most about 2·buckets + 2 points (4·buckets when
  // gaps are present): in each bucket its minimum and its maximum in the order they occur,
  // and a NaN point where the bucket holds a gap. Ranges of no more than 4·buckets samples
  // come back whole.
  std::vector<Point> reduce(std::size_t first, std::size_t last, std::size_t buckets) const;

 private:
  struct Block {
    double min;
    double max;
    std::uint32_t min_index;  // offset of the minimum inside the block's samples
    std::uint32_t max_index;
    bool has_gap;
  };
  struct Summary {
    double min;
    double max;
    std::size_t min_index;
    std::size_t max_index;
    bool has_gap;
    bool any;
  };
  void addRaw(std::size_t first, std::size_t last, Summary& s) const;
  void addBlocks(std::size_t level, std::size_t first_block, std::size_t last_block, Summary& s) const;
  Summary summarize(std::size_t first, std::size_t last) const;

  std::span<const double> values_;
  std::vector<std::vector<Block>> levels_;  // levels_[L] has blocks of kFanOut^(L+1) samples
};

}  // namespace ridescope
