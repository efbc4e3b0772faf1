// json_tree.h, the fleet's fast JSON reader, against Qt's reader as the reference: random
// documents of every kind of value (escapes, surrogate pairs, numbers of every form, whole
// numbers beyond 64 bits, deep nesting), written with varied spacing, read to the same
// values; truncated and broken ones refused; nesting beyond kMaxDepth refused.

#include "importers/json_tree.h"

#include <gtest/gtest.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>
#include <random>
#include <string>

namespace ridescope {
namespace {

// A random value as JSON text, of depth at most `depth`.
std::string randomValue(std::mt19937_64& rng, int depth) {
  const int kind = static_cast<int>(rng() % (depth > 0 ? 7 : 5));
  auto space = [&rng] { return std::string(rng() % 3, " \n\t\r"[rng() % 4]); };
  switch (kind) {
    case 0: return "null";
    case 1: return rng() % 2 ? "true" : "false";
    case 2: {
      const char* forms[] = {"%.17g", "%.3f", "%.0f", "%e", "%.12E", "%g"};
      double v = std::ldexp(static_cast<double>(rng() % 1000000) - 500000.0, static_cast<int>(rng() % 200) - 100);
      if (rng() % 5 == 0) v = static_cast<double>(static_cast<std::int64_t>(rng() >> (rng() % 64)));
      char text[64];
      std::snprintf(text, sizeof text, forms[rng() % 6], v);
      std::string t = text;
      if (t.find_first_of("in") != std::string::npos) t = "0";
      if (rng() % 10 == 0) t = "387735986256076800000";  // beyond 64 bits, as Qt writes a large double
      if (rng() % 20 == 0) t = "-0";
      return t;
    }
    case 3:
    case 4: {
      std::string s = "\"";
      const int n = static_cast<int>(rng() % 12);
      for (int k = 0; k < n; ++k) {
        switch (rng() % 9) {
          case 0: s += "\\\""; break;
          case 1: s += "\\\\"; break;
          case 2: s += "\\n\\t\\/\\b\\f\\r"; break;
          case 3: s += "\\u00e9"; break;
          case 4: s += "\\uD83D\\uDE00"; break;  // a surrogate pair
          case 5: s += "\xc3\xbc"; break;         // ü in UTF-8
          case 6: s += "\\u20AC"; break;
          default: s += static_cast<char>('a' + rng() % 26);
        }
      }
      return s + "\"";
    }
    case 5: {
      std::string a = "[" + space();
      const int n = static_cast<int>(rng() % 6);
      for (int k = 0; k < n; ++k) a += (k ? "," + space() : "") + randomValue(rng, depth - 1) + space();
      return a + "]";
    }
    default: {
      std::string o = "{" + space();
      const int n = static_cast<int>(rng() % 6);
      for (int k = 0; k < n; ++k) {
        o += (k ? "," : "") + space() + "\"k" + std::to_string(k) + "\"" + space() + ":" + space() +
             randomValue(rng, depth - 1) + space();
      }
      return o + "}";
    }
  }
}

// Our value as Qt's, to compare.
QJsonValue asQt(const json::Value& v) {
  switch (v.type()) {
    case json::Type::Null: return QJsonValue::Null;
    case json::Type::False: return false;
    case json::Type::True: return true;
    case json::Type::Number: return v.number();
    case json::Type::String: return QString::fromUtf8(v.text().data(), static_cast<qsizetype>(v.text().size()));
    case json::Type::Array: {
      QJsonArray a;
      v.forEachElement([&a](const json::Value& e) { a.append(asQt(e)); });
      return a;
    }
    case json::Type::Object: {
      QJsonObject o;
      v.forEachMember([&o](std::string_view key, const json::Value& e) {
        o.insert(QString::fromUtf8(key.data(), static_cast<qsizetype>(key.size())), asQt(e));
      });
      return o;
    }
  }
  return {};
}

// Numbers as Qt reads them: a whole number may come back as an integer, so compare doubles.
void expectSame(const QJsonValue& ours, const QJsonValue& qt, const std::string& where) {
  if (qt.isDouble()) {
    ASSERT_TRUE(ours.isDouble()) << where;
    ASSERT_EQ(ours.toDouble(), qt.toDouble()) << where;
  } else if (qt.isArray()) {
    ASSERT_TRUE(ours.isArray()) << where;
    ASSERT_EQ(ours.toArray().size(), qt.toArray().size()) << where;
    for (qsizetype i = 0; i < qt.toArray().size(); ++i) expectSame(ours.toArray()[i], qt.toArray()[i], where + "[" + std::to_string(i) + "]");
  } else if (qt.isObject()) {
    ASSERT_TRUE(ours.isObject()) << where;
    ASSERT_EQ(ours.toObject().keys(), qt.toObject().keys()) << where;
    for (const QString& k : qt.toObject().keys()) expectSame(ours.toObject()[k], qt.toObject()[k], where + "." + k.toStdString());
  } else {
    ASSERT_EQ(ours, qt) << where;
  }
}

TEST(JsonTree, RandomDocumentsReadAsQtReadsThem) {
  std::mt19937_64 rng(8);
  json::Tree tree;
  int read = 0;
  for (int d = 0; d < 3000; ++d) {
    const std::string text = "{\"doc\": " + randomValue(rng, 5) + "}";
    SCOPED_TRACE(text);
    QJsonParseError error;
    const QJsonDocument qt = QJsonDocument::fromJson(QByteArray::fromStdString(text), &error);
    ASSERT_EQ(error.error, QJsonParseError::NoError) << error.errorString().toStdString();
    ASSERT_TRUE(json::parseJsonTree(text, tree));
    expectSame(asQt(tree.root()), qt.object(), "root");
    ++read;
  }
  EXPECT_EQ(read, 3000);
}

TEST(JsonTree, BrokenDocumentsAreRefused) {
  std::mt19937_64 rng(9);
  json::Tree tree;
  for (int d = 0; d < 2000; ++d) {
    const std::string text = "{\"doc\": " + randomValue(rng, 4) + "}";
    const std::string cut = text.substr(0, rng() % text.size());  // never the whole document
    EXPECT_FALSE(json::parseJsonTree(cut, tree)) << cut;
  }
  for (const char* bad : {"", " ", "{", "{\"a\" 1}", "{\"a\": 1,}", "[1,]", "[01]", "[1.]", "[.5]", "[+1]", "[1e]",
                          "[-]", "[\"\\x\"]", "[\"\\u12\"]", "[\"\\uDC00\"]", "[\"\\uD800x\"]", "[\"a\nb\"]", "[tru]",
                          "[nul]", "{} x", "[1e400]", "[NaN]", "[Infinity]", "{\"a\":1}}"}) {
    EXPECT_FALSE(json::parseJsonTree(bad, tree)) << bad;
  }
  // Numbers that round to nothing read as zero, as strtod gives them.
  ASSERT_TRUE(json::parseJsonTree("[1e-400, -1e-400]", tree));
  std::vector<double> zeros;
  tree.root().forEachElement([&zeros](const json::Value& v) { zeros.push_back(v.number()); });
  EXPECT_EQ(zeros, (std::vector<double>{0.0, 0.0}));
  EXPECT_TRUE(std::signbit(zeros[1]));
}

TEST(JsonTree, NestingBeyondTheLimitIsRefused) {
  json::Tree tree;
  const std::string deep = std::string(json::kMaxDepth, '[') + std::string(json::kMaxDepth, ']');
  EXPECT_TRUE(json::parseJsonTree(deep, tree));
  const std::string deeper = std::string(json::kMaxDepth + 1, '[') + std::string(json::kMaxDepth + 1, ']');
  EXPECT_FALSE(json::parseJsonTree(deeper, tree));
  const std::string bomb(1 << 20, '[');  // never closed: refused without running out of stack
  EXPECT_FALSE(json::parseJsonTree(bomb, tree));
}

TEST(JsonTree, MembersAreFoundByNameAndTheFirstOfTwoWins) {
  json::Tree tree;
  ASSERT_TRUE(json::parseJsonTree(R"({"a": 1, "b": {"c": [true, null, "x"]}, "a": 2})", tree));
  const json::Value root = tree.root();
  ASSERT_TRUE(root.member("a"));
  EXPECT_EQ(root.member("a")->number(), 1.0);
  EXPECT_FALSE(root.member("z"));
  const auto c = root.member("b")->member("c");
  ASSERT_TRUE(c && c->isArray());
  EXPECT_EQ(c->size(), 3U);
  std::vector<json::Type> types;
  c->forEachElement([&types](const json::Value& v) { types.push_back(v.type()); });
  EXPECT_EQ(types, (std::vector<json::Type>{json::Type::True, json::Type::Null, json::Type::String}));
}

}  // namespace
}  // namespace ridescope
