#include "widgets/channel_browser.h"

#include "ridescope/engine/channel_catalog.h"
#include "widgets/ride_collection.h"
#include "widgets/trace_mime.h"

#include <QHeaderView>
#include <QLineEdit>
#include <QMimeData>
#include <QSortFilterProxyModel>
#include <QStandardItemModel>
#include <QTreeView>
#include <QVBoxLayout>

#include <array>

namespace ridescope {
namespace {

// Carries the selected channels as trace mime data.
class ChannelModel : public QStandardItemModel {
 public:
  using QStandardItemModel::QStandardItemModel;

  QStringList mimeTypes() const override { return {traceMimeType()}; }

  QMimeData* mimeData(const QModelIndexList& indexes) const override {
    QList<TraceRef> traces;
    for (const QModelIndex& index : indexes) {
      if (index.column() != 0) continue;
      const QVariant channel = index.data(ChannelBrowser::ChannelRole);
      if (!channel.isValid()) continue;
      const TraceRef ref{index.data(ChannelBrowser::RideIdRole).toInt(), channel.toString()};
      if (!traces.contains(ref)) traces.append(ref);
    }
    return traces.isEmpty() ? nullptr : traceMimeData(traces);
  }
};

// Matches channel names only; rides and groups stay while one of their channels does
// (recursive filtering).
class ChannelFilter : public QSortFilterProxyModel {
 public:
  using QSortFilterProxyModel::QSortFilterProxyModel;

 protected:
  bool filterAcceptsRow(int row, const QModelIndex& parent) const override {
    const QModelIndex index = sourceModel()->index(row, 0, parent);
    if (!index.data(ChannelBrowser::ChannelRole).isValid()) return filterRegularExpression().pattern().isEmpty();
    return QSortFilterProxyModel::filterAcceptsRow(row, parent);
  }
};

// A part of an estimated wheel force (analysis.h: <component>_<part>, e.g. FZ_ft_normal).
bool isForcePart(const std::string& name) {
  return name.size() > 6 && name[0] == 'F' && (name[1] == 'X' || name[1] == 'Y' || name[1] == 'Z') && name[2] == '_' &&
         (name.compare(3, 2, "ft") == 0 || name.compare(3, 2, "rr") == 0) && name[5] == '_';
}

}  // namespace

ChannelBrowser::ChannelBrowser(const RideCollection* rides, QWidget* parent)
    : QWidget(parent), rides_(rides), filter_(new QLineEdit(this)), view_(new QTreeView(this)),
      source_(new ChannelModel(0, 2, this)), proxy_(new ChannelFilter(this)) {
  source_->setHorizontalHeaderLabels({tr("Channel"), tr("Unit")});
  proxy_->setSourceModel(source_);
  proxy_->setRecursiveFilteringEnabled(true);
  proxy_->setFilterCaseSensitivity(Qt::CaseInsensitive);
  proxy_->setFilterKeyColumn(0);

  filter_->setPlaceholderText(tr("Filter channels"));
  filter_->setClearButtonEnabled(true);
  view_->setModel(proxy_);
  view_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  view_->setSelectionBehavior(QAbstractItemView::SelectRows);
  view_->setDragEnabled(true);
  view_->setDragDropMode(QAbstractItemView::DragOnly);
  view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  view_->setUniformRowHeights(true);
  view_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
  view_->header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  view_->header()->setStretchLastSection(false);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(filter_);
  layout->addWidget(view_);

  connect(filter_, &QLineEdit::textChanged, this, [this](const QString& text) {
    proxy_->setFilterFixedString(text);
    view_->expandAll();
  });
  connect(view_, &QTreeView::doubleClicked, this, &ChannelBrowser::onActivated);
  if (rides_) {
    connect(rides_, &RideCollection::rideAdded, this, &ChannelBrowser::addRide);
    connect(rides_, &RideCollection::rideRemoved, this, &ChannelBrowser::removeRide);
    for (int id : rides_->ids()) addRide(id);
  }
}

void ChannelBrowser::setFilterText(const QString& text) { filter_->setText(text); }

QString ChannelBrowser::mimeType() { return traceMimeType(); }
QMimeData* ChannelBrowser::mimeDataFor(const QList<TraceRef>& traces) { return traceMimeData(traces); }
QList<TraceRef> ChannelBrowser::tracesFrom(const QMimeData* mime) { return tracesFromMimeData(mime); }

QAbstractItemModel* ChannelBrowser::model() const { return proxy_; }

void ChannelBrowser::addRide(int id) {
  const OpenRide* open = rides_->find(id);
  if (!open || !open->ride) return;
  auto* ride_item = new QStandardItem(open->name);
  ride_item->setData(id, RideIdRole);
  ride_item->setToolTip(QString::fromStdString(open->ride->metadata.source_path));
  ride_item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
  auto* ride_unit = new QStandardItem;
  ride_unit->setFlags(Qt::ItemIsEnabled);

  struct Group {
    ChannelGroup group;
    QString title;
    bool parts = false;  // the estimated wheel forces' parts (FZ_ft_normal, …) on their own
  };
  const std::array groups{Group{ChannelGroup::Onboard, tr("Onboard")}, Group{ChannelGroup::Truth, tr("Ground truth")},
                          Group{ChannelGroup::Extra, tr("Extra")}, Group{ChannelGroup::Derived, tr("Derived")},
                          Group{ChannelGroup::Derived, tr("Estimated force parts"), true}};
  for (const Group& g : groups) {
    QList<QList<QStandardItem*>> rows;
    for (const Channel& channel : open->ride->channels()) {
      if (channel.group() != g.group || isForcePart(channel.name()) != g.parts) continue;
      const QString name = QString::fromStdString(channel.name());
      auto* name_item = new QStandardItem(name);
      name_item->setData(id, RideIdRole);
      name_item->setData(name, ChannelRole);
      name_item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsDragEnabled);
      const CanonicalChannel* canonical = findCanonicalChannel(channel.name());
      const QString meaning = canonical ? QString::fromUtf8(canonical->meaning.data(), static_cast<qsizetype>(canonical->meaning.size()))
                                        : tr("not a canonical channel");
      const QString samples = tr("%n sample(s)", nullptr, static_cast<int>(channel.size()));
      name_item->setToolTip(meaning % u'\n' % samples);
      auto* unit_item = new QStandardItem(QString::fromStdString(channel.unit()));
      unit_item->setData(id, RideIdRole);
      unit_item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsDragEnabled);
      unit_item->setToolTip(name_item->toolTip());
      rows.append(QList<QStandardItem*>{name_item, unit_item});
    }
    if (rows.isEmpty()) continue;
    auto* group_item = new QStandardItem(g.title);
    group_item->setFlags(Qt::ItemIsEnabled);
    auto* group_unit = new QStandardItem;
    group_unit->setFlags(Qt::ItemIsEnabled);
    for (const auto& row : rows) group_item->appendRow(row);
    ride_item->appendRow({group_item, group_unit});
  }
  source_->appendRow({ride_item, ride_unit});
  view_->expand(proxy_->mapFromSource(ride_item->index()));
  for (int r = 0; r < ride_item->rowCount(); ++r) view_->expand(proxy_->mapFromSource(ride_item->child(r)->index()));
}

void ChannelBrowser::removeRide(int id) {
  for (int row = 0; row < source_->rowCount(); ++row) {
    if (source_->item(row)->data(RideIdRole).toInt() == id) {
      source_->removeRow(row);
      return;
    }
  }
}

void ChannelBrowser::onActivated(const QModelIndex& index) {
  const QModelIndex name = index.siblingAtColumn(0);
  const QVariant channel = name.data(ChannelRole);
  if (!channel.isValid()) return;
  Q_EMIT traceActivated(TraceRef{name.data(RideIdRole).toInt(), channel.toString()});
}

}  // namespace ridescope
