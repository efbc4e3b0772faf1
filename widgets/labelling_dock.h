#pragma once
// The labelling tool's dock (section 4.5.3): the candidate list of the shown ride, sortable
// by time, label, features and the model's confidence, or ordered as the review queue (the
// windows the model is least certain about first, those labelled already last); the labels
// file and its save state; a warning when the ride file has changed since it was labelled;
// the service-load threshold of the candidates and the author of new labels; and buttons
// for the labelling actions (keys 0, 1, 2, N, P, undo and redo), which the controller owns.
// The dock shows and selects; what a selection or a key does is the controller's.

#include "widgets/labelling_candidate_model.h"

#include <QList>
#include <QWidget>

class QAction;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSortFilterProxyModel;
class QTableView;
class QVBoxLayout;

namespace ridescope {

class LabellingDock : public QWidget {
  Q_OBJECT
 public:
  explicit LabellingDock(QWidget* parent = nullptr);

  LabellingCandidateModel* candidates() const { return model_; }
  QTableView* table() const { return table_; }

  // The open rides that can be shown (id, name) and the one shown.
  void setRides(const QList<QPair<int, QString>>& rides, int current);
  int shownRide() const;
  QComboBox* rideBox() const { return ride_box_; }

  void setFileText(const QString& text);
  QString fileText() const;
  void setStatus(const QString& text, bool error);
  QString statusText() const;
  // Empty hides the warning; `offer_new_version` shows the button to label the new file.
  void setWarning(const QString& text, bool offer_new_version = false);
  QString warningText() const;
  bool warningShown() const;
  QPushButton* newVersionButton() const { return new_version_; }
  void setSummary(const QString& text);
  QString summaryText() const;

  void setThreshold(double z);
  double threshold() const;
  void setAuthor(const QString& author);
  QString author() const;

  bool reviewQueue() const;
  void setReviewQueue(bool on);

  // The candidate-model row selected (-1: none) and moving through the list as shown.
  int currentRow() const;
  void selectRow(int model_row);
  bool selectNext();
  bool selectPrevious();
  // The model rows in the order the list shows them.
  QList<int> shownOrder() const;

  // The controller's actions as buttons, a row each list (labels; navigation, undo, redo).
  void setActions(const QList<QList<QAction*>>& rows);

 Q_SIGNALS:
  void rideChosen(int ride_id);
  void currentRowChanged(int model_row);  // -1: none
  void thresholdChanged(double z);
  void authorChanged(const QString& author);
  void reviewQueueToggled(bool on);
  void newVersionRequested();

 private:
  void applyOrder();
  void showModelColumns();
  bool step(int direction);

  LabellingCandidateModel* model_;
  QSortFilterProxyModel* proxy_;
  QComboBox* ride_box_;
  QLabel* file_label_;
  QLabel* status_label_;
  QLabel* warning_;
  QPushButton* new_version_;
  QWidget* warning_row_;
  QDoubleSpinBox* threshold_;
  QLineEdit* author_;
  QCheckBox* review_;
  QLabel* summary_;
  QTableView* table_;
  QVBoxLayout* buttons_;
  bool ordering_ = false;
};

}  // namespace ridescope
