// readableJson (importers/json_object.h), the text of profile.json and fleet.json: it parses
// back, through Qt's own reader, to exactly the object written; without arrays it is Qt's
// QJsonDocument::Indented text to the byte; and an array of scalars stands on one line, so
// a 100 × 100 rainflow matrix takes 100 lines, not 10 000.

#include "importers/json_object.h"

#include <gtest/gtest.h>

#include <QJsonArray>
#include <QJsonDocument>

#include <cmath>
#include <limits>

namespace ridescope {
namespace {

QJsonArray matrix(int n) {
  QJsonArray rows;
  for (int i = 0; i < n; ++i) {
    QJsonArray row;
    for (int j = 0; j < n; ++j) row.append((i * 7 + j) % 11 == 0 ? 0.5 * i + j : 0.0);
    rows.append(row);
  }
  return rows;
}

TEST(ReadableJson, ParsesBackToTheSameObject) {
  const QJsonObject o{
      {QStringLiteral("schema"), QStringLiteral("ridescope.profile/1")},
      {QStringLiteral("text"), QStringLiteral("quote \" backslash \\ tab \t newline \n ü € \u0001")},
      {QStringLiteral("numbers"), QJsonArray{0.1, -0.0, 1e-300, 1.7976931348623157e308, 123456789012345.0, -3, 2.5e-7}},
      {QStringLiteral("flags"), QJsonArray{true, false, QJsonValue::Null, QStringLiteral("A"), 1}},
      {QStringLiteral("empty_array"), QJsonArray{}},
      {QStringLiteral("empty_object"), QJsonObject{}},
      {QStringLiteral("mixed"), QJsonArray{1, QJsonArray{2, 3}, QJsonObject{{QStringLiteral("k"), 4}}, QJsonArray{}}},
      {QStringLiteral("loads"), QJsonObject{{QStringLiteral("rainflow"), QJsonObject{{QStringLiteral("FYZ_rr"), QJsonObject{
                                                {QStringLiteral("bins"), 100}, {QStringLiteral("from_to"), matrix(100)}}}}}}},
  };
  QJsonParseError error;
  const QJsonDocument back = QJsonDocument::fromJson(readableJson(o), &error);
  ASSERT_EQ(error.error, QJsonParseError::NoError) << error.errorString().toStdString();
  EXPECT_EQ(back.object(), o);
  // Doubles to the bit, as Qt writes the shortest text that reads back the same.
  const QJsonArray numbers = back.object()[QStringLiteral("numbers")].toArray();
  EXPECT_EQ(numbers[0].toDouble(), 0.1);
  EXPECT_EQ(numbers[2].toDouble(), 1e-300);
  EXPECT_EQ(numbers[3].toDouble(), std::numeric_limits<double>::max());
}

TEST(ReadableJson, WithoutArraysItIsQtsIndentedText) {
  const QJsonObject o{{QStringLiteral("a"), 1},
                      {QStringLiteral("b"), QJsonObject{{QStringLiteral("c"), QStringLiteral("x\"y")},
                                                        {QStringLiteral("d"), QJsonObject{{QStringLiteral("e"), 2.25}}}}},
                      {QStringLiteral("f"), true},
                      {QStringLiteral("g"), QJsonValue::Null}};
  EXPECT_EQ(readableJson(o), QJsonDocument(o).toJson(QJsonDocument::Indented));
}

TEST(ReadableJson, AMatrixIsALineARow) {
  const QJsonObject o{{QStringLiteral("from_to"), matrix(100)}};
  const QByteArray text = readableJson(o);
  // "{", "from_to": [, 100 rows, "]", "}".
  EXPECT_EQ(text.count('\n'), 104);
  const QByteArray indented = QJsonDocument(o).toJson(QJsonDocument::Indented);
  EXPECT_GT(indented.count('\n'), 10000);
  EXPECT_LT(text.size() * 4, indented.size());
  // A row: the row's numbers as Qt writes an array, compact.
  const QList<QByteArray> lines = text.split('\n');
  EXPECT_EQ(lines[2].trimmed(), QJsonDocument(matrix(100)[0].toArray()).toJson(QJsonDocument::Compact) + ",");
}

}  // namespace
}  // namespace ridescope
