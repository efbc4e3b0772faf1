#pragma once
// A thin strip under the time plots: the ISO 8608 class of every roughness window of the
// shown ride (section 3.5.4, Figure 3.13) as a block in its class' colour (grey: unknown),
// on the plots' x (time or distance), aligned with their axis rect and following their
// zoom, pan, cursor and selected range. Hovering a block tells its class, confidence and
// mean speed, or why the window is unknown. Hidden while the shown ride has no road class.

#include "widgets/road_windows.h"

#include <QList>
#include <QRectF>
#include <QWidget>

#include <optional>

namespace ridescope {

class PlotArea;
class RideCollection;

class RoadClassStrip : public QWidget {
  Q_OBJECT
 public:
  RoadClassStrip(const PlotArea* plots, const RideCollection* rides, QWidget* parent = nullptr);

  void setRide(int ride_id);
  int ride() const { return ride_id_; }
  const roadview::Windows& windows() const { return windows_; }

  // One block per window, in the plots' x.
  struct Block {
    double x0 = 0.0, x1 = 0.0;
    int road_class = -1;  // road::index; -1 unknown
    std::size_t window = 0;
  };
  const QList<Block>& blocks() const { return blocks_; }
  // Where plot x is drawn in this widget (pixels), and the block under a point.
  double pixelOf(double x) const;
  QRectF blockRect(int block) const;
  std::optional<int> blockAt(const QPoint& pos) const;
  QString toolTipAt(const QPoint& pos) const;  // empty: no block there
  // The strip's span in its own pixels: the plots' axis rect (left, right); empty without plots.
  std::optional<QPair<double, double>> span() const;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 protected:
  void paintEvent(QPaintEvent* event) override;
  bool event(QEvent* event) override;

 private:
  void rebuild();

  const PlotArea* plots_;
  const RideCollection* rides_;
  int ride_id_ = 0;
  roadview::Windows windows_;
  QList<Block> blocks_;
};

}  // namespace ridescope
