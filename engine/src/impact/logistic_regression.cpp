// Multinomial logistic regression (section 4.6.2, Table 4.4 #1): per class a linear score
// z_c = w_cᵀ x + b_c, the posterior P(c | x) = exp z_c / Σ_k exp z_k (softmax). Trained by
// minimising the summed negative log-likelihood with a ridge on the weights (not on the
// intercepts),
//   J = −Σ_i log P(y_i | x_i) + (λ / 2) Σ_c ‖w_c‖²,     λ = ClassifierOptions::logreg_l2,
// which is scikit-learn's LogisticRegression(multi_class="multinomial") with C = 1/λ. J is
// convex; Newton's method with a backtracking line search finds its minimum. Adding one
// number to every intercept changes no posterior, so the first class's intercept is held
// at 0 while the others are solved for.
//
// Parameters: "weights" (w_c: x1 x2 per class, three classes), "intercepts" (b_c) and
// "present" (1 for a class the set holds; another is never predicted).

#include "classifier_support.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ridescope::impact::detail {
namespace {

constexpr int kMaxNewtonIterations = 200;

class LogisticRegression final : public Classifier {
 public:
  explicit LogisticRegression(double l2) : l2_(l2) {
    if (!(l2 >= 0.0) || !std::isfinite(l2)) throw std::invalid_argument("logreg: logreg_l2 must be a number ≥ 0");
  }
  ClassifierKind kind() const override { return ClassifierKind::LogisticRegression; }

  void fit(const TrainingSet& set) override {
    checkTrainingSet(set, kind());
    present_ = presentClasses(set);
    weight_ = {};
    intercept_ = {};
    std::vector<std::size_t> classes;  // the present classes, in order
    for (std::size_t c = 0; c < present_.size(); ++c) {
      if (present_[c]) classes.push_back(c);
    }
    const auto k = static_cast<int>(classes.size());
    if (k < 2) return;  // one class: its score is 1 wherever x lies
    // θ = [w_0 (2), …, w_{k−1} (2), b_1, …, b_{k−1}]; b_0 = 0.
    const int dim = 3 * k - 1;
    const auto bIndex = [k](int c) { return 2 * k + c - 1; };
    std::vector<int> y(set.size());
    for (std::size_t i = 0; i < set.size(); ++i) {
      y[i] = static_cast<int>(std::find(classes.begin(), classes.end(), static_cast<std::size_t>(set.y[i])) - classes.begin());
    }
    Eigen::VectorXd theta = Eigen::VectorXd::Zero(dim);
    std::vector<double> p(static_cast<std::size_t>(k));
    const auto scores = [&](const Eigen::VectorXd& t, std::size_t i, std::vector<double>& out) {
      double top = -std::numeric_limits<double>::infinity();
      for (int c = 0; c < k; ++c) {
        const double z = t(2 * c) * set.x[i][0] + t(2 * c + 1) * set.x[i][1] + (c > 0 ? t(bIndex(c)) : 0.0);
        out[static_cast<std::size_t>(c)] = z;
        top = std::max(top, z);
      }
      double sum = 0.0;
      for (double& z : out) sum += std::exp(z - top);
      return top + std::log(sum);  // log Σ exp z
    };
    const auto objective = [&](const Eigen::VectorXd& t) {
      std::vector<double> z(static_cast<std::size_t>(k));
      double j = 0.0;
      for (std::size_t i = 0; i < set.size(); ++i) j += scores(t, i, z) - z[static_cast<std::size_t>(y[i])];
      return j + 0.5 * l2_ * t.head(2 * k).squaredNorm();
    };
    double j = objective(theta);
    for (int iteration = 0; iteration < kMaxNewtonIterations; ++iteration) {
      Eigen::VectorXd g = Eigen::VectorXd::Zero(dim);
      Eigen::MatrixXd h = Eigen::MatrixXd::Zero(dim, dim);
      for (std::size_t i = 0; i < set.size(); ++i) {
        const double lse = scores(theta, i, p);
        for (double& v : p) v = std::exp(v - lse);
        const double u[3] = {set.x[i][0], set.x[i][1], 1.0};
        for (int a = 0; a < k; ++a) {
          const double r = p[static_cast<std::size_t>(a)] - (y[i] == a ? 1.0 : 0.0);
          for (int f = 0; f < 3; ++f) {
            const int ia = f < 2 ? 2 * a + f : (a > 0 ? bIndex(a) : -1);
            if (ia < 0) continue;
            g(ia) += r * u[f];
            for (int b = 0; b < k; ++b) {
              const double w = p[static_cast<std::size_t>(a)] * ((a == b ? 1.0 : 0.0) - p[static_cast<std::size_t>(b)]);
              for (int e = 0; e < 3; ++e) {
                const int ib = e < 2 ? 2 * b + e : (b > 0 ? bIndex(b) : -1);
                if (ib >= 0) h(ia, ib) += w * u[f] * u[e];
              }
            }
          }
        }
      }
      g.head(2 * k) += l2_ * theta.head(2 * k);
      h.topLeftCorner(2 * k, 2 * k).diagonal().array() += l2_;
      // A tiny ridge keeps the step defined where the data separate a class entirely.
      h.diagonal().array() += 1e-12 * std::max(1.0, h.diagonal().maxCoeff());
      const Eigen::VectorXd step = h.ldlt().solve(-g);
      const double decrease = -g.dot(step);  // twice the Newton decrement², > 0
      if (!(decrease > 1e-20 * std::max(1.0, std::abs(j)))) break;
      double t = 1.0;
      double j_new = objective(theta + step);
      while (!(j_new <= j - 0.25 * t * decrease) && t > 1e-10) {
        t *= 0.5;
        j_new = objective(theta + t * step);
      }
      if (!(j_new <= j)) break;
      theta += t * step;
      j = j_new;
    }
    for (int c = 0; c < k; ++c) {
      const std::size_t cls = classes[static_cast<std::size_t>(c)];
      weight_[cls] = {theta(2 * c), theta(2 * c + 1)};
      intercept_[cls] = c > 0 ? theta(bIndex(c)) : 0.0;
    }
  }

  Prediction predict(const Features& x) const override {
    std::array<double, kImpactClassCount> z{};
    for (std::size_t c = 0; c < z.size(); ++c) z[c] = weight_[c][0] * x[0] + weight_[c][1] * x[1] + intercept_[c];
    return fromLogScores(z, present_);
  }

  ClassifierParameters parameters() const override {
    ClassifierParameters p;
    p.kind = kind();
    auto& w = p.values["weights"];
    for (const Features& v : weight_) w.insert(w.end(), v.begin(), v.end());
    p.values["intercepts"] = {intercept_.begin(), intercept_.end()};
    auto& present = p.values["present"];
    for (bool b : present_) present.push_back(b ? 1.0 : 0.0);
    return p;
  }

  void restore(const ClassifierParameters& p) {
    const std::vector<double>& w = parameterArray(p, "weights", 2 * kImpactClassCount);
    const std::vector<double>& b = parameterArray(p, "intercepts", kImpactClassCount);
    present_ = parameterMask(p, "present");
    for (std::size_t c = 0; c < weight_.size(); ++c) {
      weight_[c] = {w[2 * c], w[2 * c + 1]};
      intercept_[c] = b[c];
    }
  }

 private:
  double l2_ = 1e-4;
  ClassMask present_{};
  std::array<Features, kImpactClassCount> weight_{};
  std::array<double, kImpactClassCount> intercept_{};
};

}  // namespace

std::unique_ptr<Classifier> makeLogisticRegression(const ClassifierOptions& options) {
  return std::make_unique<LogisticRegression>(options.logreg_l2);
}

std::unique_ptr<Classifier> restoreLogisticRegression(const ClassifierParameters& p) {
  auto lr = std::make_unique<LogisticRegression>(0.0);
  lr->restore(p);
  return lr;
}

}  // namespace ridescope::impact::detail
