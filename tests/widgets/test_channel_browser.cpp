// The channel tree: rides, groups, channels, filtering, drag data and activation.

#include "widgets/channel_browser.h"
#include "widgets/ride_collection.h"
#include "widget_test_rides.h"

#include <gtest/gtest.h>

#include <QAbstractItemModel>
#include <QMimeData>
#include <QSignalSpy>
#include <QTreeView>

namespace ridescope {
namespace {

QStringList childTexts(const QAbstractItemModel& model, const QModelIndex& parent) {
  QStringList out;
  for (int r = 0; r < model.rowCount(parent); ++r) out.append(model.index(r, 0, parent).data().toString());
  return out;
}

QModelIndex childNamed(const QAbstractItemModel& model, const QModelIndex& parent, const QString& text) {
  for (int r = 0; r < model.rowCount(parent); ++r)
    if (model.index(r, 0, parent).data().toString() == text) return model.index(r, 0, parent);
  return {};
}

TEST(ChannelBrowser, ShowsRidesGroupsAndChannels) {
  RideCollection rides;
  const int id = rides.add(test::basicRide(), QStringLiteral("ride_a"));
  ChannelBrowser browser(&rides);
  const QAbstractItemModel& model = *browser.model();
  ASSERT_EQ(model.rowCount(), 1);
  const QModelIndex ride = model.index(0, 0);
  EXPECT_EQ(ride.data().toString(), QStringLiteral("ride_a"));
  // Only the groups that have channels (basicRide has no derived ones).
  EXPECT_EQ(childTexts(model, ride), (QStringList{QStringLiteral("Onboard"), QStringLiteral("Ground truth"),
                                                  QStringLiteral("Extra")}));
  const QModelIndex onboard = childNamed(model, ride, QStringLiteral("Onboard"));
  EXPECT_EQ(childTexts(model, onboard), (QStringList{QStringLiteral("v"), QStringLiteral("ax"), QStringLiteral("gear")}));
  const QModelIndex v = childNamed(model, onboard, QStringLiteral("v"));
  EXPECT_EQ(v.siblingAtColumn(1).data().toString(), QStringLiteral("m/s"));
  const QString tip = v.data(Qt::ToolTipRole).toString();
  EXPECT_TRUE(tip.contains(QStringLiteral("vehicle velocity"))) << tip.toStdString();
  EXPECT_TRUE(tip.contains(QStringLiteral("2001"))) << tip.toStdString();

  // Following the collection.
  rides.add(test::basicRide(), QStringLiteral("ride_b"));
  EXPECT_EQ(model.rowCount(), 2);
  rides.remove(id);
  ASSERT_EQ(model.rowCount(), 1);
  EXPECT_EQ(model.index(0, 0).data().toString(), QStringLiteral("ride_b"));
}

TEST(ChannelBrowser, FilterIsCaseInsensitiveAndKeepsTheTreeAbove) {
  RideCollection rides;
  rides.add(test::basicRide(), QStringLiteral("ride_a"));
  ChannelBrowser browser(&rides);
  browser.setFilterText(QStringLiteral("RAMP"));
  const QAbstractItemModel& model = *browser.model();
  ASSERT_EQ(model.rowCount(), 1);
  const QModelIndex ride = model.index(0, 0);
  ASSERT_EQ(childTexts(model, ride), QStringList{QStringLiteral("Extra")});
  EXPECT_EQ(childTexts(model, model.index(0, 0, ride)), (QStringList{QStringLiteral("ramp"), QStringLiteral("ramp3")}));
  browser.setFilterText(QStringLiteral("nothing matches"));
  EXPECT_EQ(model.rowCount(), 0);
  browser.setFilterText(QString());
  EXPECT_EQ(childTexts(model, model.index(0, 0)).size(), 3);
}

TEST(ChannelBrowser, DragDataCarriesTheSelectedChannels) {
  RideCollection rides;
  const int id = rides.add(test::basicRide(), QStringLiteral("ride_a"));
  ChannelBrowser browser(&rides);
  const QAbstractItemModel& model = *browser.model();
  const QModelIndex onboard = childNamed(model, model.index(0, 0), QStringLiteral("Onboard"));
  const QModelIndexList selected{childNamed(model, onboard, QStringLiteral("v")),
                                 childNamed(model, onboard, QStringLiteral("ax")), onboard};
  std::unique_ptr<QMimeData> mime(model.mimeData(selected));
  ASSERT_NE(mime, nullptr);
  EXPECT_TRUE(mime->hasFormat(QStringLiteral("application/x-ridescope-trace")));
  EXPECT_EQ(ChannelBrowser::tracesFrom(mime.get()),
            (QList<TraceRef>{{id, QStringLiteral("v")}, {id, QStringLiteral("ax")}}));
  EXPECT_TRUE(model.flags(selected.at(0)) & Qt::ItemIsDragEnabled);
  EXPECT_FALSE(model.flags(onboard) & Qt::ItemIsDragEnabled);

  std::unique_ptr<QMimeData> round(ChannelBrowser::mimeDataFor({{7, QStringLiteral("gear")}}));
  EXPECT_EQ(ChannelBrowser::tracesFrom(round.get()), (QList<TraceRef>{{7, QStringLiteral("gear")}}));
  QMimeData other;
  other.setText(QStringLiteral("v"));
  EXPECT_TRUE(ChannelBrowser::tracesFrom(&other).isEmpty());
}

TEST(ChannelBrowser, DoubleClickActivatesTheChannel) {
  RideCollection rides;
  const int id = rides.add(test::basicRide(), QStringLiteral("ride_a"));
  ChannelBrowser browser(&rides);
  QSignalSpy activated(&browser, &ChannelBrowser::traceActivated);
  const QAbstractItemModel& model = *browser.model();
  const QModelIndex extra = childNamed(model, model.index(0, 0), QStringLiteral("Extra"));
  const QModelIndex ramp = childNamed(model, extra, QStringLiteral("ramp"));
  Q_EMIT browser.view()->doubleClicked(ramp.siblingAtColumn(1));
  ASSERT_EQ(activated.count(), 1);
  EXPECT_EQ(activated.at(0).at(0).value<TraceRef>(), (TraceRef{id, QStringLiteral("ramp")}));
  Q_EMIT browser.view()->doubleClicked(extra);  // a group is no channel
  EXPECT_EQ(activated.count(), 1);
}

}  // namespace
}  // namespace ridescope
