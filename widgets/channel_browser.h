#pragma once
// The channels of every open ride as a tree (ride, group, channel) with a filter line.
// Channels are dragged onto the plots (several at once) or activated by a double click.

#include "widgets/trace.h"

#include <QList>
#include <QString>
#include <QWidget>

class QAbstractItemModel;
class QLineEdit;
class QMimeData;
class QSortFilterProxyModel;
class QStandardItem;
class QStandardItemModel;
class QTreeView;

namespace ridescope {

class RideCollection;

class ChannelBrowser : public QWidget {
  Q_OBJECT
 public:
  // Item data roles of channel rows (column 0).
  enum Role { RideIdRole = Qt::UserRole + 1, ChannelRole };

  explicit ChannelBrowser(const RideCollection* rides, QWidget* parent = nullptr);  // follows rideAdded/rideRemoved

  void setFilterText(const QString& text);

  static QString mimeType();  // "application/x-ridescope-trace"
  static QMimeData* mimeDataFor(const QList<TraceRef>& traces);
  static QList<TraceRef> tracesFrom(const QMimeData* mime);

  QAbstractItemModel* model() const;  // the filtered model the view shows
  QTreeView* view() const { return view_; }

 Q_SIGNALS:
  void traceActivated(const ridescope::TraceRef& trace);  // double click on a channel

 private:
  void addRide(int id);
  void removeRide(int id);
  void onActivated(const QModelIndex& index);

  const RideCollection* rides_;
  QLineEdit* filter_;
  QTreeView* view_;
  QStandardItemModel* source_;
  QSortFilterProxyModel* proxy_;
};

}  // namespace ridescope
