#include "ridescope/engine/minmax_pyramid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ridescope {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

MinMaxPyramid::MinMaxPyramid(std::span<const double> values) : values_(values) {
  // Level 0 from the samples.
  std::size_t block = kFanOut;
  if (values_.size() < block) return;
  {
    std::vector<Block> level(values_.size() / block);
    for (std::size_t b = 0; b < level.size(); ++b) {
      Block out{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), 0, 0,
                false};
      for (std::size_t i = 0; i < block; ++i) {
        const double y = values_[b * block + i];
        if (std::isnan(y)) {
          out.has_gap = true;
          continue;
        }
        if (y < out.min) out.min = y, out.min_index = static_cast<std::uint32_t>(i);
        if (y > out.max) out.max = y, out.max_index = static_cast<std::uint32_t>(i);
      }
      level[b] = out;
    }
    levels_.push_back(std::move(level));
  }
  // Each further level from the one below.
  while (levels_.back().size() >= kFanOut) {
    const std::vector<Block>& below = levels_.back();
    const std::size_t below_block = block;
    block *= kFanOut;
    std::vector<Block> level(below.size() / kFanOut);
    for (std::size_t b = 0; b < level.size(); ++b) {
      Block out{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), 0, 0,
                false};
      for (std::size_t i = 0; i < kFanOut; ++i) {
        const Block& in = below[b * kFanOut + i];
        out.has_gap = out.has_gap || in.has_gap;
        const auto offset = static_cast<std::uint32_t>(i * below_block);
        if (in.min < out.min) out.min = in.min, out.min_index = offset + in.min_index;
        if (in.max > out.max) out.max = in.max, out.max_index = offset + in.max_index;
      }
      level[b] = out;
    }
    levels_.push_back(std::move(level));
  }
}

void MinMaxPyramid::addRaw(std::size_t first, std::size_t last, Summary& s) const {
  for (std::size_t i = first; i < last; ++i) {
    const double y = values_[i];
    if (std::isnan(y)) {
      s.has_gap = true;
      continue;
    }
    if (!s.any || y < s.min) s.min = y, s.min_index = i;
    if (!s.any || y > s.max) s.max = y, s.max_index = i;
    s.any = true;
  }
}

void MinMaxPyramid::addBlocks(std::size_t level, std::size_t first_block, std::size_t last_block,
                              Summary& s) const {
  std::size_t block = kFanOut;
  for (std::size_t l = 0; l < level; ++l) block *= kFanOut;
  for (std::size_t b = first_block; b < last_block; ++b) {
    const Block& in = levels_[level][b];
    s.has_gap = s.has_gap || in.has_gap;
    if (!(in.min <= in.max)) continue;  // a block of gaps only
    if (!s.any || in.min < s.min) s.min = in.min, s.min_index = b * block + in.min_index;
    if (!s.any || in.max > s.max) s.max = in.max, s.max_index = b * block + in.max_index;
    s.any = true;
  }
}

MinMaxPyramid::Summary MinMaxPyramid::summarize(std::size_t first, std::size_t last) const {
  Summary s{0.0, 0.0, 0, 0, false, false};
  // Cover [first, last) with the coarsest whole blocks that fit, finer ones at the edges.
  struct Span {
    std::size_t first, last;
  };
  std::size_t level = levels_.size();
  // Walk down the levels: at each, take the whole blocks inside the left and right remainders.
  Span left{first, first};   // remainder on the left, still to cover at finer levels
  Span right{last, last};    // remainder on the right
  bool middle_done = false;
  while (level-- > 0) {
    std::size_t block = kFanOut;
    for (std::size_t l = 0; l < level; ++l) block *= kFanOut;
    if (!middle_done) {
      const std::size_t fb = (first + block - 1) / block;
      const std::size_t lb = last / block;
      if (fb < lb) {
        addBlocks(level, fb, lb, s);
        left = {first, fb * block};
        right = {lb * block, last};
        middle_done = true;
      }
      continue;
    }
    // Left remainder: whole blocks at its right end.
    {
      const std::size_t fb = (left.first + block - 1) / block;
      const std::size_t lb = left.last / block;
      if (fb < lb) {
        addBlocks(level, fb, lb, s);
        left.last = fb * block;
      }
    }
    // Right remainder: whole blocks at its left end.
    {
      const std::size_t fb = (right.first + block - 1) / block;
      const std::size_t lb = right.last / block;
      if (fb < lb) {
        addBlocks(level, fb, lb, s);
        right.first = lb * block;
      }
    }
  }
  if (!middle_done) {
    addRaw(first, last, s);
  } else {
    addRaw(left.first, left.last, s);
    addRaw(right.first, right.last, s);
  }
  return s;
}

std::vector<MinMaxPyramid::Point> MinMaxPyramid::reduce(std::size_t first, std::size_t last,
                                                        std::size_t buckets) const {
  last = std::min(last, values_.size());
  std::vector<Point> out;
  if (first >= last) return out;
  buckets = std::max<std::size_t>(buckets, 1);
  const std::size_t n = last - first;
  if (n <= 4 * buckets) {
    out.reserve(n);
    for (std::size_t i = first; i < last; ++i) out.push_back({i, values_[i]});
    return out;
  }
  out.reserve(4 * buckets);
  for (std::size_t j = 0; j < buckets; ++j) {
    const std::size_t a = first + j * n / buckets;
    const std::size_t b = first + (j + 1) * n / buckets;
    const Summary s = summarize(a, b);
    if (!s.any) {
      out.push_back({a, kNaN});
      continue;
    }
    Point p{s.min_index, s.min};
    Point q{s.max_index, s.max};
    if (q.index < p.index) std::swap(p, q);
    out.push_back(p);
    if (s.has_gap) out.push_back({(p.index + q.index) / 2, kNaN});
    if (q.index != p.index) out.push_back(q);
  }
  return out;
}

}  // namespace ridescope
