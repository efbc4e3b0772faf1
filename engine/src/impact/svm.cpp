// Support vector machines (section 4.6.2, Table 4.4 #6, #8, #9), trained by libsvm as
// C-SVC, one against one: a two-class machine for every pair of classes, each voting for
// one of its two; the most voted class wins (the first in libsvm's class order among equal
// votes, as libsvm's own svm_predict). The kernels, on the standardised features:
//   svm-linear      K(u, v) = uᵀv
//   svm-quadratic   K(u, v) = (γ uᵀv + coef0)²
//   svm-rbf         K(u, v) = exp(−γ ‖u − v‖²)
// with C, γ and coef0 from ClassifierOptions. The pair (i, j) decides by
//   f_ij(x) = Σ_{s ∈ SV_i ∪ SV_j} α_s K(x, s) − ρ_ij,   f_ij > 0 voting for i.
// The decision values are evaluated here from the trained model (not by svm_predict, which
// allocates), the linear machine's as one weight vector per pair. The scores are the votes'
// shares.
//
// Parameters: "label" (ImpactClass of each of libsvm's classes, in its order), "n_sv"
// (support vectors per class), "sv" (x1 x2 of every support vector, grouped by class),
// "sv_coef" ((classes − 1) rows of one coefficient a support vector, libsvm's layout),
// "rho" (one per pair: (0,1), (0,2), …, (1,2), …), and "gamma", "coef0".

#include "classifier_support.h"

#include <libsvm/svm.h>

#include <algorithm>
#include <cmath>
#include <mutex>

namespace ridescope::impact::detail {
namespace {

constexpr int kMaxPairs = kImpactClassCount * (kImpactClassCount - 1) / 2;

void quiet(const char*) {}

class Svm final : public Classifier {
 public:
  Svm(ClassifierKind kind, const ClassifierOptions& options)
      : kind_(kind), c_(options.svm_c), gamma_(options.svm_gamma), coef0_(options.svm_coef0) {
    if (!(c_ > 0.0) || !std::isfinite(c_)) throw std::invalid_argument(std::string(name(kind)) + ": svm_c must be positive");
    if (!(gamma_ > 0.0) || !std::isfinite(gamma_)) {
      throw std::invalid_argument(std::string(name(kind)) + ": svm_gamma must be positive");
    }
    if (!std::isfinite(coef0_)) throw std::invalid_argument(std::string(name(kind)) + ": svm_coef0 must be finite");
  }
  ClassifierKind kind() const override { return kind_; }

  void fit(const TrainingSet& set) override {
    checkTrainingSet(set, kind_);
    std::vector<double> y(set.size());
    std::vector<svm_node> nodes(3 * set.size());
    std::vector<svm_node*> rows(set.size());
    for (std::size_t i = 0; i < set.size(); ++i) {
      y[i] = static_cast<double>(set.y[i]);
      nodes[3 * i] = {1, set.x[i][0]};
      nodes[3 * i + 1] = {2, set.x[i][1]};
      nodes[3 * i + 2] = {-1, 0.0};
      rows[i] = &nodes[3 * i];
    }
    svm_problem problem{static_cast<int>(set.size()), y.data(), rows.data()};
    svm_parameter param{};
    param.svm_type = C_SVC;
    param.kernel_type = kind_ == ClassifierKind::SvmLinear ? LINEAR : kind_ == ClassifierKind::SvmQuadratic ? POLY : RBF;
    param.degree = 2;
    param.gamma = gamma_;
    param.coef0 = coef0_;
    param.cache_size = 64;
    param.eps = 1e-3;
    param.C = c_;
    param.shrinking = 1;
    param.probability = 0;
    if (const char* error = svm_check_parameter(&problem, &param)) {
      throw std::invalid_argument(std::string(name(kind_)) + ": " + error);
    }
    {
      // libsvm prints its progress on stdout unless told otherwise (a process-wide setting).
      static std::once_flag silenced;
      std::call_once(silenced, [] { svm_set_print_string_function(&quiet); });
    }
    svm_model* model = svm_train(&problem, &param);
    if (!model) throw std::runtime_error(std::string(name(kind_)) + ": libsvm could not train");
    const int classes = model->nr_class;
    label_.assign(model->label, model->label + classes);
    n_sv_.assign(model->nSV, model->nSV + classes);
    const int l = model->l;
    sv_.assign(2 * static_cast<std::size_t>(l), 0.0);
    for (int s = 0; s < l; ++s) {
      for (const svm_node* n = model->SV[s]; n->index != -1; ++n) sv_[2 * static_cast<std::size_t>(s) + static_cast<std::size_t>(n->index - 1)] = n->value;
    }
    sv_coef_.clear();
    for (int r = 0; r + 1 < classes; ++r) sv_coef_.insert(sv_coef_.end(), model->sv_coef[r], model->sv_coef[r] + l);
    rho_.assign(model->rho, model->rho + classes * (classes - 1) / 2);
    svm_free_and_destroy_model(&model);
    prepare();
  }

  Prediction predict(const Features& x) const override {
    const int classes = static_cast<int>(label_.size());
    std::array<double, kMaxPairs> dec{};
    if (kind_ == ClassifierKind::SvmLinear) {
      for (std::size_t p = 0; p < pair_w_.size(); ++p) dec[p] = pair_w_[p][0] * x[0] + pair_w_[p][1] * x[1];
    } else {
      // Every support vector of class i enters the pairs (i, j) of every other class j.
      const std::size_t l = sv_.size() / 2;
      for (std::size_t s = 0; s < l; ++s) {
        const double k = kernel(x[0], x[1], sv_[2 * s], sv_[2 * s + 1]);
        const int i = sv_class_[s];
        for (int j = 0; j < classes; ++j) {
          if (j == i) continue;
          // libsvm: for the pair (a, b), a < b, the coefficients of a's vectors are in row
          // b − 1 and those of b's in row a.
          const int row = i < j ? j - 1 : j;
          dec[static_cast<std::size_t>(pairIndex(std::min(i, j), std::max(i, j), classes))] += sv_coef_[static_cast<std::size_t>(row) * l + s] * k;
        }
      }
    }
    std::array<int, kImpactClassCount> votes{};
    int p = 0;
    for (int i = 0; i < classes; ++i) {
      for (int j = i + 1; j < classes; ++j, ++p) {
        ++votes[static_cast<std::size_t>(dec[static_cast<std::size_t>(p)] - rho_[static_cast<std::size_t>(p)] > 0.0 ? i : j)];
      }
    }
    int best = 0;
    for (int i = 1; i < classes; ++i) {
      if (votes[static_cast<std::size_t>(i)] > votes[static_cast<std::size_t>(best)]) best = i;
    }
    Prediction out;
    const int pairs = classes * (classes - 1) / 2;
    for (int i = 0; i < classes; ++i) {
      out.score[static_cast<std::size_t>(label_[static_cast<std::size_t>(i)])] =
          pairs == 0 ? 1.0 : static_cast<double>(votes[static_cast<std::size_t>(i)]) / pairs;
    }
    out.label = static_cast<ImpactClass>(label_[static_cast<std::size_t>(best)]);
    return out;
  }

  ClassifierParameters parameters() const override {
    ClassifierParameters p;
    p.kind = kind_;
    p.values["label"] = {label_.begin(), label_.end()};
    p.values["n_sv"] = {n_sv_.begin(), n_sv_.end()};
    p.values["sv"] = sv_;
    p.values["sv_coef"] = sv_coef_;
    p.values["rho"] = rho_;
    p.values["gamma"] = {gamma_};
    p.values["coef0"] = {coef0_};
    return p;
  }

  void restore(const ClassifierParameters& p) {
    const std::vector<double>& label = parameterArray(p, "label");
    const std::size_t classes = label.size();
    if (classes > static_cast<std::size_t>(kImpactClassCount)) badParameter(p, "label", "names more than three classes");
    label_.clear();
    for (double v : label) {
      if (v != 0.0 && v != 1.0 && v != 2.0) badParameter(p, "label", "must be 0, 1 or 2");
      if (std::find(label_.begin(), label_.end(), static_cast<int>(v)) != label_.end()) badParameter(p, "label", "names a class twice");
      label_.push_back(static_cast<int>(v));
    }
    const std::vector<double>& n_sv = parameterArray(p, "n_sv", classes);
    n_sv_.clear();
    std::size_t l = 0;
    for (double v : n_sv) {
      if (v != std::floor(v) || v < 0.0) badParameter(p, "n_sv", "must hold whole numbers ≥ 0");
      n_sv_.push_back(static_cast<int>(v));
      l += static_cast<std::size_t>(v);
    }
    const std::size_t pairs = classes * (classes - 1) / 2;
    if (pairs > 0) {
      sv_ = parameterArray(p, "sv", 2 * l);
      sv_coef_ = parameterArray(p, "sv_coef", (classes - 1) * l);
      rho_ = parameterArray(p, "rho", pairs);
    } else {
      sv_.clear();
      sv_coef_.clear();
      rho_.clear();
    }
    gamma_ = parameterScalar(p, "gamma");
    coef0_ = parameterScalar(p, "coef0");
    prepare();
  }

 private:
  static int pairIndex(int i, int j, int classes) { return i * classes - i * (i + 1) / 2 + (j - i - 1); }

  double kernel(double u1, double u2, double v1, double v2) const {
    if (kind_ == ClassifierKind::SvmQuadratic) {
      const double b = gamma_ * (u1 * v1 + u2 * v2) + coef0_;
      return b * b;
    }
    const double d1 = u1 - v1, d2 = u2 - v2;
    return std::exp(-gamma_ * (d1 * d1 + d2 * d2));
  }

  void prepare() {
    sv_class_.clear();
    for (std::size_t c = 0; c < n_sv_.size(); ++c) sv_class_.insert(sv_class_.end(), static_cast<std::size_t>(n_sv_[c]), static_cast<int>(c));
    const int classes = static_cast<int>(label_.size());
    const std::size_t l = sv_class_.size();
    pair_w_.assign(rho_.size(), Features{0.0, 0.0});
    if (kind_ != ClassifierKind::SvmLinear) return;
    for (std::size_t s = 0; s < l; ++s) {
      const int i = sv_class_[s];
      for (int j = 0; j < classes; ++j) {
        if (j == i) continue;
        const int row = i < j ? j - 1 : j;
        Features& w = pair_w_[static_cast<std::size_t>(pairIndex(std::min(i, j), std::max(i, j), classes))];
        w[0] += sv_coef_[static_cast<std::size_t>(row) * l + s] * sv_[2 * s];
        w[1] += sv_coef_[static_cast<std::size_t>(row) * l + s] * sv_[2 * s + 1];
      }
    }
  }

  ClassifierKind kind_;
  double c_ = 1.0, gamma_ = 0.5, coef0_ = 1.0;
  std::vector<int> label_;  // ImpactClass of libsvm's class i
  std::vector<int> n_sv_;
  std::vector<double> sv_;       // 2 per support vector
  std::vector<double> sv_coef_;  // (classes − 1) × l
  std::vector<double> rho_;
  std::vector<int> sv_class_;    // libsvm class of each support vector
  std::vector<Features> pair_w_;  // linear kernel: Σ α_s s of each pair
};

}  // namespace

std::unique_ptr<Classifier> makeSvm(ClassifierKind kind, const ClassifierOptions& options) {
  return std::make_unique<Svm>(kind, options);
}

std::unique_ptr<Classifier> restoreSvm(const ClassifierParameters& p) {
  auto svm = std::make_unique<Svm>(p.kind, ClassifierOptions{});
  svm->restore(p);
  return svm;
}

}  // namespace ridescope::impact::detail
