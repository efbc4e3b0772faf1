#pragma once
// Training the impact classifier from the labels (section 4.6.2): choose one of the nine
// classifiers of Table 4.4 and the k of the k-fold cross-validation, run it in a worker
// thread with progress and cancel, and see the confusion matrix with TPR and PPV (Table
// 4.5), the scatter of the training set in the x1–x2 plane (Figure 4.10), the decision
// surface of the trained classifier and those of all nine (Figure 4.13). The model trained
// on the whole set can be saved as a model file and used: the candidates of the labelling
// tool and the open rides' impact detection are redone with it.

#include "app/training_task.h"

#include <QDialog>
#include <QList>
#include <QPointer>

#include <memory>

class QCheckBox;
class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTabWidget;
class QTableWidget;

namespace ridescope {

class DecisionSurfaceView;
class LabellingController;

class TrainingDialog : public QDialog {
  Q_OBJECT
 public:
  explicit TrainingDialog(LabellingController* labelling, QWidget* parent = nullptr);
  ~TrainingDialog() override;

  void setClassifier(impact::ClassifierKind kind);
  impact::ClassifierKind classifier() const;
  void setFolds(int k);
  int folds() const;

  // Starts the cross-validation and training of the label set as it is now.
  void run();
  void cancel();
  bool running() const { return task_ != nullptr; }
  std::shared_ptr<const TrainingOutcome> outcome() const { return outcome_; }

  // Writes the trained model (importers/impact_model_file.h); false and `error` on failure.
  bool saveModel(const QString& path, QString* error = nullptr);
  // The trained model for the candidates and the open rides' detection.
  void useModel();

  QComboBox* classifierBox() const { return classifier_; }
  QSpinBox* foldsBox() const { return folds_; }
  QSpinBox* neighboursBox() const { return neighbours_; }
  QPushButton* runButton() const { return run_; }
  QPushButton* cancelButton() const { return cancel_; }
  QPushButton* saveButton() const { return save_; }
  QPushButton* useButton() const { return use_; }
  QProgressBar* progressBar() const { return progress_; }
  QTableWidget* confusionTable() const { return confusion_; }
  QLabel* summaryLabel() const { return summary_; }
  QLabel* errorLabel() const { return error_; }
  QTabWidget* tabs() const { return tabs_; }
  DecisionSurfaceView* scatterView() const { return scatter_; }
  DecisionSurfaceView* surfaceView() const { return surface_; }
  const QList<DecisionSurfaceView*>& allSurfaces() const { return all_; }

 Q_SIGNALS:
  void trainingFinished(bool ok, const QString& error);

 private:
  void showOutcome();
  void updateOptions();

  LabellingController* labelling_;
  QPointer<TrainTask> task_;
  std::shared_ptr<const TrainingOutcome> outcome_;

  QComboBox* classifier_;
  QSpinBox* folds_;
  QSpinBox* neighbours_;
  QSpinBox* leaves_;
  QCheckBox* service_;
  QPushButton* run_;
  QPushButton* cancel_;
  QProgressBar* progress_;
  QLabel* summary_;
  QLabel* error_;
  QTableWidget* confusion_;
  QLabel* accuracy_;
  QTabWidget* tabs_;
  DecisionSurfaceView* scatter_;
  DecisionSurfaceView* surface_;
  QList<DecisionSurfaceView*> all_;
  QPushButton* save_;
  QPushButton* use_;
};

}  // namespace ridescope
