// k nearest neighbours (section 4.6.2, Table 4.4 #7 with k = 1): the label most frequent
// among the k training observations nearest to x in the Euclidean distance of the
// standardised features (the first class among equally frequent ones); the scores are the
// shares of the k votes. k larger than the set counts the whole set.
//
// The training observations are kept sorted by x1, so that a search starts at x's place
// and walks outwards, stopping on a side once |x1 − x| alone exceeds the k-th distance
// found; the result is that of comparing every observation, without an allocation.
//
// Parameters: "k", and per observation (sorted by x1) "x1", "x2" and "label" (0 service,
// 1 mild, 2 severe).

#include "classifier_support.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace ridescope::impact::detail {
namespace {

struct Point {
  double x1, x2;
  int label;
};

class NearestNeighbour final : public Classifier {
 public:
  explicit NearestNeighbour(int k) : k_(k) {
    if (k < 1 || k > kMaxNearestNeighbours) {
      throw std::invalid_argument("knn: k must be a whole number from 1 to " + std::to_string(kMaxNearestNeighbours));
    }
  }
  ClassifierKind kind() const override { return ClassifierKind::NearestNeighbour; }

  void fit(const TrainingSet& set) override {
    checkTrainingSet(set, kind());
    points_.clear();
    for (std::size_t i = 0; i < set.size(); ++i) points_.push_back({set.x[i][0], set.x[i][1], static_cast<int>(set.y[i])});
    sortPoints();
  }

  Prediction predict(const Features& x) const override {
    const std::size_t k = std::min(static_cast<std::size_t>(k_), points_.size());
    // The k nearest so far, nearest first (squared distances).
    std::array<double, kMaxNearestNeighbours> dist;
    std::array<int, kMaxNearestNeighbours> label;
    std::size_t found = 0;
    const auto offer = [&](const Point& p) {
      const double d1 = p.x1 - x[0], d2 = p.x2 - x[1];
      const double d = d1 * d1 + d2 * d2;
      if (found == k && !(d < dist[k - 1])) return;
      std::size_t at = found < k ? found++ : k - 1;
      while (at > 0 && dist[at - 1] > d) {
        dist[at] = dist[at - 1];
        label[at] = label[at - 1];
        --at;
      }
      dist[at] = d;
      label[at] = p.label;
    };
    const auto begin = points_.begin();
    const auto start = std::lower_bound(begin, points_.end(), x[0], [](const Point& p, double v) { return p.x1 < v; });
    auto right = start;
    auto left = start;
    bool go_right = right != points_.end(), go_left = left != begin;
    while (go_right || go_left) {
      const double bound = found == k ? dist[k - 1] : std::numeric_limits<double>::infinity();
      if (go_right) {
        const double d1 = right->x1 - x[0];
        if (d1 * d1 > bound) {
          go_right = false;
        } else {
          offer(*right);
          go_right = ++right != points_.end();
        }
      }
      if (go_left) {
        const double d1 = (left - 1)->x1 - x[0];
        if (d1 * d1 > bound) {
          go_left = false;
        } else {
          offer(*--left);
          go_left = left != begin;
        }
      }
    }
    std::array<double, kImpactClassCount> votes{};
    for (std::size_t i = 0; i < found; ++i) votes[static_cast<std::size_t>(label[i])] += 1.0 / static_cast<double>(found);
    return fromScores(votes);
  }

  ClassifierParameters parameters() const override {
    ClassifierParameters p;
    p.kind = kind();
    p.values["k"] = {static_cast<double>(k_)};
    auto& x1 = p.values["x1"];
    auto& x2 = p.values["x2"];
    auto& label = p.values["label"];
    for (const Point& q : points_) {
      x1.push_back(q.x1);
      x2.push_back(q.x2);
      label.push_back(q.label);
    }
    return p;
  }

  void restore(const ClassifierParameters& p) {
    const std::vector<double>& x1 = parameterArray(p, "x1");
    const std::vector<double>& x2 = parameterArray(p, "x2", x1.size());
    const std::vector<double>& label = parameterArray(p, "label", x1.size());
    points_.clear();
    for (std::size_t i = 0; i < x1.size(); ++i) {
      if (label[i] != 0.0 && label[i] != 1.0 && label[i] != 2.0) badParameter(p, "label", "must be 0, 1 or 2");
      points_.push_back({x1[i], x2[i], static_cast<int>(label[i])});
    }
    sortPoints();
  }

 private:
  void sortPoints() {
    std::stable_sort(points_.begin(), points_.end(), [](const Point& a, const Point& b) { return a.x1 < b.x1; });
  }

  int k_ = 1;
  std::vector<Point> points_;
};

}  // namespace

std::unique_ptr<Classifier> makeNearestNeighbour(const ClassifierOptions& options) {
  return std::make_unique<NearestNeighbour>(options.knn_k);
}

std::unique_ptr<Classifier> restoreNearestNeighbour(const ClassifierParameters& p) {
  auto knn = std::make_unique<NearestNeighbour>(parameterInteger(p, "k", 1, kMaxNearestNeighbours));
  knn->restore(p);
  return knn;
}

}  // namespace ridescope::impact::detail
