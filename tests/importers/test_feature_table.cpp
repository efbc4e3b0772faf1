// Feature tables (feature_table.h): the CSV x1,x2,label of `ridescope train`, `cv` and
// `predict`, read in any column order, refused with FILE:LINE, written back exactly.

#include "importers/feature_table.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QTemporaryDir>

#include <string>

namespace ridescope {
namespace {

using ::testing::HasSubstr;
using impact::ImpactClass;

std::string messageOf(std::string_view text, FeatureLabels labels = FeatureLabels::kRequired) {
  try {
    parseFeatureTable(text, "f.csv", labels);
  } catch (const ImportError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(FeatureTable, ReadsRowsInAnyColumnOrder) {
  const FeatureTable t = parseFeatureTable(
      "\xEF\xBB\xBF" "ride,label,x2,x1\r\n"
      "a,service,-0.5,0.25\r\n"
      "\r\n"
      "b, \"mild\" ,4,+3.5e0\r\n"
      "c,severe,7.125,11\r\n",
      "f.csv", FeatureLabels::kRequired);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_TRUE(t.has_labels);
  EXPECT_EQ(t.x[0], (impact::Features{0.25, -0.5}));
  EXPECT_EQ(t.x[1], (impact::Features{3.5, 4.0}));
  EXPECT_EQ(t.labels, (std::vector<ImpactClass>{ImpactClass::Service, ImpactClass::Mild, ImpactClass::Severe}));
  EXPECT_EQ(t.lines, (std::vector<std::size_t>{2, 4, 5}));
  const impact::TrainingSet set = t.trainingSet();
  EXPECT_EQ(set.classCounts(), (std::array<std::size_t, 3>{1, 1, 1}));
}

TEST(FeatureTable, LabelsAreOptionalForPrediction) {
  const FeatureTable t = parseFeatureTable("x1,x2\n1,2\n3,4\n", "f.csv", FeatureLabels::kOptional);
  EXPECT_FALSE(t.has_labels);
  EXPECT_EQ(t.size(), 2u);
  EXPECT_TRUE(t.labels.empty());
  EXPECT_THROW(t.trainingSet(), std::invalid_argument);
  EXPECT_EQ(parseFeatureTable("x1,x2,label\n", "f.csv", FeatureLabels::kRequired).size(), 0u);
}

TEST(FeatureTable, BadFilesNameTheLine) {
  EXPECT_THAT(messageOf("x1,x2,label\n1,2,service\n3,4,medium\n"),
              HasSubstr("f.csv:3: column 'label': unknown label 'medium' (service, mild or severe)"));
  EXPECT_THAT(messageOf("x1,x2\n1,2\n"), HasSubstr("f.csv:1: no column 'label'"));
  EXPECT_THAT(messageOf("a,x2,label\n1,2,mild\n", FeatureLabels::kOptional), HasSubstr("f.csv:1: no column 'x1'"));
  EXPECT_THAT(messageOf("x1,x2,label\n1,2,mild\n\n1,abc,mild\n"), HasSubstr("f.csv:4: column 'x2': 'abc' is not a finite number"));
  EXPECT_THAT(messageOf("x1,x2,label\n1,inf,mild\n"), HasSubstr("f.csv:2: column 'x2': 'inf' is not a finite number"));
  EXPECT_THAT(messageOf("x1,x2,label\n,2,mild\n"), HasSubstr("f.csv:2: column 'x1': empty"));
  EXPECT_THAT(messageOf("x1,x2,label\n1,2\n"), HasSubstr("f.csv:2: 2 fields where the header has 3"));
  EXPECT_THAT(messageOf("x1,x1,x2,label\n"), HasSubstr("f.csv:1: column 'x1' twice"));
  EXPECT_THAT(messageOf(""), HasSubstr("f.csv:1: empty file"));
  EXPECT_THAT(messageOf(std::string_view("x1\0", 3)), HasSubstr("f.csv: binary data"));
}

TEST(FeatureTable, WrittenTableReadsBackExactly) {
  impact::TrainingSet set;
  set.x = {{0.1, -1.0 / 3.0}, {1e-300, 12345.678901234567}, {-0.0, 5.0}};
  set.y = {ImpactClass::Severe, ImpactClass::Service, ImpactClass::Mild};
  QTemporaryDir dir;
  const std::string path = dir.filePath(QStringLiteral("f.csv")).toStdString();
  saveFeatureTable(path, set);
  const FeatureTable t = loadFeatureTable(path, FeatureLabels::kRequired);
  EXPECT_EQ(t.x, set.x);
  EXPECT_EQ(t.labels, set.y);
  EXPECT_EQ(featureTableCsv(set).left(12), QByteArray("x1,x2,label\n"));
}

TEST(FeatureTable, JsonIsToldApart) {
  EXPECT_TRUE(looksLikeJson("\xEF\xBB\xBF \n {\"format\": \"ridescope-labels\"}"));
  EXPECT_FALSE(looksLikeJson("x1,x2,label\n"));
  EXPECT_FALSE(looksLikeJson(""));
}

}  // namespace
}  // namespace ridescope
