#pragma once
// One colour and one name per impact class (section 4.5: service loads, mild and severe
// special events), shared by the label markers on the plots, the candidate list, the
// scatter of the training set (Figure 4.10) and the decision surfaces (Figure 4.13).

#include "ridescope/engine/impact/classifier.h"

#include <QColor>
#include <QCoreApplication>
#include <QString>

#include <array>
#include <cstddef>

namespace ridescope {

inline QColor impactClassColour(impact::ImpactClass c) {
  static const std::array<QColor, impact::kImpactClassCount> kColours = {
      QColor(76, 114, 176),  // service loads: blue
      QColor(230, 140, 30),  // mild special events: orange
      QColor(200, 40, 40),   // severe special events: red
  };
  const auto i = static_cast<std::size_t>(c);
  return i < kColours.size() ? kColours[i] : QColor(128, 128, 128);
}

// The light fill of a class region in a decision surface.
inline QColor impactClassFill(impact::ImpactClass c) {
  QColor fill = impactClassColour(c);
  return QColor::fromHsvF(fill.hsvHueF(), 0.22, 1.0);
}

class ImpactClassNames {
  Q_DECLARE_TR_FUNCTIONS(ImpactClassNames)
 public:
  // "Service load", "Mild event", "Severe event".
  static QString name(impact::ImpactClass c) {
    switch (c) {
      case impact::ImpactClass::Service: return tr("Service load");
      case impact::ImpactClass::Mild: return tr("Mild event");
      case impact::ImpactClass::Severe: return tr("Severe event");
    }
    return {};
  }
  // The short tag of a marker on the plots: "service", "mild", "severe".
  static QString tag(impact::ImpactClass c) {
    switch (c) {
      case impact::ImpactClass::Service: return tr("service");
      case impact::ImpactClass::Mild: return tr("mild");
      case impact::ImpactClass::Severe: return tr("severe");
    }
    return {};
  }
  // Plural for legends: "Service loads", "Mild special events", "Severe special events".
  static QString plural(impact::ImpactClass c) {
    switch (c) {
      case impact::ImpactClass::Service: return tr("Service loads");
      case impact::ImpactClass::Mild: return tr("Mild special events");
      case impact::ImpactClass::Severe: return tr("Severe special events");
    }
    return {};
  }
  // A classifier of Table 4.4 by its number there and name: "#2 Decision tree".
  static QString classifier(impact::ClassifierKind kind) {
    switch (kind) {
      case impact::ClassifierKind::LogisticRegression: return tr("#1 Logistic regression");
      case impact::ClassifierKind::DecisionTree: return tr("#2 Decision tree");
      case impact::ClassifierKind::LinearDiscriminant: return tr("#3 Linear discriminant");
      case impact::ClassifierKind::QuadraticDiscriminant: return tr("#4 Quadratic discriminant");
      case impact::ClassifierKind::NaiveBayes: return tr("#5 Naive Bayes");
      case impact::ClassifierKind::SvmLinear: return tr("#6 SVM (linear)");
      case impact::ClassifierKind::NearestNeighbour: return tr("#7 k nearest neighbours");
      case impact::ClassifierKind::SvmQuadratic: return tr("#8 SVM (quadratic)");
      case impact::ClassifierKind::SvmGaussian: return tr("#9 SVM (Gaussian)");
    }
    return {};
  }
};

}  // namespace ridescope
