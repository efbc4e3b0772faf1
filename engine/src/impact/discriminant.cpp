// Linear and quadratic discriminant analysis (section 4.6.2, Table 4.4 #3 and #4): every
// class a Gaussian N(µ_c, Σ_c) with the prior π_c = n_c / n, the posterior by Bayes' rule,
//   log P(c | x) = −½ (x − µ_c)ᵀ Σ_c⁻¹ (x − µ_c) − ½ log det Σ_c + log π_c + const.
// LDA pools one covariance, Σ = Σ_c Σ_{i∈c} (x_i − µ_c)(x_i − µ_c)ᵀ / (n − K) with K the
// classes present; QDA gives every class its own, Σ_c = Σ_{i∈c} (x_i − µ_c)(x_i − µ_c)ᵀ /
// (n_c − 1). These are the usual unbiased estimates (also scikit-learn's, whose
// LinearDiscriminantAnalysis and QuadraticDiscriminantAnalysis the reference test matches).
//
// Parameters: "means" (µ per class, x1 x2, three classes), "priors" (π per class; 0 for a
// class the set lacks, which is never predicted), and "covariance" (LDA: Σ row by row,
// four numbers) or "covariances" (QDA: four a class).

#include "classifier_support.h"

#include <algorithm>
#include <cmath>

namespace ridescope::impact::detail {
namespace {

// A symmetric 2 × 2 matrix [a b; b d].
struct Sym2 {
  double a = 0.0, b = 0.0, d = 0.0;
  double det() const { return a * d - b * b; }
  bool positiveDefinite() const { return a > 0.0 && d > 0.0 && det() > 1e-12 * a * d; }
  Sym2 inverse() const {
    const double k = 1.0 / det();
    return {d * k, -b * k, a * k};
  }
  double quadratic(double u, double v) const { return a * u * u + 2.0 * b * u * v + d * v * v; }
};

struct ClassStats {
  std::array<Features, kImpactClassCount> mean{};
  std::array<Sym2, kImpactClassCount> scatter{};  // Σ (x − µ)(x − µ)ᵀ
  std::array<std::size_t, kImpactClassCount> n{};
};

ClassStats classStats(const TrainingSet& set) {
  ClassStats s;
  for (std::size_t i = 0; i < set.size(); ++i) {
    const auto c = static_cast<std::size_t>(set.y[i]);
    ++s.n[c];
    s.mean[c][0] += set.x[i][0];
    s.mean[c][1] += set.x[i][1];
  }
  for (std::size_t c = 0; c < s.n.size(); ++c) {
    if (s.n[c] > 0) {
      s.mean[c][0] /= static_cast<double>(s.n[c]);
      s.mean[c][1] /= static_cast<double>(s.n[c]);
    }
  }
  for (std::size_t i = 0; i < set.size(); ++i) {
    const auto c = static_cast<std::size_t>(set.y[i]);
    const double u = set.x[i][0] - s.mean[c][0], v = set.x[i][1] - s.mean[c][1];
    s.scatter[c].a += u * u;
    s.scatter[c].b += u * v;
    s.scatter[c].d += v * v;
  }
  return s;
}

class Discriminant final : public Classifier {
 public:
  explicit Discriminant(ClassifierKind kind) : kind_(kind) {}
  ClassifierKind kind() const override { return kind_; }
  bool quadratic() const { return kind_ == ClassifierKind::QuadraticDiscriminant; }

  void fit(const TrainingSet& set) override {
    checkTrainingSet(set, kind_);
    const ClassStats s = classStats(set);
    const double n = static_cast<double>(set.size());
    present_ = presentClasses(set);
    const int classes = static_cast<int>(std::count(present_.begin(), present_.end(), true));
    mean_ = s.mean;
    for (std::size_t c = 0; c < prior_.size(); ++c) prior_[c] = static_cast<double>(s.n[c]) / n;
    if (quadratic()) {
      for (std::size_t c = 0; c < cov_.size(); ++c) {
        if (!present_[c]) {
          cov_[c] = {1.0, 0.0, 1.0};
          continue;
        }
        const std::string who = "qda: class '" + std::string(kImpactClassLabels[c]) + "'";
        if (s.n[c] < 3) throw std::invalid_argument(who + " needs at least 3 observations for its covariance");
        const double k = 1.0 / static_cast<double>(s.n[c] - 1);
        cov_[c] = {s.scatter[c].a * k, s.scatter[c].b * k, s.scatter[c].d * k};
        if (!cov_[c].positiveDefinite()) throw std::invalid_argument(who + ": its observations lie on a line (singular covariance)");
      }
    } else {
      if (set.size() <= static_cast<std::size_t>(classes)) {
        throw std::invalid_argument("lda: needs more observations than classes");
      }
      Sym2 pooled;
      for (const Sym2& w : s.scatter) {
        pooled.a += w.a;
        pooled.b += w.b;
        pooled.d += w.d;
      }
      const double k = 1.0 / (n - classes);
      pooled = {pooled.a * k, pooled.b * k, pooled.d * k};
      if (!pooled.positiveDefinite()) throw std::invalid_argument("lda: the observations lie on a line (singular covariance)");
      cov_.fill(pooled);
    }
    prepare();
  }

  Prediction predict(const Features& x) const override {
    std::array<double, kImpactClassCount> log_score{};
    for (std::size_t c = 0; c < log_score.size(); ++c) {
      if (quadratic()) {
        log_score[c] = -0.5 * inverse_[c].quadratic(x[0] - mean_[c][0], x[1] - mean_[c][1]) + offset_[c];
      } else {
        // Linear in x: the term −½ xᵀ Σ⁻¹ x is the same for every class.
        log_score[c] = coef_[c][0] * x[0] + coef_[c][1] * x[1] + offset_[c];
      }
    }
    return fromLogScores(log_score, present_);
  }

  ClassifierParameters parameters() const override {
    ClassifierParameters p;
    p.kind = kind_;
    auto& means = p.values["means"];
    for (const Features& m : mean_) means.insert(means.end(), m.begin(), m.end());
    p.values["priors"] = {prior_.begin(), prior_.end()};
    if (quadratic()) {
      auto& covs = p.values["covariances"];
      for (const Sym2& s : cov_) covs.insert(covs.end(), {s.a, s.b, s.b, s.d});
    } else {
      p.values["covariance"] = {cov_[0].a, cov_[0].b, cov_[0].b, cov_[0].d};
    }
    return p;
  }

  void restore(const ClassifierParameters& p) {
    const std::vector<double>& means = parameterArray(p, "means", 2 * kImpactClassCount);
    const std::vector<double>& priors = parameterArray(p, "priors", kImpactClassCount);
    const std::string key = quadratic() ? "covariances" : "covariance";
    const std::vector<double>& covs = parameterArray(p, key, quadratic() ? 4 * kImpactClassCount : 4);
    double total = 0.0;
    for (std::size_t c = 0; c < prior_.size(); ++c) {
      mean_[c] = {means[2 * c], means[2 * c + 1]};
      if (priors[c] < 0.0) badParameter(p, "priors", "must not be negative");
      prior_[c] = priors[c];
      present_[c] = priors[c] > 0.0;
      total += priors[c];
      const std::size_t at = quadratic() ? 4 * c : 0;
      if (covs[at + 1] != covs[at + 2]) badParameter(p, key, "must be symmetric");
      cov_[c] = {covs[at], covs[at + 1], covs[at + 3]};
      if (present_[c] && !cov_[c].positiveDefinite()) badParameter(p, key, "must be positive definite");
    }
    if (!(std::abs(total - 1.0) < 1e-9)) badParameter(p, "priors", "must sum to 1");
    prepare();
  }

 private:
  void prepare() {
    for (std::size_t c = 0; c < cov_.size(); ++c) {
      inverse_[c] = cov_[c].inverse();
      const double log_prior = present_[c] ? std::log(prior_[c]) : 0.0;
      if (quadratic()) {
        offset_[c] = -0.5 * std::log(cov_[c].det()) + log_prior;
      } else {
        const Sym2& s = inverse_[c];
        coef_[c] = {s.a * mean_[c][0] + s.b * mean_[c][1], s.b * mean_[c][0] + s.d * mean_[c][1]};
        offset_[c] = -0.5 * s.quadratic(mean_[c][0], mean_[c][1]) + log_prior;
      }
    }
  }

  ClassifierKind kind_;
  ClassMask present_{};
  std::array<Features, kImpactClassCount> mean_{};
  std::array<double, kImpactClassCount> prior_{};
  std::array<Sym2, kImpactClassCount> cov_{};
  std::array<Sym2, kImpactClassCount> inverse_{};
  std::array<Features, kImpactClassCount> coef_{};
  std::array<double, kImpactClassCount> offset_{};
};

}  // namespace

std::unique_ptr<Classifier> makeDiscriminant(ClassifierKind kind) { return std::make_unique<Discriminant>(kind); }

std::unique_ptr<Classifier> restoreDiscriminant(const ClassifierParameters& p) {
  auto d = std::make_unique<Discriminant>(p.kind);
  d->restore(p);
  return d;
}

}  // namespace ridescope::impact::detail
