// Plot layouts: JSON schema, files, and applying a layout to a ride.

#include "widgets/plot_area.h"
#include "widgets/plot_layout.h"
#include "widgets/ride_collection.h"
#include "widget_test_rides.h"

#include <gtest/gtest.h>

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>

namespace ridescope {
namespace {

PlotLayout sampleLayout() {
  PlotLayout layout;
  layout.x_axis = XAxisMode::Distance;
  layout.plots = {{QStringLiteral("v"), QStringLiteral("ax")}, {}, {QStringLiteral("true_slope")}};
  return layout;
}

TEST(PlotLayout, JsonHasTheDocumentedShape) {
  const QJsonObject json = layoutToJson(sampleLayout());
  EXPECT_EQ(json.value(QStringLiteral("schema")).toString(), QStringLiteral("ridescope.layout/1"));
  EXPECT_EQ(json.value(QStringLiteral("x_axis")).toString(), QStringLiteral("distance"));
  const QJsonArray plots = json.value(QStringLiteral("plots")).toArray();
  ASSERT_EQ(plots.size(), 3);
  EXPECT_EQ(plots.at(0).toObject().value(QStringLiteral("channels")).toArray().at(1).toString(),
            QStringLiteral("ax"));
}

TEST(PlotLayout, RoundTripThroughAFileKeepsEverything) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString path = dir.filePath(QStringLiteral("layout.json"));
  QString error;
  ASSERT_TRUE(saveLayoutFile(path, sampleLayout(), &error)) << error.toStdString();
  const auto loaded = loadLayoutFile(path, &error);
  ASSERT_TRUE(loaded.has_value()) << error.toStdString();
  EXPECT_EQ(*loaded, sampleLayout());
}

TEST(PlotLayout, UnknownSchemaIsRefusedNamingTheKey) {
  QJsonObject json = layoutToJson(sampleLayout());
  json.insert(QStringLiteral("schema"), QStringLiteral("ridescope.layout/99"));
  QString error;
  const PlotLayout layout = layoutFromJson(json, &error);
  EXPECT_TRUE(layout.plots.isEmpty());
  EXPECT_TRUE(error.contains(QStringLiteral("schema"))) << error.toStdString();

  json.remove(QStringLiteral("schema"));
  error.clear();
  layoutFromJson(json, &error);
  EXPECT_TRUE(error.contains(QStringLiteral("schema"))) << error.toStdString();
}

TEST(PlotLayout, ABadValueIsRefusedNamingItsKey) {
  QJsonObject json = layoutToJson(sampleLayout());
  QJsonArray plots = json.value(QStringLiteral("plots")).toArray();
  plots.replace(1, QJsonObject{{QStringLiteral("channels"), 7}});
  json.insert(QStringLiteral("plots"), plots);
  QString error;
  layoutFromJson(json, &error);
  EXPECT_TRUE(error.contains(QStringLiteral("plots[1].channels"))) << error.toStdString();

  json = layoutToJson(sampleLayout());
  json.insert(QStringLiteral("x_axis"), QStringLiteral("lap"));
  error.clear();
  layoutFromJson(json, &error);
  EXPECT_TRUE(error.contains(QStringLiteral("x_axis"))) << error.toStdString();
}

TEST(PlotLayout, AFileThatIsNotJsonIsRefused) {
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("broken.json"));
  QFile file(path);
  ASSERT_TRUE(file.open(QIODevice::WriteOnly));
  file.write("{\"schema\": ");
  file.close();
  QString error;
  EXPECT_FALSE(loadLayoutFile(path, &error).has_value());
  EXPECT_FALSE(error.isEmpty());
  EXPECT_FALSE(loadLayoutFile(dir.filePath(QStringLiteral("absent.json")), &error).has_value());
}

TEST(PlotLayout, ApplyingToARideReportsMissingChannels) {
  QLocale::setDefault(QLocale::c());
  RideCollection rides;
  const int id = rides.add(test::basicRide(), QStringLiteral("ride"));
  PlotArea area(&rides);
  PlotLayout layout;
  layout.plots = {{QStringLiteral("v"), QStringLiteral("p_ft")}, {QStringLiteral("ramp"), QStringLiteral("nope")}};
  const QStringList missing = area.applyLayout(layout, id);
  EXPECT_EQ(missing, (QStringList{QStringLiteral("p_ft"), QStringLiteral("nope")}));
  ASSERT_EQ(area.plotCount(), 2);
  EXPECT_EQ(area.traces(1), (QList<TraceRef>{{id, QStringLiteral("ramp")}}));
  PlotLayout present;
  present.plots = {{QStringLiteral("v")}, {QStringLiteral("ramp")}};
  EXPECT_EQ(area.layout(), present);

  // The area's own layout applies back to the same plots.
  area.setXAxisMode(XAxisMode::Distance);
  const PlotLayout own = area.layout();
  EXPECT_TRUE(area.applyLayout(own, id).isEmpty());
  EXPECT_EQ(area.layout(), own);
  EXPECT_EQ(area.xAxisMode(), XAxisMode::Distance);
}

}  // namespace
}  // namespace ridescope
