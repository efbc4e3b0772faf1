// The binary decision tree of section 4.6.2 (Figure 4.14): CART on Gini impurity, grown
// best-first (always splitting the leaf whose split lowers the summed impurity most) up to
// ClassifierOptions::tree_max_leaves leaves. A split sends x_f < threshold to the left, as
// Figure 4.14 writes "x2 < 2.21"; the threshold lies midway between the two neighbouring
// values it separates. A leaf's scores are the shares of the classes among its training
// observations.
//
// Parameters: per node (root first, children after their parent) "feature" (0 for x1, 1
// for x2, −1 for a leaf), "threshold", "left", "right" (node indices, −1 for a leaf) and
// "score" (three class shares a node, flattened).

#include "classifier_support.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ridescope::impact::detail {
namespace {

using Counts = std::array<std::size_t, kImpactClassCount>;

struct Node {
  int feature = -1;
  double threshold = 0.0;
  int left = -1;
  int right = -1;
};

// Σ n_c² / n: the larger, the purer (n·Gini = n − Σ n_c²/n).
double purity(const Counts& n, std::size_t total) {
  if (total == 0) return 0.0;
  double s = 0.0;
  for (std::size_t v : n) s += static_cast<double>(v) * static_cast<double>(v);
  return s / static_cast<double>(total);
}

struct Split {
  bool valid = false;
  int feature = -1;
  double threshold = 0.0;
  double gain = 0.0;  // decrease of n·Gini
};

class DecisionTree final : public Classifier {
 public:
  explicit DecisionTree(const ClassifierOptions& options) : max_leaves_(options.tree_max_leaves), min_leaf_(options.tree_min_leaf_size) {
    if (max_leaves_ < 1) throw std::invalid_argument("tree: tree_max_leaves must be at least 1");
    if (min_leaf_ < 1) throw std::invalid_argument("tree: tree_min_leaf_size must be at least 1");
  }
  DecisionTree(std::vector<Node> nodes, std::vector<Prediction> out) : nodes_(std::move(nodes)), out_(std::move(out)) {}

  ClassifierKind kind() const override { return ClassifierKind::DecisionTree; }

  void fit(const TrainingSet& set) override {
    checkTrainingSet(set, kind());
    nodes_.clear();
    out_.clear();
    // Each leaf to grow: its observations and its best split.
    struct Open {
      int node;
      std::vector<std::size_t> members;
      Split split;
    };
    std::vector<Open> open;
    std::vector<std::size_t> all(set.size());
    std::iota(all.begin(), all.end(), std::size_t{0});
    nodes_.push_back({});
    out_.push_back(leafPrediction(set, all));
    open.push_back({0, all, bestSplit(set, all)});
    int leaves = 1;
    while (leaves < max_leaves_) {
      // The open leaf with the largest gain; the first of equal ones (the older leaf).
      auto best = open.end();
      for (auto it = open.begin(); it != open.end(); ++it) {
        if (it->split.valid && (best == open.end() || it->split.gain > best->split.gain)) best = it;
      }
      if (best == open.end()) break;
      Open leaf = std::move(*best);
      open.erase(best);
      std::vector<std::size_t> left, right;
      for (std::size_t i : leaf.members) {
        (set.x[i][static_cast<std::size_t>(leaf.split.feature)] < leaf.split.threshold ? left : right).push_back(i);
      }
      const int l = static_cast<int>(nodes_.size());
      Node& parent = nodes_[static_cast<std::size_t>(leaf.node)];
      parent.feature = leaf.split.feature;
      parent.threshold = leaf.split.threshold;
      parent.left = l;
      parent.right = l + 1;
      nodes_.push_back({});
      nodes_.push_back({});
      out_.push_back(leafPrediction(set, left));
      out_.push_back(leafPrediction(set, right));
      Split left_split = bestSplit(set, left);
      Split right_split = bestSplit(set, right);
      open.push_back({l, std::move(left), left_split});
      open.push_back({l + 1, std::move(right), right_split});
      ++leaves;
    }
  }

  Prediction predict(const Features& x) const override {
    const Node* nodes = nodes_.data();
    int i = 0;
    while (nodes[i].feature >= 0) i = x[static_cast<std::size_t>(nodes[i].feature)] < nodes[i].threshold ? nodes[i].left : nodes[i].right;
    return out_[static_cast<std::size_t>(i)];
  }

  ClassifierParameters parameters() const override {
    ClassifierParameters p;
    p.kind = kind();
    auto& feature = p.values["feature"];
    auto& threshold = p.values["threshold"];
    auto& left = p.values["left"];
    auto& right = p.values["right"];
    auto& score = p.values["score"];
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      feature.push_back(nodes_[i].feature);
      threshold.push_back(nodes_[i].threshold);
      left.push_back(nodes_[i].left);
      right.push_back(nodes_[i].right);
      score.insert(score.end(), out_[i].score.begin(), out_[i].score.end());
    }
    return p;
  }

 private:
  Prediction leafPrediction(const TrainingSet& set, const std::vector<std::size_t>& members) const {
    Counts n{};
    for (std::size_t i : members) ++n[static_cast<std::size_t>(set.y[i])];
    std::array<double, kImpactClassCount> share{};
    for (std::size_t c = 0; c < n.size(); ++c) {
      share[c] = members.empty() ? 0.0 : static_cast<double>(n[c]) / static_cast<double>(members.size());
    }
    return fromScores(share);
  }

  // The split of `members` that lowers n·Gini most, with at least min_leaf_ observations
  // on either side; feature x1 before x2 and the lower threshold first among equal gains.
  Split bestSplit(const TrainingSet& set, const std::vector<std::size_t>& members) const {
    Split best;
    const std::size_t n = members.size();
    const auto min_leaf = static_cast<std::size_t>(min_leaf_);
    if (n < 2 * min_leaf) return best;
    Counts total{};
    for (std::size_t i : members) ++total[static_cast<std::size_t>(set.y[i])];
    if (std::count(total.begin(), total.end(), std::size_t{0}) == kImpactClassCount - 1) return best;  // pure
    const double parent = purity(total, n);
    std::vector<std::size_t> order = members;
    for (std::size_t f = 0; f < 2; ++f) {
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return set.x[a][f] < set.x[b][f]; });
      Counts left{};
      for (std::size_t k = 0; k + 1 < n; ++k) {
        ++left[static_cast<std::size_t>(set.y[order[k]])];
        const double v = set.x[order[k]][f];
        const double next = set.x[order[k + 1]][f];
        const std::size_t nl = k + 1;
        if (!(v < next) || nl < min_leaf || n - nl < min_leaf) continue;
        Counts right{};
        for (std::size_t c = 0; c < right.size(); ++c) right[c] = total[c] - left[c];
        const double gain = purity(left, nl) + purity(right, n - nl) - parent;
        if (gain > 1e-12 * static_cast<double>(n) && (!best.valid || gain > best.gain)) {
          double t = v + (next - v) / 2.0;
          if (!(t > v)) t = next;  // v and next neighbouring doubles
          best = {true, static_cast<int>(f), t, gain};
        }
      }
    }
    return best;
  }

  int max_leaves_ = 4;
  int min_leaf_ = 1;
  std::vector<Node> nodes_;
  std::vector<Prediction> out_;  // per node; what a leaf predicts
};

}  // namespace

std::unique_ptr<Classifier> makeDecisionTree(const ClassifierOptions& options) {
  return std::make_unique<DecisionTree>(options);
}

std::unique_ptr<Classifier> restoreDecisionTree(const ClassifierParameters& p) {
  const std::vector<double>& feature = parameterArray(p, "feature");
  const std::size_t n = feature.size();
  const std::vector<double>& threshold = parameterArray(p, "threshold", n);
  const std::vector<double>& left = parameterArray(p, "left", n);
  const std::vector<double>& right = parameterArray(p, "right", n);
  const std::vector<double>& score = parameterArray(p, "score", n * kImpactClassCount);
  std::vector<Node> nodes(n);
  std::vector<Prediction> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string at = " of node " + std::to_string(i);
    Node& node = nodes[i];
    if (feature[i] != -1.0 && feature[i] != 0.0 && feature[i] != 1.0) badParameter(p, "feature", "must be 0, 1 or -1" + at);
    node.feature = static_cast<int>(feature[i]);
    node.threshold = threshold[i];
    if (node.feature < 0) {
      if (left[i] != -1.0 || right[i] != -1.0) badParameter(p, "left", "and 'right' must be -1 for the leaf" + at);
    } else {
      // Children come after their parent, so that every path ends in a leaf.
      for (const auto& [key, v] : {std::pair{"left", left[i]}, std::pair{"right", right[i]}}) {
        if (v != std::floor(v) || v <= static_cast<double>(i) || v >= static_cast<double>(n)) {
          badParameter(p, key, "must name a later node" + at);
        }
      }
      node.left = static_cast<int>(left[i]);
      node.right = static_cast<int>(right[i]);
    }
    std::array<double, kImpactClassCount> s{};
    double sum = 0.0;
    for (std::size_t c = 0; c < s.size(); ++c) {
      s[c] = score[i * kImpactClassCount + c];
      if (s[c] < 0.0) badParameter(p, "score", "must not be negative" + at);
      sum += s[c];
    }
    if (node.feature < 0 && !(std::abs(sum - 1.0) < 1e-9)) badParameter(p, "score", "must sum to 1" + at);
    out[i] = fromScores(s);
  }
  return std::make_unique<DecisionTree>(std::move(nodes), std::move(out));
}

}  // namespace ridescope::impact::detail
