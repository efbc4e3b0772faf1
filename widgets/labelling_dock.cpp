#include "widgets/labelling_dock.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSortFilterProxyModel>
#include <QStyle>
#include <QTableView>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

namespace ridescope {

LabellingDock::LabellingDock(QWidget* parent)
    : QWidget(parent),
      model_(new LabellingCandidateModel(this)),
      proxy_(new QSortFilterProxyModel(this)),
      ride_box_(new QComboBox(this)),
      file_label_(new QLabel(this)),
      status_label_(new QLabel(this)),
      warning_(new QLabel(this)),
      new_version_(new QPushButton(tr("Label the changed file anew"), this)),
      warning_row_(new QWidget(this)),
      threshold_(new QDoubleSpinBox(this)),
      author_(new QLineEdit(this)),
      review_(new QCheckBox(tr("Review queue"), this)),
      summary_(new QLabel(this)),
      table_(new QTableView(this)),
      buttons_(new QVBoxLayout) {
  setObjectName(QStringLiteral("LabellingDock"));
  auto* column = new QVBoxLayout(this);
  column->setContentsMargins(6, 6, 6, 6);
  column->setSpacing(6);

  auto* form = new QFormLayout;
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  form->setContentsMargins(0, 0, 0, 0);
  ride_box_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  ride_box_->setMinimumContentsLength(16);
  form->addRow(tr("Ride:"), ride_box_);
  auto* file_row = new QHBoxLayout;
  file_label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  file_label_->setMinimumWidth(10);
  file_row->addWidget(file_label_, 1);
  file_row->addWidget(status_label_);
  form->addRow(tr("Labels file:"), file_row);
  author_->setPlaceholderText(tr("your name or initials"));
  author_->setToolTip(tr("Recorded with every label you set"));
  form->addRow(tr("Author:"), author_);
  column->addLayout(form);

  // The warning of a ride file that changed since it was labelled.
  auto* warning_layout = new QHBoxLayout(warning_row_);
  warning_layout->setContentsMargins(8, 6, 8, 6);
  warning_row_->setAutoFillBackground(true);
  QPalette warn = warning_row_->palette();
  warn.setColor(QPalette::Window, QColor(255, 243, 205));
  warn.setColor(QPalette::WindowText, QColor(102, 77, 3));
  warning_row_->setPalette(warn);
  auto* icon = new QLabel(warning_row_);
  icon->setPixmap(style()->standardIcon(QStyle::SP_MessageBoxWarning).pixmap(20, 20));
  icon->setAlignment(Qt::AlignTop);
  warning_->setWordWrap(true);
  warning_layout->addWidget(icon);
  warning_layout->addWidget(warning_, 1);
  warning_layout->addWidget(new_version_, 0, Qt::AlignVCenter);
  warning_row_->hide();
  column->addWidget(warning_row_);

  auto* filter_row = new QHBoxLayout;
  threshold_->setRange(0.0, 50.0);
  threshold_->setDecimals(1);
  threshold_->setSingleStep(0.5);
  threshold_->setValue(2.0);
  threshold_->setPrefix(tr("z ≥ "));
  threshold_->setToolTip(tr("A window is a candidate when x1 or x2 reaches this many standard deviations, or when "
                            "the model classifies it as a special event"));
  filter_row->addWidget(new QLabel(tr("Candidates:"), this));
  filter_row->addWidget(threshold_);
  review_->setToolTip(tr("Windows not labelled yet first, those the model is least certain about first"));
  filter_row->addWidget(review_);
  filter_row->addStretch(1);
  filter_row->addWidget(summary_);
  column->addLayout(filter_row);

  proxy_->setSourceModel(model_);
  proxy_->setSortRole(LabellingCandidateModel::SortRole);
  proxy_->setDynamicSortFilter(false);  // a row labelled stays where it is
  table_->setModel(proxy_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSortingEnabled(true);
  table_->sortByColumn(LabellingCandidateModel::TimeColumn, Qt::AscendingOrder);
  table_->verticalHeader()->hide();
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  table_->horizontalHeader()->setStretchLastSection(false);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(LabellingCandidateModel::LabelColumn, QHeaderView::Stretch);
  table_->setAlternatingRowColors(true);
  table_->setWordWrap(false);
  column->addWidget(table_, 1);

  buttons_->setSpacing(4);
  column->addLayout(buttons_);

  connect(ride_box_, &QComboBox::activated, this, [this](int) { Q_EMIT rideChosen(shownRide()); });
  connect(threshold_, &QDoubleSpinBox::valueChanged, this, &LabellingDock::thresholdChanged);
  connect(author_, &QLineEdit::textEdited, this, &LabellingDock::authorChanged);
  connect(new_version_, &QPushButton::clicked, this, &LabellingDock::newVersionRequested);
  connect(review_, &QCheckBox::toggled, this, [this](bool on) {
    applyOrder();
    Q_EMIT reviewQueueToggled(on);
  });
  // Sorting by a column's header leaves the review queue.
  connect(table_->horizontalHeader(), &QHeaderView::sortIndicatorChanged, this, [this](int, Qt::SortOrder) {
    if (!ordering_ && review_->isChecked()) {
      const QSignalBlocker block(review_);
      review_->setChecked(false);
      proxy_->setSortRole(LabellingCandidateModel::SortRole);
      proxy_->invalidate();
      Q_EMIT reviewQueueToggled(false);
    }
  });
  // Model and confidence only where a model classified the windows.
  connect(model_, &QAbstractItemModel::modelReset, this, &LabellingDock::showModelColumns);
  showModelColumns();
  connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex&, const QModelIndex&) { Q_EMIT currentRowChanged(currentRow()); });
}

void LabellingDock::setRides(const QList<QPair<int, QString>>& rides, int current) {
  const QSignalBlocker block(ride_box_);
  ride_box_->clear();
  for (const auto& [id, name] : rides) ride_box_->addItem(name, id);
  const int at = ride_box_->findData(current);
  ride_box_->setCurrentIndex(at);
  ride_box_->setEnabled(!rides.isEmpty());
}

int LabellingDock::shownRide() const { return ride_box_->currentIndex() < 0 ? 0 : ride_box_->currentData().toInt(); }

void LabellingDock::setFileText(const QString& text) {
  file_label_->setText(text);
  file_label_->setToolTip(text);
}
QString LabellingDock::fileText() const { return file_label_->text(); }

void LabellingDock::setStatus(const QString& text, bool error) {
  status_label_->setText(text);
  QPalette p = status_label_->palette();
  p.setColor(QPalette::WindowText, error ? QColor(180, 30, 30) : palette().color(QPalette::PlaceholderText));
  status_label_->setPalette(p);
}
QString LabellingDock::statusText() const { return status_label_->text(); }

void LabellingDock::setWarning(const QString& text, bool offer_new_version) {
  warning_->setText(text);
  new_version_->setVisible(offer_new_version);
  warning_row_->setVisible(!text.isEmpty());
}
QString LabellingDock::warningText() const { return warning_->text(); }
bool LabellingDock::warningShown() const { return !warning_->text().isEmpty(); }

void LabellingDock::setSummary(const QString& text) { summary_->setText(text); }
QString LabellingDock::summaryText() const { return summary_->text(); }

void LabellingDock::setThreshold(double z) {
  const QSignalBlocker block(threshold_);
  threshold_->setValue(z);
}
double LabellingDock::threshold() const { return threshold_->value(); }

void LabellingDock::setAuthor(const QString& author) { author_->setText(author); }
QString LabellingDock::author() const { return author_->text(); }

bool LabellingDock::reviewQueue() const { return review_->isChecked(); }
void LabellingDock::setReviewQueue(bool on) { review_->setChecked(on); }

void LabellingDock::applyOrder() {
  ordering_ = true;
  const bool queue = review_->isChecked();
  proxy_->setSortRole(queue ? LabellingCandidateModel::ReviewRole : LabellingCandidateModel::SortRole);
  table_->sortByColumn(queue ? LabellingCandidateModel::ConfidenceColumn : LabellingCandidateModel::TimeColumn,
                       Qt::AscendingOrder);
  proxy_->invalidate();
  ordering_ = false;
  if (queue && proxy_->rowCount() > 0) table_->selectRow(0);
}

int LabellingDock::currentRow() const {
  const QModelIndex current = table_->selectionModel()->currentIndex();
  if (!current.isValid() || !table_->selectionModel()->isRowSelected(current.row(), {})) return -1;
  return proxy_->mapToSource(current).row();
}

void LabellingDock::selectRow(int model_row) {
  if (model_row < 0 || model_row >= model_->rowCount()) {
    table_->selectionModel()->clearSelection();
    table_->selectionModel()->setCurrentIndex({}, QItemSelectionModel::NoUpdate);
    Q_EMIT currentRowChanged(-1);
    return;
  }
  const QModelIndex at = proxy_->mapFromSource(model_->index(model_row, 0));
  table_->selectionModel()->setCurrentIndex(at, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  table_->scrollTo(at);
}

bool LabellingDock::step(int direction) {
  const int rows = proxy_->rowCount();
  if (rows == 0) return false;
  const QModelIndex current = table_->selectionModel()->currentIndex();
  int next = direction > 0 ? 0 : rows - 1;
  if (current.isValid() && currentRow() >= 0) next = current.row() + direction;
  if (next < 0 || next >= rows) return false;
  selectRow(proxy_->mapToSource(proxy_->index(next, 0)).row());
  return true;
}

bool LabellingDock::selectNext() { return step(+1); }
bool LabellingDock::selectPrevious() { return step(-1); }

QList<int> LabellingDock::shownOrder() const {
  QList<int> out;
  for (int r = 0; r < proxy_->rowCount(); ++r) out << proxy_->mapToSource(proxy_->index(r, 0)).row();
  return out;
}

void LabellingDock::setActions(const QList<QList<QAction*>>& rows) {
  while (QLayoutItem* item = buttons_->takeAt(0)) {
    if (QLayout* row = item->layout()) {
      while (QLayoutItem* b = row->takeAt(0)) {
        delete b->widget();
        delete b;
      }
    }
    delete item;
  }
  for (const QList<QAction*>& actions : rows) {
    auto* row = new QHBoxLayout;
    row->setSpacing(4);
    for (QAction* a : actions) {
      auto* button = new QToolButton(this);
      button->setDefaultAction(a);
      button->setToolButtonStyle(Qt::ToolButtonTextOnly);
      button->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
      row->addWidget(button);
    }
    row->addStretch(1);
    buttons_->addLayout(row);
  }
  // The actions' shortcuts work wherever the dock is, in a window of its own too.
  for (const QList<QAction*>& actions : rows) addActions(actions);
}

void LabellingDock::showModelColumns() {
  const auto& rows = model_->rows();
  const bool predicted = std::any_of(rows.begin(), rows.end(), [](const LabellingRow& r) { return r.prediction.has_value(); });
  table_->setColumnHidden(LabellingCandidateModel::ModelColumn, !predicted);
  table_->setColumnHidden(LabellingCandidateModel::ConfidenceColumn, !predicted);
}

}  // namespace ridescope
