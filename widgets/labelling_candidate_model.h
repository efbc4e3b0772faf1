#pragma once
// The rows of the labelling tool's candidate list: every candidate window of the shown ride
// (label_candidates.h) and every label of it, one row each (a label within half a window of
// a candidate's peak is that candidate's). Columns: time, label, x1, x2, the model's class
// and its confidence. Sorting is by value (SortRole); the review queue's order (ReviewRole)
// puts rows not labelled yet first, the least certain of them first (Prediction::confidence).

#include "importers/labels_file.h"
#include "ridescope/engine/impact/classifier.h"

#include <QAbstractTableModel>

#include <optional>
#include <vector>

namespace ridescope {

struct LabellingRow {
  double t_s = 0.0;        // where a label goes: the candidate's peak, or the label's time
  double t_start_s = 0.0;  // the window shaded when the row is selected
  double t_end_s = 0.0;
  bool candidate = false;  // found by the threshold or the model (else a label only)
  bool above_threshold = false;
  bool flagged = false;
  impact::Features x{};    // NaN where the ride has no window there
  std::optional<impact::Prediction> prediction;
  std::optional<ImpactLabel> label;
};

class LabellingCandidateModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { TimeColumn, LabelColumn, X1Column, X2Column, ModelColumn, ConfidenceColumn, ColumnCount };
  enum Role { SortRole = Qt::UserRole + 1, ReviewRole };

  using QAbstractTableModel::QAbstractTableModel;

  void setRows(std::vector<LabellingRow> rows);
  const std::vector<LabellingRow>& rows() const { return rows_; }
  const LabellingRow* row(int index) const;
  // The row of a label or candidate at t (within `tolerance_s`); -1 when none.
  int rowAt(double t_s, double tolerance_s) const;
  // Sets or clears the label of a row (data changes, rows keep their places).
  void setLabel(int index, const std::optional<ImpactLabel>& label);
  // Adds a row for a label that no row holds; returns its index.
  int addRow(const LabellingRow& row);
  // Labels shown but not editable (a ride file that changed since it was labelled).
  void setReadOnly(bool read_only);
  bool readOnly() const { return read_only_; }

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

 private:
  std::vector<LabellingRow> rows_;
  bool read_only_ = false;
};

}  // namespace ridescope
