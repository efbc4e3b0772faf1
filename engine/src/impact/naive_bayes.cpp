// Gaussian naive Bayes (section 4.6.2, Table 4.4 #5): the features independent within a
// class, each Gaussian,
//   log P(c | x) = log π_c − ½ Σ_f [log(2π σ²_cf) + (x_f − µ_cf)² / σ²_cf] + const,
// with π_c = n_c / n, µ_cf the class mean and σ²_cf the class variance (divided by n_c)
// plus 10⁻⁹ times the largest variance of a feature over the whole set, which keeps a class
// of identical observations usable (scikit-learn's GaussianNB and its var_smoothing).
//
// Parameters: "means", "variances" (smoothed; x1 x2 per class, three classes) and "priors"
// (0 for a class the set lacks, which is never predicted).

#include "classifier_support.h"

#include <cmath>
#include <numbers>

namespace ridescope::impact::detail {
namespace {

constexpr double kVarianceSmoothing = 1e-9;

class NaiveBayes final : public Classifier {
 public:
  ClassifierKind kind() const override { return ClassifierKind::NaiveBayes; }

  void fit(const TrainingSet& set) override {
    checkTrainingSet(set, kind());
    const double n = static_cast<double>(set.size());
    std::array<std::size_t, kImpactClassCount> count{};
    mean_ = {};
    var_ = {};
    Features all_mean{0.0, 0.0};
    for (std::size_t i = 0; i < set.size(); ++i) {
      const auto c = static_cast<std::size_t>(set.y[i]);
      ++count[c];
      for (std::size_t f = 0; f < 2; ++f) {
        mean_[c][f] += set.x[i][f];
        all_mean[f] += set.x[i][f];
      }
    }
    for (std::size_t f = 0; f < 2; ++f) all_mean[f] /= n;
    for (std::size_t c = 0; c < count.size(); ++c) {
      for (std::size_t f = 0; f < 2; ++f) mean_[c][f] = count[c] ? mean_[c][f] / static_cast<double>(count[c]) : 0.0;
    }
    Features all_var{0.0, 0.0};
    for (std::size_t i = 0; i < set.size(); ++i) {
      const auto c = static_cast<std::size_t>(set.y[i]);
      for (std::size_t f = 0; f < 2; ++f) {
        var_[c][f] += (set.x[i][f] - mean_[c][f]) * (set.x[i][f] - mean_[c][f]);
        all_var[f] += (set.x[i][f] - all_mean[f]) * (set.x[i][f] - all_mean[f]);
      }
    }
    const double epsilon = kVarianceSmoothing * std::max(all_var[0], all_var[1]) / n;
    if (!(epsilon > 0.0)) throw std::invalid_argument("nb: every observation has the same features");
    for (std::size_t c = 0; c < count.size(); ++c) {
      for (std::size_t f = 0; f < 2; ++f) {
        var_[c][f] = (count[c] ? var_[c][f] / static_cast<double>(count[c]) : 0.0) + epsilon;
      }
      prior_[c] = static_cast<double>(count[c]) / n;
    }
    prepare();
  }

  Prediction predict(const Features& x) const override {
    std::array<double, kImpactClassCount> log_score{};
    for (std::size_t c = 0; c < log_score.size(); ++c) {
      double s = offset_[c];
      for (std::size_t f = 0; f < 2; ++f) {
        const double d = x[f] - mean_[c][f];
        s -= 0.5 * d * d / var_[c][f];
      }
      log_score[c] = s;
    }
    return fromLogScores(log_score, present_);
  }

  ClassifierParameters parameters() const override {
    ClassifierParameters p;
    p.kind = kind();
    auto& means = p.values["means"];
    auto& vars = p.values["variances"];
    for (std::size_t c = 0; c < mean_.size(); ++c) {
      means.insert(means.end(), mean_[c].begin(), mean_[c].end());
      vars.insert(vars.end(), var_[c].begin(), var_[c].end());
    }
    p.values["priors"] = {prior_.begin(), prior_.end()};
    return p;
  }

  void restore(const ClassifierParameters& p) {
    const std::vector<double>& means = parameterArray(p, "means", 2 * kImpactClassCount);
    const std::vector<double>& vars = parameterArray(p, "variances", 2 * kImpactClassCount);
    const std::vector<double>& priors = parameterArray(p, "priors", kImpactClassCount);
    double total = 0.0;
    for (std::size_t c = 0; c < prior_.size(); ++c) {
      for (std::size_t f = 0; f < 2; ++f) {
        mean_[c][f] = means[2 * c + f];
        var_[c][f] = vars[2 * c + f];
        if (!(var_[c][f] > 0.0)) badParameter(p, "variances", "must be positive");
      }
      if (priors[c] < 0.0) badParameter(p, "priors", "must not be negative");
      prior_[c] = priors[c];
      total += priors[c];
    }
    if (!(std::abs(total - 1.0) < 1e-9)) badParameter(p, "priors", "must sum to 1");
    prepare();
  }

 private:
  void prepare() {
    for (std::size_t c = 0; c < prior_.size(); ++c) {
      present_[c] = prior_[c] > 0.0;
      offset_[c] = present_[c] ? std::log(prior_[c]) : 0.0;
      for (std::size_t f = 0; f < 2; ++f) offset_[c] -= 0.5 * std::log(2.0 * std::numbers::pi * var_[c][f]);
    }
  }

  ClassMask present_{};
  std::array<Features, kImpactClassCount> mean_{};
  std::array<Features, kImpactClassCount> var_{};
  std::array<double, kImpactClassCount> prior_{};
  std::array<double, kImpactClassCount> offset_{};
};

}  // namespace

std::unique_ptr<Classifier> makeNaiveBayes() { return std::make_unique<NaiveBayes>(); }

std::unique_ptr<Classifier> restoreNaiveBayes(const ClassifierParameters& p) {
  auto nb = std::make_unique<NaiveBayes>();
  nb->restore(p);
  return nb;
}

}  // namespace ridescope::impact::detail
