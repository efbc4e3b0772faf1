#include "widgets/labelling_candidate_model.h"

#include "widgets/labelling_palette.h"

#include <QBrush>
#include <QFont>
#include <QLocale>

#include <cmath>
#include <limits>

namespace ridescope {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double confidenceOf(const LabellingRow& r) { return r.prediction ? r.prediction->confidence() : kNaN; }

}  // namespace

void LabellingCandidateModel::setRows(std::vector<LabellingRow> rows) {
  beginResetModel();
  rows_ = std::move(rows);
  endResetModel();
}

const LabellingRow* LabellingCandidateModel::row(int index) const {
  if (index < 0 || index >= static_cast<int>(rows_.size())) return nullptr;
  return &rows_[static_cast<std::size_t>(index)];
}

int LabellingCandidateModel::rowAt(double t_s, double tolerance_s) const {
  int best = -1;
  double best_d = tolerance_s;
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    const LabellingRow& r = rows_[i];
    const double d = std::abs((r.label ? r.label->t_s : r.t_s) - t_s);
    if (d <= best_d && (best < 0 || d < best_d)) {
      best = static_cast<int>(i);
      best_d = d;
    }
  }
  return best;
}

void LabellingCandidateModel::setLabel(int index, const std::optional<ImpactLabel>& label) {
  if (!row(index)) return;
  rows_[static_cast<std::size_t>(index)].label = label;
  Q_EMIT dataChanged(this->index(index, 0), this->index(index, ColumnCount - 1));
}

int LabellingCandidateModel::addRow(const LabellingRow& r) {
  const int at = static_cast<int>(rows_.size());
  beginInsertRows({}, at, at);
  rows_.push_back(r);
  endInsertRows();
  return at;
}

void LabellingCandidateModel::setReadOnly(bool read_only) {
  if (read_only == read_only_) return;
  read_only_ = read_only;
  if (!rows_.empty()) Q_EMIT dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
}

int LabellingCandidateModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int LabellingCandidateModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant LabellingCandidateModel::data(const QModelIndex& index, int role) const {
  const LabellingRow* r = row(index.row());
  if (!r) return {};
  const int column = index.column();
  const QLocale locale;
  const double time = r->label ? r->label->t_s : r->t_s;
  if (role == SortRole || role == ReviewRole) {
    if (role == ReviewRole) {
      // Not labelled first, each part from the least certain; rows without a prediction last.
      const double c = confidenceOf(*r);
      return (r->label ? 4.0 : 0.0) + (std::isfinite(c) ? c : 2.0) + time * 1e-9;
    }
    switch (column) {
      case TimeColumn: return time;
      case LabelColumn: return r->label ? static_cast<int>(r->label->label) : -1;
      case X1Column: return std::isfinite(r->x[0]) ? r->x[0] : -1e300;
      case X2Column: return std::isfinite(r->x[1]) ? r->x[1] : -1e300;
      case ModelColumn: return r->prediction ? static_cast<int>(r->prediction->label) : -1;
      case ConfidenceColumn: return std::isfinite(confidenceOf(*r)) ? confidenceOf(*r) : 2.0;
      default: return {};
    }
  }
  if (role == Qt::DisplayRole) {
    switch (column) {
      case TimeColumn: return locale.toString(time, 'f', 2);
      case LabelColumn: return r->label ? ImpactClassNames::name(r->label->label) : QString();
      case X1Column: return std::isfinite(r->x[0]) ? locale.toString(r->x[0], 'f', 2) : QString();
      case X2Column: return std::isfinite(r->x[1]) ? locale.toString(r->x[1], 'f', 2) : QString();
      case ModelColumn: return r->prediction ? ImpactClassNames::name(r->prediction->label) : QString();
      case ConfidenceColumn:
        return r->prediction ? locale.toString(100.0 * r->prediction->confidence(), 'f', 0) + QStringLiteral(" %")
                             : QString();
      default: return {};
    }
  }
  if (role == Qt::TextAlignmentRole) {
    return column == LabelColumn || column == ModelColumn ? QVariant(Qt::AlignLeft | Qt::AlignVCenter)
                                                          : QVariant(Qt::AlignRight | Qt::AlignVCenter);
  }
  if (role == Qt::ForegroundRole) {
    if (column == LabelColumn && r->label) return QBrush(read_only_ ? QColor(130, 130, 130) : impactClassColour(r->label->label));
    if (column == ModelColumn && r->prediction) return QBrush(impactClassColour(r->prediction->label));
    return {};
  }
  if (role == Qt::FontRole && column == LabelColumn && r->label) {
    QFont bold;
    bold.setBold(true);
    bold.setItalic(read_only_);
    return bold;
  }
  if (role == Qt::ToolTipRole) {
    if (column == LabelColumn && r->label) {
      return tr("%1 by %2 at %3").arg(ImpactClassNames::name(r->label->label),
                                      r->label->author.empty() ? tr("unknown") : QString::fromStdString(r->label->author),
                                      QString::fromStdString(r->label->timestamp));
    }
    if (!r->candidate) return tr("A label away from every candidate window");
    if (r->above_threshold && r->flagged) return tr("Above the service-load threshold and flagged by the model");
    if (r->flagged) return tr("Flagged by the model");
    return tr("Above the service-load threshold");
  }
  return {};
}

QVariant LabellingCandidateModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal) return {};
  if (role == Qt::DisplayRole) {
    switch (section) {
      case TimeColumn: return tr("Time [s]");
      case LabelColumn: return tr("Label");
      case X1Column: return tr("x1");
      case X2Column: return tr("x2");
      case ModelColumn: return tr("Model");
      case ConfidenceColumn: return tr("Confidence");
      default: return {};
    }
  }
  if (role == Qt::ToolTipRole) {
    switch (section) {
      case X1Column: return tr("Standardised peak-to-peak angular wheel acceleration (eq. 4.8)");
      case X2Column: return tr("Standardised peak-to-peak suspension travel velocity (eq. 4.8)");
      case ModelColumn: return tr("The class the current model predicts");
      case ConfidenceColumn: return tr("The model's score of its class minus the next best");
      default: return {};
    }
  }
  return {};
}

}  // namespace ridescope
