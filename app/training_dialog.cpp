#include "app/training_dialog.h"

#include "app/labelling_controller.h"
#include "app/settings.h"
#include "importers/impact_model_file.h"
#include "widgets/decision_surface_view.h"
#include "widgets/labelling_palette.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>
#include <set>

namespace ridescope {
namespace {

QString percent(double fraction) {
  return std::isfinite(fraction) ? QLocale().toString(100.0 * fraction, 'f', 1) : QStringLiteral("–");
}

QTableWidgetItem* cell(const QString& text, bool bold = false, const QColor& background = {}) {
  auto* item = new QTableWidgetItem(text);
  item->setTextAlignment(Qt::AlignCenter);
  item->setFlags(Qt::ItemIsEnabled);
  if (bold) {
    QFont f = item->font();
    f.setBold(true);
    item->setFont(f);
  }
  if (background.isValid()) item->setBackground(background);
  return item;
}

}  // namespace

TrainingDialog::TrainingDialog(LabellingController* labelling, QWidget* parent)
    : QDialog(parent),
      labelling_(labelling),
      classifier_(new QComboBox(this)),
      folds_(new QSpinBox(this)),
      neighbours_(new QSpinBox(this)),
      leaves_(new QSpinBox(this)),
      service_(new QCheckBox(tr("The labelled rides' other windows are service loads"), this)),
      run_(new QPushButton(tr("Run cross-validation"), this)),
      cancel_(new QPushButton(tr("Cancel"), this)),
      progress_(new QProgressBar(this)),
      summary_(new QLabel(this)),
      error_(new QLabel(this)),
      confusion_(new QTableWidget(4, 4, this)),
      accuracy_(new QLabel(this)),
      tabs_(new QTabWidget(this)),
      scatter_(new DecisionSurfaceView(this)),
      surface_(new DecisionSurfaceView(this)),
      save_(new QPushButton(tr("Save model…"), this)),
      use_(new QPushButton(tr("Use the model and re-detect open rides"), this)) {
  setObjectName(QStringLiteral("TrainingDialog"));
  setWindowTitle(tr("Train the impact classifier"));
  resize(1280, 780);

  for (impact::ClassifierKind k : impact::kAllClassifierKinds)
    classifier_->addItem(ImpactClassNames::classifier(k), static_cast<int>(k));
  setClassifier(impact::ClassifierKind::DecisionTree);  // the thesis' choice (section 4.6.2)
  folds_->setRange(2, 20);
  folds_->setValue(5);  // "the number of subsets was set to k = 5"
  folds_->setToolTip(tr("Stratified k-fold cross-validation: each class dealt into k folds"));
  neighbours_->setRange(1, impact::kMaxNearestNeighbours);
  neighbours_->setValue(impact::ClassifierOptions{}.knn_k);
  leaves_->setRange(2, 64);
  leaves_->setValue(impact::ClassifierOptions{}.tree_max_leaves);  // Figure 4.14: four leaves
  service_->setChecked(true);
  service_->setToolTip(tr("Section 4.5.3: the rides' windows away from every label and every unlabelled candidate "
                          "join the training set as service loads"));

  auto* options = new QGroupBox(tr("Classifier"), this);
  auto* form = new QFormLayout(options);
  form->addRow(tr("Method:"), classifier_);
  form->addRow(tr("Folds k:"), folds_);
  form->addRow(tr("Nearest neighbours k:"), neighbours_);
  form->addRow(tr("Tree leaves at most:"), leaves_);
  form->addRow(service_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(run_);
  buttons->addWidget(cancel_);
  form->addRow(buttons);
  progress_->setRange(0, 100);
  progress_->setValue(0);
  progress_->setTextVisible(true);
  form->addRow(progress_);
  cancel_->setEnabled(false);

  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  error_->setWordWrap(true);
  QPalette red = error_->palette();
  red.setColor(QPalette::WindowText, QColor(180, 30, 30));
  error_->setPalette(red);
  error_->hide();

  auto* matrix = new QGroupBox(tr("Confusion matrix (Table 4.5)"), this);
  auto* matrix_layout = new QVBoxLayout(matrix);
  QStringList columns, rows;
  for (int c = 0; c < impact::kImpactClassCount; ++c) {
    columns << ImpactClassNames::plural(static_cast<impact::ImpactClass>(c));
    rows << ImpactClassNames::plural(static_cast<impact::ImpactClass>(c));
  }
  columns << tr("TPR (%)");
  rows << tr("PPV (%)");
  confusion_->setHorizontalHeaderLabels(columns);
  confusion_->setVerticalHeaderLabels(rows);
  confusion_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  confusion_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  confusion_->horizontalHeader()->setDefaultAlignment(Qt::Alignment(Qt::AlignCenter | Qt::TextWordWrap));
  confusion_->horizontalHeader()->setMinimumHeight(confusion_->fontMetrics().height() * 3);
  confusion_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  confusion_->setSelectionMode(QAbstractItemView::NoSelection);
  confusion_->setFocusPolicy(Qt::NoFocus);
  confusion_->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
  confusion_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  confusion_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  confusion_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Maximum);
  auto* axes = new QLabel(tr("Rows: actual class; columns: predicted class. TPR = correct / actual, PPV = correct / "
                             "predicted; the corner is the accuracy. Out-of-fold predictions of every observation."),
                          matrix);
  axes->setWordWrap(true);
  QPalette grey = axes->palette();
  grey.setColor(QPalette::WindowText, QColor(90, 90, 90));
  axes->setPalette(grey);
  QFont big = accuracy_->font();
  big.setPointSizeF(big.pointSizeF() * 1.15);
  big.setBold(true);
  accuracy_->setFont(big);
  accuracy_->setWordWrap(true);
  matrix_layout->addWidget(confusion_);
  matrix_layout->addWidget(accuracy_);
  matrix_layout->addWidget(axes);

  auto* left = new QWidget(this);
  auto* left_layout = new QVBoxLayout(left);
  left_layout->setContentsMargins(0, 0, 0, 0);
  left_layout->addWidget(options);
  left_layout->addWidget(summary_);
  left_layout->addWidget(error_);
  left_layout->addWidget(matrix);
  left_layout->addStretch(1);

  scatter_->setTitle(tr("Training set (Figure 4.10)"));
  surface_->setTitle(tr("Decision surface"));
  tabs_->addTab(scatter_, tr("Training set"));
  tabs_->addTab(surface_, tr("Decision surface"));
  auto* grid_page = new QWidget(this);
  auto* grid = new QGridLayout(grid_page);
  grid->setSpacing(4);
  grid->setContentsMargins(4, 4, 4, 4);
  for (std::size_t i = 0; i < impact::kAllClassifierKinds.size(); ++i) {
    auto* v = new DecisionSurfaceView(grid_page);
    v->setCompact(true);
    v->setTitle(ImpactClassNames::classifier(impact::kAllClassifierKinds[i]));
    grid->addWidget(v, static_cast<int>(i) / 3, static_cast<int>(i) % 3);
    all_.append(v);
  }
  tabs_->addTab(grid_page, tr("All classifiers (Figure 4.13)"));

  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(left);
  split->addWidget(tabs_);
  split->setStretchFactor(0, 0);
  split->setStretchFactor(1, 1);
  split->setSizes({430, 850});

  auto* bottom = new QDialogButtonBox(this);
  bottom->addButton(save_, QDialogButtonBox::ActionRole);
  bottom->addButton(use_, QDialogButtonBox::ActionRole);
  QPushButton* close = bottom->addButton(QDialogButtonBox::Close);
  save_->setEnabled(false);
  use_->setEnabled(false);
  use_->setToolTip(tr("The labelling tool's candidates and the impact detection of the open rides use the trained "
                      "model"));

  auto* column = new QVBoxLayout(this);
  column->addWidget(split, 1);
  column->addWidget(bottom);

  connect(classifier_, &QComboBox::currentIndexChanged, this, [this](int) { updateOptions(); });
  connect(run_, &QPushButton::clicked, this, &TrainingDialog::run);
  connect(cancel_, &QPushButton::clicked, this, &TrainingDialog::cancel);
  connect(close, &QPushButton::clicked, this, &QDialog::close);
  connect(use_, &QPushButton::clicked, this, &TrainingDialog::useModel);
  connect(save_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save impact model"), Settings::last_folder.value(),
                                                      tr("Impact models (*.json)"));
    if (path.isEmpty()) return;
    QString error;
    if (!saveModel(path, &error)) QMessageBox::warning(this, tr("Cannot save the model"), error);
  });
  updateOptions();
  showOutcome();
}

TrainingDialog::~TrainingDialog() {
  if (task_) task_->cancel();
}

void TrainingDialog::setClassifier(impact::ClassifierKind kind) {
  classifier_->setCurrentIndex(classifier_->findData(static_cast<int>(kind)));
}

impact::ClassifierKind TrainingDialog::classifier() const {
  return static_cast<impact::ClassifierKind>(classifier_->currentData().toInt());
}

void TrainingDialog::setFolds(int k) { folds_->setValue(k); }
int TrainingDialog::folds() const { return folds_->value(); }

void TrainingDialog::updateOptions() {
  neighbours_->setEnabled(classifier() == impact::ClassifierKind::NearestNeighbour);
  leaves_->setEnabled(classifier() == impact::ClassifierKind::DecisionTree);
}

void TrainingDialog::run() {
  if (task_) return;
  labelling_->saveNow();
  TrainingRequest request;
  request.labels = labelling_->labels();
  request.set_options.service_windows = service_->isChecked();
  request.set_options.candidate_threshold_z = labelling_->threshold();
  request.kind = classifier();
  request.options.knn_k = neighbours_->value();
  request.options.tree_max_leaves = leaves_->value();
  request.folds = folds_->value();
  auto* task = new TrainTask(std::move(request));
  task_ = task;
  run_->setEnabled(false);
  cancel_->setEnabled(true);
  save_->setEnabled(false);
  use_->setEnabled(false);
  error_->hide();
  progress_->setValue(0);
  connect(task, &Task::progressChanged, this, [this](double f) { progress_->setValue(static_cast<int>(100.0 * f)); });
  connect(task, &Task::finished, this, [this, task](bool ok, const QString& error) {
    if (ok) outcome_ = task->outcome();
    task_ = nullptr;
    run_->setEnabled(true);
    cancel_->setEnabled(false);
    if (ok) {
      progress_->setValue(100);
    } else {
      progress_->setValue(0);
      error_->setText(error.isEmpty() ? tr("Canceled.") : tr("Cannot train: %1").arg(error));
      error_->show();
    }
    showOutcome();
    Q_EMIT trainingFinished(ok, error);
  });
  task->start();
}

void TrainingDialog::cancel() {
  if (task_) task_->cancel();
}

void TrainingDialog::showOutcome() {
  const bool have = outcome_ != nullptr;
  save_->setEnabled(have);
  use_->setEnabled(have);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) confusion_->setItem(r, c, cell(QString()));
  if (!have) {
    summary_->setText(labelling_->labels().eventCount() == 0
                          ? tr("No labels yet: label candidates in the Labels dock, then run the cross-validation.")
                          : tr("%1 in %2. Run the cross-validation to train.")
                                .arg(tr("%n label(s)", "", static_cast<int>(labelling_->labels().eventCount())),
                                     tr("%n ride(s)", "", static_cast<int>(labelling_->labels().rides.size()))));
    accuracy_->clear();
    scatter_->setTrainingSet({});
    surface_->setTrainingSet({});
    surface_->setGrid({});
    for (DecisionSurfaceView* v : std::as_const(all_)) {
      v->setTrainingSet({});
      v->setGrid({});
    }
    return;
  }
  const TrainingOutcome& o = *outcome_;
  const auto counts = o.set.set.classCounts();
  std::set<std::size_t> rides(o.windows.ride.begin(), o.windows.ride.end());
  QString text = tr("Training set: %1 windows from %2, %3 service loads, %4 mild and %5 severe special events.")
                     .arg(o.set.set.size())
                     .arg(tr("%n ride(s)", "", static_cast<int>(rides.size())))
                     .arg(counts[0])
                     .arg(counts[1])
                     .arg(counts[2]);
  if (!o.windows.notes.empty()) {
    text += u'\n' + tr("Left out: %1").arg(QString::fromStdString(o.windows.notes.front()));
    if (o.windows.notes.size() > 1) text += u' ' + tr("(and %n more)", "", static_cast<int>(o.windows.notes.size() - 1));
  }
  summary_->setText(text);

  const impact::ConfusionMatrix& m = o.cv.confusion;
  for (int a = 0; a < impact::kImpactClassCount; ++a) {
    for (int p = 0; p < impact::kImpactClassCount; ++p) {
      const std::size_t n = m.counts[static_cast<std::size_t>(a)][static_cast<std::size_t>(p)];
      const QColor tint = a == p ? impactClassFill(static_cast<impact::ImpactClass>(a))
                                 : (n > 0 ? QColor(250, 225, 225) : QColor());
      confusion_->setItem(a, p, cell(QLocale().toString(static_cast<qulonglong>(n)), a == p, tint));
    }
    confusion_->setItem(a, 3, cell(percent(m.tpr(static_cast<impact::ImpactClass>(a)))));
    confusion_->setItem(3, a, cell(percent(m.ppv(static_cast<impact::ImpactClass>(a)))));
  }
  confusion_->setItem(3, 3, cell(percent(m.accuracy()), true));
  accuracy_->setText(tr("%1: accuracy %2 % in %3-fold cross-validation")
                         .arg(ImpactClassNames::classifier(o.cv.kind), percent(m.accuracy()))
                         .arg(o.cv.folds));

  std::vector<bool> wrong(o.set.set.size(), false);
  for (std::size_t k = 0; k < wrong.size() && k < o.cv.predicted.size(); ++k) wrong[k] = o.cv.predicted[k] != o.set.set.y[k];
  scatter_->setTrainingSet(o.set.set);
  scatter_->setGrid({});
  scatter_->setRange(o.range);
  surface_->setTrainingSet(o.set.set, wrong);
  surface_->setTitle(tr("Decision surface: %1").arg(ImpactClassNames::classifier(o.cv.kind)));
  if (!o.surfaces.empty()) surface_->setGrid(o.surfaces.front().grid);
  for (std::size_t i = 0; i < impact::kAllClassifierKinds.size(); ++i) {
    DecisionSurfaceView* v = all_[static_cast<int>(i)];
    v->setTrainingSet(o.set.set);
    v->setRange(o.range);
    v->setGrid({});
    for (const TrainingOutcome::Surface& s : o.surfaces) {
      if (s.kind != impact::kAllClassifierKinds[i]) continue;
      v->setGrid(s.grid);
      v->setToolTip(s.error);
    }
  }
}

bool TrainingDialog::saveModel(const QString& path, QString* error) {
  if (!outcome_) return false;
  ImpactTrainingSummary summary;
  summary.class_counts = outcome_->set.set.classCounts();
  summary.cv_folds = outcome_->cv.folds;
  summary.cv_accuracy = outcome_->cv.confusion.accuracy();
  summary.created = currentModelTimestamp();
  summary.source = QFileInfo(labelling_->labelsPath()).fileName().toStdString();
  try {
    saveImpactModelFile(QFile::encodeName(path).toStdString(), outcome_->model, summary);
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  Settings::last_folder.setValue(QFileInfo(path).absolutePath());
  return true;
}

void TrainingDialog::useModel() {
  if (!outcome_) return;
  auto model = std::make_shared<const impact::ImpactModel>(outcome_->model);
  labelling_->setModel(model, tr("trained %1").arg(ImpactClassNames::classifier(outcome_->cv.kind)));
  labelling_->redetectOpenRides(model);
}

}  // namespace ridescope
