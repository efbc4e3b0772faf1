#include "widgets/trace_legend_item.h"

#include <QFontMetrics>

#include <algorithm>

namespace ridescope {

TraceLegendItem::TraceLegendItem(QCPLegend* legend, QCPGraph* graph)
    : QCPAbstractLegendItem(legend), graph_(graph), text_(graph->name()) {
  setAntialiased(false);
}

bool TraceLegendItem::setText(const QString& text) {
  text_ = text;
  return textSize(text).width() > laid_out_width_;
}

QSize TraceLegendItem::textSize(const QString& text) const {
  const QFontMetrics metrics(mFont);
  const QSize icon = mParentLegend->iconSize();
  QSize size = metrics.boundingRect(0, 0, 0, icon.height(), Qt::TextDontClip, text).size();
  size.setHeight(std::max(size.height(), metrics.lineSpacing()) + 2);  // room for underscores
  return size;
}

void TraceLegendItem::draw(QCPPainter* painter) {
  const QSize icon = mParentLegend->iconSize();
  const QSize text = textSize(text_);
  const int height = std::max(text.height(), icon.height());
  const QRect icon_rect(mRect.left(), mRect.top() + (height - icon.height()) / 2, icon.width(), icon.height());
  QPen pen = graph_->pen();
  pen.setWidthF(std::max(pen.widthF(), 2.0));
  painter->setPen(pen);
  painter->drawLine(QLineF(icon_rect.left(), icon_rect.center().y() + 0.5, icon_rect.right(),
                           icon_rect.center().y() + 0.5));
  painter->setFont(mFont);
  painter->setPen(QPen(mTextColor));
  const int text_left = icon_rect.right() + 1 + mParentLegend->iconTextPadding();
  painter->drawText(QRect(text_left, mRect.top(), std::max(text.width(), mRect.right() - text_left), height),
                    Qt::TextDontClip | Qt::AlignLeft | Qt::AlignVCenter, text_);
}

QSize TraceLegendItem::minimumOuterSizeHint() const {
  const QSize icon = mParentLegend->iconSize();
  const QSize text = textSize(text_);
  laid_out_width_ = text.width();
  QSize result(icon.width() + mParentLegend->iconTextPadding() + text.width(),
               std::max(text.height(), icon.height()));
  result.rwidth() += mMargins.left() + mMargins.right();
  result.rheight() += mMargins.top() + mMargins.bottom();
  return result;
}

}  // namespace ridescope
