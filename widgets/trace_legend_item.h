#pragma once
// A legend entry whose text is set from outside: the trace's name and its value at the
// cursor ("v  12.35 m/s"), with a short line in the graph's pen as its icon.

#include "widgets/qcustomplot_include.h"

#include <QString>

namespace ridescope {

class TraceLegendItem : public QCPAbstractLegendItem {
  Q_OBJECT
 public:
  TraceLegendItem(QCPLegend* legend, QCPGraph* graph);

  QCPGraph* graph() const { return graph_; }
  QString text() const { return text_; }
  // True when the new text needs more room than the last layout gave the item (the plot
  // must then be laid out again, not only the layer redrawn).
  bool setText(const QString& text);

 protected:
  void draw(QCPPainter* painter) override;
  QSize minimumOuterSizeHint() const override;

 private:
  QSize textSize(const QString& text) const;

  QCPGraph* graph_;
  QString text_;
  mutable int laid_out_width_ = 0;
};

}  // namespace ridescope
