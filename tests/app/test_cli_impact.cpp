// `ridescope train`, `cv` and `predict` as a user runs them (cli.md): the scikit-learn
// reference set of tests/data/impact end to end, a labels file of a ride with known bumps,
// the shapes of --json, and the refusals with their exit statuses.

#include "cli_test_support.h"

#include <gtest/gtest.h>

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <cmath>
#include <numbers>

namespace {

using ridescope::test::CommandRun;
using ridescope::test::readJson;
using ridescope::test::runRidescope;
using ridescope::test::writeFile;

const QString kTrain = QStringLiteral(RIDESCOPE_TEST_DATA_DIR "/impact/train.csv");
const QString kTest = QStringLiteral(RIDESCOPE_TEST_DATA_DIR "/impact/test.csv");

CommandRun ridescope(const QStringList& args) { return runRidescope(args); }

QStringList column(const QString& csv_path, int index) {
  QFile f(csv_path);
  EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << csv_path.toStdString();
  QStringList out;
  const QList<QByteArray> lines = f.readAll().split('\n');
  for (qsizetype i = 1; i < lines.size(); ++i) {
    if (!lines[i].isEmpty()) out << QString::fromUtf8(lines[i].split(',').value(index));
  }
  return out;
}

TEST(CliImpact, TrainWritesAModelThatPredictsAsScikitLearn) {
  QTemporaryDir dir;
  const QString model = dir.filePath(QStringLiteral("lda.json"));
  const CommandRun t = ridescope({QStringLiteral("train"), kTrain, QStringLiteral("--out"), model, QStringLiteral("--classifier"),
                                  QStringLiteral("lda"), QStringLiteral("--json")});
  ASSERT_EQ(t.status, 0) << t.err.toStdString();
  const QJsonObject summary = QJsonDocument::fromJson(t.out.toUtf8()).object();
  EXPECT_EQ(summary[QStringLiteral("classifier")].toString(), QStringLiteral("lda"));
  EXPECT_EQ(summary[QStringLiteral("observations")].toInt(), 1345);
  EXPECT_EQ(summary[QStringLiteral("cv_folds")].toInt(), 5);

  const QJsonObject file = readJson(model);
  EXPECT_EQ(file[QStringLiteral("format")].toString(), QStringLiteral("ridescope-impact-model"));
  // A feature table's x1, x2 are standardised already: the identity standardisation.
  EXPECT_EQ(file[QStringLiteral("standardisation")][QStringLiteral("mean")].toArray(), (QJsonArray{0, 0}));
  EXPECT_EQ(file[QStringLiteral("standardisation")][QStringLiteral("stddev")].toArray(), (QJsonArray{1, 1}));
  const QJsonObject counts = file[QStringLiteral("training")][QStringLiteral("class_counts")].toObject();
  EXPECT_EQ(counts[QStringLiteral("service")].toInt(), 1200);
  EXPECT_EQ(counts[QStringLiteral("mild")].toInt(), 120);
  EXPECT_EQ(counts[QStringLiteral("severe")].toInt(), 25);
  EXPECT_EQ(file[QStringLiteral("training")][QStringLiteral("source")].toString(), QStringLiteral("train.csv"));

  // One label per row of the test set and nothing else; scikit-learn's on every row.
  const CommandRun p = ridescope({QStringLiteral("predict"), model, kTest});
  ASSERT_EQ(p.status, 0) << p.err.toStdString();
  const QStringList labels = p.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
  const QStringList sklearn = column(QStringLiteral(RIDESCOPE_TEST_DATA_DIR "/impact/sklearn_lda.csv"), 0);
  ASSERT_EQ(labels.size(), 1372);
  EXPECT_EQ(p.out.count(QLatin1Char('\n')), 1372);
  EXPECT_EQ(labels, sklearn);

  const CommandRun j = ridescope({QStringLiteral("predict"), model, kTest, QStringLiteral("--json")});
  ASSERT_EQ(j.status, 0) << j.err.toStdString();
  const QJsonArray json_labels = QJsonDocument::fromJson(j.out.toUtf8())[QStringLiteral("labels")].toArray();
  ASSERT_EQ(json_labels.size(), 1372);
  EXPECT_EQ(json_labels[0].toString(), labels[0]);
}

TEST(CliImpact, NearestNeighbourModelGivesBackItsTrainingLabels) {
  QTemporaryDir dir;
  const QString model = dir.filePath(QStringLiteral("knn.json"));
  const CommandRun t = ridescope({QStringLiteral("train"), kTrain, QStringLiteral("--out"), model, QStringLiteral("--classifier"),
                                  QStringLiteral("knn"), QStringLiteral("--folds"), QStringLiteral("0")});
  ASSERT_EQ(t.status, 0) << t.err.toStdString();
  EXPECT_TRUE(t.out.contains(QStringLiteral("identity standardisation"))) << t.out.toStdString();
  EXPECT_FALSE(readJson(model)[QStringLiteral("training")].toObject().contains(QStringLiteral("cv_accuracy")));
  const CommandRun p = ridescope({QStringLiteral("predict"), model, kTrain});
  ASSERT_EQ(p.status, 0) << p.err.toStdString();
  EXPECT_EQ(p.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts), column(kTrain, 2));
}

TEST(CliImpact, CvJsonHasTheShapeOfCliMdAndTheSameSeedTheSameResult) {
  const QStringList args{QStringLiteral("cv"), kTrain, QStringLiteral("--folds"), QStringLiteral("4"), QStringLiteral("--json")};
  const CommandRun a = ridescope(args);
  ASSERT_EQ(a.status, 0) << a.err.toStdString();
  const QJsonObject doc = QJsonDocument::fromJson(a.out.toUtf8()).object();
  EXPECT_EQ(doc[QStringLiteral("classifier")].toString(), QStringLiteral("tree"));
  EXPECT_EQ(doc[QStringLiteral("folds")].toInt(), 4);
  const QJsonObject confusion = doc[QStringLiteral("confusion")].toObject();
  EXPECT_EQ(confusion[QStringLiteral("labels")].toArray(),
            (QJsonArray{QStringLiteral("service"), QStringLiteral("mild"), QStringLiteral("severe")}));
  const QJsonArray matrix = confusion[QStringLiteral("matrix")].toArray();
  ASSERT_EQ(matrix.size(), 3);
  // Rows are the actual classes: their sums are the set's class counts.
  const int expected[3] = {1200, 120, 25};
  int correct = 0;
  for (int r = 0; r < 3; ++r) {
    int sum = 0;
    for (int c = 0; c < 3; ++c) sum += matrix[r].toArray()[c].toInt();
    EXPECT_EQ(sum, expected[r]);
    correct += matrix[r].toArray()[r].toInt();
  }
  EXPECT_DOUBLE_EQ(doc[QStringLiteral("accuracy")].toDouble(), correct / 1345.0);
  const double mild_tpr = matrix[1].toArray()[1].toDouble() / 120.0;
  EXPECT_DOUBLE_EQ(doc[QStringLiteral("tpr")][QStringLiteral("mild")].toDouble(), mild_tpr);
  const double mild_predicted =
      matrix[0].toArray()[1].toDouble() + matrix[1].toArray()[1].toDouble() + matrix[2].toArray()[1].toDouble();
  EXPECT_DOUBLE_EQ(doc[QStringLiteral("ppv")][QStringLiteral("mild")].toDouble(), matrix[1].toArray()[1].toDouble() / mild_predicted);

  const CommandRun b = ridescope(args);
  ASSERT_EQ(b.status, 0);
  EXPECT_EQ(QJsonDocument::fromJson(b.out.toUtf8())[QStringLiteral("confusion")].toObject(), confusion);
}

TEST(CliImpact, CvTextIsTable45AndAllIsTable44) {
  const CommandRun one = ridescope({QStringLiteral("cv"), kTrain});
  ASSERT_EQ(one.status, 0) << one.err.toStdString();
  EXPECT_TRUE(one.out.contains(QStringLiteral("actual \\ predicted"))) << one.out.toStdString();
  EXPECT_TRUE(one.out.contains(QStringLiteral("PPV"))) << one.out.toStdString();

  const CommandRun all = ridescope({QStringLiteral("cv"), kTrain, QStringLiteral("--classifier"), QStringLiteral("all"),
                                    QStringLiteral("--json")});
  ASSERT_EQ(all.status, 0) << all.err.toStdString();
  const QJsonArray rows = QJsonDocument::fromJson(all.out.toUtf8())[QStringLiteral("classifiers")].toArray();
  ASSERT_EQ(rows.size(), 9);
  EXPECT_EQ(rows[0][QStringLiteral("classifier")].toString(), QStringLiteral("logreg"));  // Table 4.4's order
  EXPECT_EQ(rows[8][QStringLiteral("classifier")].toString(), QStringLiteral("svm-rbf"));
  for (const auto row : rows) {
    EXPECT_GT(row[QStringLiteral("accuracy")].toDouble(), 0.9) << row[QStringLiteral("classifier")].toString().toStdString();
  }
}

// 60 s at 100 Hz: smooth riding with sharp bumps (the suspension compressed by `height` in
// 30 ms, back in 120 ms, the front wheel slowed meanwhile, eq. 4.7).
QByteArray bumpyRideCsv() {
  const double bumps[3][2] = {{10.0, 0.03}, {25.0, 0.03}, {40.0, 0.09}};
  QByteArray csv = "t,v,omega_ft,s_ft\n";
  for (int k = 0; k <= 6000; ++k) {
    const double t = k / 100.0;
    double omega = 20.0 + 0.2 * std::sin(2 * std::numbers::pi * 1.3 * t);
    double s = 0.02 * std::sin(2 * std::numbers::pi * 0.7 * t);
    for (const auto& [at, height] : bumps) {
      const double u = t - (at - 0.03);
      if (u >= 0.0 && u <= 0.03) s += height * u / 0.03;
      if (u > 0.03 && u <= 0.15) s += height * (1.0 - (u - 0.03) / 0.12);
      if (u >= 0.0 && u <= 0.15) omega -= 60.0 * height;
    }
    csv += QByteArray::number(t, 'f', 2) + ',' + QByteArray::number(0.3 * omega, 'f', 6) + ',' +
           QByteArray::number(omega, 'f', 6) + ',' + QByteArray::number(s, 'f', 6) + '\n';
  }
  return csv;
}

TEST(CliImpact, TrainsFromALabelsFileWithTheWindowsStandardisation) {
  QTemporaryDir dir;
  const QByteArray ride = bumpyRideCsv();
  writeFile(dir, QStringLiteral("ride.csv"), ride);
  const QString sha = QString::fromLatin1(QCryptographicHash::hash(ride, QCryptographicHash::Sha256).toHex());
  const auto event = [](double t, const char* label) {
    return QJsonObject{{QStringLiteral("t_s"), t}, {QStringLiteral("label"), QLatin1String(label)},
                       {QStringLiteral("author"), QStringLiteral("test")},
                       {QStringLiteral("timestamp"), QStringLiteral("2024-05-01T10:00:00Z")}};
  };
  const QJsonObject labels{
      {QStringLiteral("format"), QStringLiteral("ridescope-labels")},
      {QStringLiteral("version"), 1},
      {QStringLiteral("rides"), QJsonArray{QJsonObject{{QStringLiteral("path"), QStringLiteral("ride.csv")},
                                                       {QStringLiteral("sha256"), sha},
                                                       {QStringLiteral("events"), QJsonArray{event(10.0, "mild"), event(25.0, "mild"),
                                                                                             event(40.0, "severe")}}}}}};
  const QString labels_path = writeFile(dir, QStringLiteral("labels.json"), QJsonDocument(labels).toJson());
  const QString model = dir.filePath(QStringLiteral("model.json"));
  const CommandRun t = ridescope({QStringLiteral("train"), labels_path, QStringLiteral("--out"), model, QStringLiteral("--folds"),
                                  QStringLiteral("0"), QStringLiteral("--json")});
  ASSERT_EQ(t.status, 0) << t.err.toStdString();
  const QJsonObject file = readJson(model);
  const QJsonObject counts = file[QStringLiteral("training")][QStringLiteral("class_counts")].toObject();
  EXPECT_EQ(counts[QStringLiteral("mild")].toInt(), 2);
  EXPECT_EQ(counts[QStringLiteral("severe")].toInt(), 1);
  EXPECT_GT(counts[QStringLiteral("service")].toInt(), 20);
  // µ and σ of the windows' raw peak-to-peak values (eq. 4.8), not the identity.
  const QJsonArray mean = file[QStringLiteral("standardisation")][QStringLiteral("mean")].toArray();
  const QJsonArray stddev = file[QStringLiteral("standardisation")][QStringLiteral("stddev")].toArray();
  EXPECT_GT(mean[1].toDouble(), 0.0);
  EXPECT_GT(stddev[1].toDouble(), 0.0);
  EXPECT_NE(stddev[1].toDouble(), 1.0);
}

TEST(CliImpact, RefusalsHaveTheirExitStatus) {
  QTemporaryDir dir;
  const QString out = dir.filePath(QStringLiteral("m.json"));
  // Usage: 2.
  EXPECT_EQ(ridescope({QStringLiteral("train"), kTrain}).status, 2);
  const CommandRun unknown = ridescope({QStringLiteral("train"), kTrain, QStringLiteral("--out"), out,
                                        QStringLiteral("--classifier"), QStringLiteral("forest")});
  EXPECT_EQ(unknown.status, 2);
  EXPECT_TRUE(unknown.err.contains(QStringLiteral("unknown classifier 'forest'"))) << unknown.err.toStdString();
  EXPECT_EQ(ridescope({QStringLiteral("cv"), kTrain, QStringLiteral("--folds"), QStringLiteral("1")}).status, 2);
  EXPECT_EQ(ridescope({QStringLiteral("cv"), kTrain, QStringLiteral("--classifier"), QStringLiteral("knn"), QStringLiteral("--k"),
                       QStringLiteral("0")}).status, 2);
  EXPECT_EQ(ridescope({QStringLiteral("predict"), out}).status, 2);
  EXPECT_FALSE(QFile::exists(out));

  // Bad input: 3, naming the file and the line or key.
  EXPECT_EQ(ridescope({QStringLiteral("cv"), dir.filePath(QStringLiteral("absent.csv"))}).status, 3);
  const QString bad = writeFile(dir, QStringLiteral("bad.csv"), "x1,x2,label\n0,0,service\n1,1,medium\n");
  const CommandRun b = ridescope({QStringLiteral("train"), bad, QStringLiteral("--out"), out});
  EXPECT_EQ(b.status, 3);
  EXPECT_TRUE(b.err.contains(QStringLiteral("bad.csv:3: column 'label': unknown label 'medium'"))) << b.err.toStdString();
  EXPECT_FALSE(QFile::exists(out));
  const QString broken = writeFile(dir, QStringLiteral("broken.json"), "{\"format\": \"ridescope-impact-model\", \"version\": 1}");
  const CommandRun p = ridescope({QStringLiteral("predict"), broken, kTest});
  EXPECT_EQ(p.status, 3);
  EXPECT_TRUE(p.err.contains(QStringLiteral("broken.json: key 'tuning': missing"))) << p.err.toStdString();
  EXPECT_TRUE(p.out.isEmpty());
  const QString few = writeFile(dir, QStringLiteral("few.csv"), "x1,x2,label\n0,0,service\n1,1,mild\n");
  EXPECT_EQ(ridescope({QStringLiteral("cv"), few}).status, 3);  // 2 observations, 5 folds
  const CommandRun qda = ridescope({QStringLiteral("train"), few, QStringLiteral("--out"), out, QStringLiteral("--classifier"),
                                    QStringLiteral("qda")});
  EXPECT_EQ(qda.status, 3);
  EXPECT_TRUE(qda.err.contains(QStringLiteral("qda: class 'service' needs at least 3 observations"))) << qda.err.toStdString();
  const QString no_rides = writeFile(dir, QStringLiteral("labels.json"),
                                     "{\"format\": \"ridescope-labels\", \"version\": 1, \"rides\": []}");
  const CommandRun l = ridescope({QStringLiteral("train"), no_rides, QStringLiteral("--out"), out});
  EXPECT_EQ(l.status, 3);
  EXPECT_TRUE(l.err.contains(QStringLiteral("labels.json: the labels give 0 training windows"))) << l.err.toStdString();

  // A model that cannot be written: 1, nothing left.
  const QString unwritable = dir.filePath(QStringLiteral("no/such/folder/m.json"));
  EXPECT_EQ(ridescope({QStringLiteral("train"), kTrain, QStringLiteral("--out"), unwritable}).status, 1);
  EXPECT_FALSE(QFile::exists(unwritable));
}

}  // namespace
