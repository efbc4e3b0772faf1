#pragma once
// Statistics of every plotted trace over the selected x range: min, max, mean, RMS and
// peak-to-peak of the raw samples inside the range (gaps skipped).

#include <QString>
#include <QWidget>

class QLabel;
class QStackedWidget;
class QTableWidget;

namespace ridescope {

class PlotArea;
class RideCollection;

class RangeStatsPanel : public QWidget {
  Q_OBJECT
 public:
  enum Column { TraceColumn, UnitColumn, MinColumn, MaxColumn, MeanColumn, RmsColumn, PeakToPeakColumn, ColumnCount };

  // Listens to the plots' selectionChanged/selectionCleared and tracesChanged.
  explicit RangeStatsPanel(const PlotArea* plots, const RideCollection* rides, QWidget* parent = nullptr);

  int rowCount() const;  // 0 while nothing is selected
  QString cellText(int row, int column) const;
  QString placeholderText() const;
  QString rangeText() const;  // the selected range as the panel heads it

 private:
  void recompute();

  const PlotArea* plots_;
  const RideCollection* rides_;
  QLabel* range_label_;
  QLabel* placeholder_;
  QTableWidget* table_;
  QStackedWidget* stack_;
};

}  // namespace ridescope
