#pragma once
// The review window's plots: one QCustomPlot holding a vertical stack of axis rects that
// share one x range (zoom and pan are linked), one time cursor across all of them with each
// trace's value at the cursor in its plot's legend, and a selected x range for statistics.
//
// Mouse and keys: left click or drag moves the cursor, Left/Right step it sample by sample;
// the wheel zooms x about the mouse, Ctrl+wheel zooms y of the plot under the mouse;
// right- or middle-drag pans; Ctrl+left-drag zooms x to the dragged band; Shift+left-drag
// selects a range, Esc clears it; + and - zoom, Shift+Left/Right pan, Home or a double
// click fits everything. A right click opens the plot's menu. Channels dropped from the
// channel browser onto a plot join it; dropped below the last plot they make a new one.
//
// Every trace is drawn from a min-max reduction of its visible samples to about two points
// per pixel column (TraceSeries), redone whenever the x range or the plot width changes, so
// a replot never touches every sample and a spike is never lost.

#include "widgets/plot_layout.h"
#include "widgets/qcustomplot_include.h"
#include "widgets/trace.h"

#include <QHash>
#include <QList>
#include <QPair>
#include <QPointer>
#include <QString>
#include <QStringList>
#include <QWidget>

#include <map>
#include <memory>
#include <optional>
#include <vector>

class QLabel;
class QMenu;

namespace ridescope {

class RideCollection;
class TraceLegendItem;
class TraceSeries;

class PlotArea : public QWidget {
  Q_OBJECT
 public:
  explicit PlotArea(const RideCollection* rides, QWidget* parent = nullptr);
  ~PlotArea() override;

  int plotCount() const;
  int addPlot();  // appends an empty plot at the bottom, returns its index
  void removePlot(int index);
  // False if the ride or the channel is unknown; plot_index == plotCount() appends a new
  // plot. A trace already in that plot is not added twice (and true is returned).
  bool addTrace(int plot_index, const TraceRef& trace);
  bool removeTrace(int plot_index, int trace_index);
  QList<TraceRef> traces(int plot_index) const;
  void clear();  // no plots

  void setXAxisMode(XAxisMode mode);
  XAxisMode xAxisMode() const { return mode_; }

  void fitAll();  // x to the whole data of all traces, y of each plot to its data
  QPair<double, double> xRange() const;
  void setXRange(double lo, double hi);
  // Zooms x by `factor` (< 1 zooms in) keeping `center` where it is.
  void zoomX(double factor, double center);

  double cursorX() const { return cursor_x_; }  // NaN before the cursor is placed
  void setCursorX(double x);
  // "v  12.35 m/s": the trace's name and its value at the cursor as the legend shows it.
  QString cursorValueText(int plot_index, int trace_index) const;

  std::optional<QPair<double, double>> selection() const { return selection_; }
  void setSelection(double x0, double x1);
  void clearSelection();

  // Comparing rides: a ride's traces are drawn shifted along x by its offset (the time
  // offset on the time axis, the distance offset on the distance axis). Everything read off
  // a trace (the cursor readout, the statistics of a range) is read at the ride's own x,
  // plot x − offset. An offset goes with its ride when the ride is closed.
  struct RideOffset {
    double time_s = 0.0;
    double distance_m = 0.0;
    bool operator==(const RideOffset&) const = default;
  };
  void setRideOffset(int ride_id, RideOffset offset);
  RideOffset rideOffset(int ride_id) const;
  // The ride's offset along the current x-axis (0 for a ride without one).
  double xOffset(int ride_id) const;
  // The one mapping between the plots' x and a ride's own clock, for every view that shows
  // a ride's data at the cursor or over the selected range (rainflow, curve map, road PSD,
  // labels, slope, mass, hilliness, transfer functions): rideX is the ride's own x on the
  // current axis (plot x − its offset), rideTime the ride's own time there (on the
  // distance axis the first time the ride has travelled that far; NaN for a ride that is
  // not open, or without distance on the distance axis), plotX the plot x at which the
  // ride's own time t_s is drawn.
  double rideX(int ride_id, double plot_x) const;
  double rideTime(int ride_id, double plot_x) const;
  double plotX(int ride_id, double t_s) const;
  // Ride `new_id` takes the place of `old_id` (GPS attached, channels mapped): its traces
  // stand where the old ride's stood, by the names `renamed` gives them, at its offset; the
  // other rides' traces stay. Returns the channels the new ride lacks.
  QStringList replaceRide(int old_id, int new_id, const QHash<QString, QString>& renamed = {});

  PlotLayout layout() const;
  // Replaces the plots; returns the channels of the layout that the ride lacks.
  QStringList applyLayout(const PlotLayout& layout, int ride_id);

  bool exportImage(const QString& path, int width, int height) const;  // .png, .svg or .pdf

  QCustomPlot* customPlot() const { return plot_; }
  QCPAxisRect* axisRect(int plot_index) const;
  QCPGraph* graph(int plot_index, int trace_index) const;
  const TraceSeries* traceSeries(int plot_index, int trace_index) const;
  TraceLegendItem* legendItem(int plot_index, int trace_index) const;
  int traceCount(int plot_index) const;

  // The plot a drop at `pos` (in this widget) goes to: plotCount() for a new plot below.
  int dropTargetAt(const QPoint& pos) const;

 Q_SIGNALS:
  void cursorMoved(double x);
  void xRangeChanged(double lo, double hi);
  void selectionChanged(double x0, double x1);
  void selectionCleared();
  void tracesChanged();
  void xAxisModeChanged(ridescope::XAxisMode mode);
  void rideOffsetChanged(int ride_id);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dragMoveEvent(QDragMoveEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  struct Trace;
  struct Pane;
  enum class Drag { None, Cursor, Pan, ZoomBand, Select };

  Pane* pane(int index) const;
  const Trace* trace(int plot_index, int trace_index) const;
  int paneAt(const QPointF& pos) const;
  double xAt(const QPointF& pos) const;
  int pixelColumns(const Pane& pane) const;
  void refreshData(Pane& pane);
  void refreshAllData();
  void onAxisXRangeChanged(QCPAxis* axis, const QCPRange& range);
  void onAfterLayout();
  void fitY(Pane& pane);
  void updateAxisDecorations();
  void updateTraceNames();
  void updateCursorItems();
  void updateLegendTexts();
  void updateBands(QCPItemRect* Pane::*band, std::optional<QPair<double, double>> range);
  void stepCursor(int direction);
  void panX(double fraction);
  void removeTracesOfRide(int ride_id);
  void removeTraceAt(Pane& pane, std::size_t index);
  void showContextMenu(int plot_index, const QPoint& global_pos);
  QString traceLabel(const TraceSeries& series) const;
  void requestReplot();
  void redrawCursorLayer(bool relayout);

  bool mousePress(QMouseEvent* event);
  bool mouseMove(QMouseEvent* event);
  bool mouseRelease(QMouseEvent* event);
  bool wheel(QWheelEvent* event);

  const RideCollection* rides_;
  QCustomPlot* plot_;
  QLabel* hint_;
  QCPMarginGroup* margin_group_;
  QCPLayer* cursor_layer_;
  std::vector<std::unique_ptr<Pane>> panes_;
  XAxisMode mode_ = XAxisMode::Time;
  QCPRange x_range_{0.0, 1.0};
  double cursor_x_;
  std::optional<QPair<double, double>> selection_;
  std::map<int, RideOffset> offsets_;
  bool syncing_x_ = false;
  int next_colour_ = 0;

  Drag drag_ = Drag::None;
  QPointF drag_start_;
  QCPRange drag_start_x_;
  QCPRange drag_start_y_;
  int drag_pane_ = -1;
  bool drag_moved_ = false;
};

}  // namespace ridescope
