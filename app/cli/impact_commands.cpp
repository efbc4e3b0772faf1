// `ridescope train`, `cv` and `predict` (cli.md): the impact classifiers of section 4.6.2.
//
// LABELS is either a labels file of the labelling tool (JSON, labels_file.h: the labelled
// rides are read, their windows' raw features extracted and standardised by eq. 4.8 with
// µ and σ of these windows, label_training.h) or a feature table, a CSV x1,x2,label
// (feature_table.h) whose x1, x2 are standardised features already: a model trained from it
// carries the identity standardisation (mean 0, stddev 1), so that a detector using it
// classifies its windows' raw peak-to-peak values as they are (docs/contracts.md).
//
// train fits the classifier on every observation and, unless --folds 0, cross-validates it
// too for the model file's training summary (Table 4.4's accuracy). cv prints the confusion
// matrix of Table 4.5 (rows actual, columns predicted, TPR and PPV by their usual
// definitions), or with --classifier all a row per method of Table 4.4 with its accuracy
// and prediction time relative to the fastest. predict prints one label a row of the
// feature table and nothing else on stdout.

#include "app/cli/command.h"
#include "importers/atomic_file.h"
#include "importers/feature_table.h"
#include "importers/impact_model_file.h"
#include "importers/import_error.h"
#include "importers/label_training.h"
#include "importers/labels_file.h"
#include "ridescope/engine/impact/classifier.h"
#include "ridescope/engine/impact/impact_detector.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonValue>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace ridescope::cli {
namespace {

using impact::ClassifierKind;
using impact::kImpactClassCount;
using impact::kImpactClassLabels;

constexpr int kDefaultFolds = 5;  // section 4.6.2: k = 5
constexpr int kMaxFolds = 1000;

// A usage error, with the message for stderr.
struct UsageError {
  QString message;
};

QString qs(std::string_view s) { return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size())); }

QString classifierNames() {
  QStringList names;
  for (ClassifierKind k : impact::kAllClassifierKinds) names << qs(impact::name(k));
  return names.join(QStringLiteral(", "));
}

// --classifier: one kind, or every kind of Table 4.4 when `all` is allowed and given.
std::vector<ClassifierKind> classifierOption(const Arguments& a, const char* command, bool all_allowed) {
  const QString text = a.value(QStringLiteral("--classifier"), QStringLiteral("tree"));
  if (all_allowed && text == QLatin1String("all")) return {impact::kAllClassifierKinds.begin(), impact::kAllClassifierKinds.end()};
  const auto kind = impact::parseClassifierKind(text.toStdString());
  if (!kind) {
    throw UsageError{QStringLiteral("%1: unknown classifier '%2' (%3%4)")
                         .arg(QLatin1String(command), text, classifierNames(), all_allowed ? QStringLiteral(" or all") : QString())};
  }
  return {*kind};
}

int integerOption(const Arguments& a, const char* command, const char* option, int fallback, int lo, int hi) {
  const QString name = QLatin1String(option);
  if (!a.options.contains(name)) return fallback;
  bool ok = false;
  const long long v = a.value(name).toLongLong(&ok);
  if (!ok || v < lo || v > hi) {
    throw UsageError{QStringLiteral("%1: %2 takes a whole number from %3 to %4").arg(QLatin1String(command), name).arg(lo).arg(hi)};
  }
  return static_cast<int>(v);
}

impact::ClassifierOptions classifierOptions(const Arguments& a, const char* command) {
  impact::ClassifierOptions o;
  o.knn_k = integerOption(a, command, "--k", o.knn_k, 1, impact::kMaxNearestNeighbours);
  return o;
}

// The observations of LABELS, standardised, and the feature settings they were made with.
struct TrainingData {
  impact::TrainingSet set;
  impact::Standardisation standardisation;  // identity for a feature table
  impact::ImpactTuning tuning;
  bool from_labels = false;
};

TrainingData loadTrainingData(const Context& ctx, const QString& path) {
  const std::string file = path.toStdString();
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) throw ImportError(file, "cannot open: " + f.errorString().toStdString());
  const QByteArray head = f.read(4096);
  TrainingData data;
  if (looksLikeJson(std::string_view(head.constData(), static_cast<std::size_t>(head.size())))) {
    const LabelSet labels = loadLabelsFile(file);
    LabelTrainingOptions options;
    options.tuning = data.tuning;
    const LabelTrainingSet windows = trainingSetFromLabels(labels, options, {}, ctx.progress(QStringLiteral("features")));
    for (const std::string& note : windows.notes) ctx.streams.err << "ridescope: " << note << '\n';
    if (windows.windows.size() < 2) {
      throw ImportError(file, "the labels give " + std::to_string(windows.windows.size()) +
                                  " training windows; at least two are needed");
    }
    impact::StandardisedSet s;
    try {
      s = impact::standardise(windows.windows);
    } catch (const std::invalid_argument& e) {
      throw ImportError(file, e.what());
    }
    data.set = std::move(s.set);
    data.standardisation = s.standardisation;
    data.from_labels = true;
  } else {
    data.set = loadFeatureTable(file, FeatureLabels::kRequired).trainingSet();
  }
  if (data.set.size() == 0) throw ImportError(file, "no observations");
  return data;
}

QJsonObject classCountsJson(const std::array<std::size_t, kImpactClassCount>& n) {
  QJsonObject o;
  for (std::size_t c = 0; c < n.size(); ++c) o.insert(qs(kImpactClassLabels[c]), static_cast<qint64>(n[c]));
  return o;
}

QString classCountsText(const std::array<std::size_t, kImpactClassCount>& n) {
  QStringList parts;
  for (std::size_t c = 0; c < n.size(); ++c) parts << QStringLiteral("%1 %2").arg(qs(kImpactClassLabels[c])).arg(n[c]);
  return parts.join(QStringLiteral(", "));
}

QJsonValue rate(double v) { return std::isnan(v) ? QJsonValue(QJsonValue::Null) : QJsonValue(v); }

QString percent(double v) { return std::isnan(v) ? QStringLiteral("-") : QStringLiteral("%1 %").arg(100.0 * v, 0, 'f', 1); }

QJsonObject cvJson(const impact::CrossValidationResult& r, std::size_t observations, std::uint64_t seed) {
  QJsonArray labels, matrix;
  QJsonObject tpr, ppv;
  for (std::size_t c = 0; c < kImpactClassCount; ++c) {
    labels.append(qs(kImpactClassLabels[c]));
    QJsonArray row;
    for (std::size_t v : r.confusion.counts[c]) row.append(static_cast<qint64>(v));
    matrix.append(row);
    tpr.insert(qs(kImpactClassLabels[c]), rate(r.confusion.tpr(static_cast<impact::ImpactClass>(c))));
    ppv.insert(qs(kImpactClassLabels[c]), rate(r.confusion.ppv(static_cast<impact::ImpactClass>(c))));
  }
  return {{QStringLiteral("classifier"), qs(impact::name(r.kind))},
          {QStringLiteral("folds"), r.folds},
          {QStringLiteral("seed"), static_cast<qint64>(seed)},
          {QStringLiteral("observations"), static_cast<qint64>(observations)},
          {QStringLiteral("accuracy"), rate(r.confusion.accuracy())},
          {QStringLiteral("confusion"), QJsonObject{{QStringLiteral("labels"), labels}, {QStringLiteral("matrix"), matrix}}},
          {QStringLiteral("tpr"), tpr},
          {QStringLiteral("ppv"), ppv},
          {QStringLiteral("predict_ns_per_observation"), r.predict_ns_per_observation}};
}

// Table 4.5's layout with the actual classes on the rows.
QString cvText(const impact::CrossValidationResult& r, std::size_t observations, std::uint64_t seed) {
  QStringList lines;
  lines << QStringLiteral("%1 (%2): %3-fold stratified cross-validation of %4 observations (seed %5)")
               .arg(qs(impact::name(r.kind)), qs(impact::displayName(r.kind)))
               .arg(r.folds)
               .arg(observations)
               .arg(seed);
  const auto cell = [](const QString& s) { return s.rightJustified(9); };
  QString header = QStringLiteral("actual \\ predicted").leftJustified(20);
  for (std::string_view l : kImpactClassLabels) header += cell(qs(l));
  lines << header + cell(QStringLiteral("TPR"));
  for (std::size_t c = 0; c < kImpactClassCount; ++c) {
    QString row = QString(QStringLiteral("  ") + qs(kImpactClassLabels[c])).leftJustified(20);
    for (std::size_t v : r.confusion.counts[c]) row += cell(QString::number(v));
    lines << row + cell(percent(r.confusion.tpr(static_cast<impact::ImpactClass>(c))));
  }
  QString ppv = QStringLiteral("  PPV").leftJustified(20);
  for (std::size_t c = 0; c < kImpactClassCount; ++c) ppv += cell(percent(r.confusion.ppv(static_cast<impact::ImpactClass>(c))));
  lines << ppv;
  lines << QStringLiteral("accuracy %1; predict() %2 ns per observation")
               .arg(percent(r.confusion.accuracy()))
               .arg(r.predict_ns_per_observation, 0, 'f', 1);
  return lines.join(QLatin1Char('\n'));
}

// Table 4.4: a row per classifier, prediction time relative to the fastest.
QString tableText(const std::vector<impact::CrossValidationResult>& results, std::size_t observations, std::uint64_t seed) {
  double fastest = std::numeric_limits<double>::infinity();
  for (const auto& r : results) fastest = std::min(fastest, r.predict_ns_per_observation);
  QStringList lines;
  lines << QStringLiteral("%1-fold stratified cross-validation of %2 observations (seed %3)")
               .arg(results.front().folds)
               .arg(observations)
               .arg(seed);
  lines << QStringLiteral("classifier").leftJustified(42) + QStringLiteral("accuracy").rightJustified(10) +
               QStringLiteral("predict ns").rightJustified(12) + QStringLiteral("speed").rightJustified(8);
  for (const auto& r : results) {
    lines << QStringLiteral("%1 (%2)").arg(qs(impact::displayName(r.kind)), qs(impact::name(r.kind))).leftJustified(42) +
                 percent(r.confusion.accuracy()).rightJustified(10) +
                 QString::number(r.predict_ns_per_observation, 'f', 1).rightJustified(12) +
                 QString::number(fastest > 0.0 ? r.predict_ns_per_observation / fastest : 1.0, 'f', 1).rightJustified(8);
  }
  lines << QStringLiteral("speed: prediction time over the fastest's (Table 4.4's column); times vary from run to run");
  return lines.join(QLatin1Char('\n'));
}

std::optional<QString> onePositional(const Arguments& a, const char* command, const char* what) {
  if (a.positionals.size() != 1) return QStringLiteral("%1: give exactly one %2").arg(QLatin1String(command), QLatin1String(what));
  return std::nullopt;
}

}  // namespace

int trainCommand(const Context& ctx) {
  const Arguments& a = ctx.args;
  if (auto e = onePositional(a, "train", "LABELS file")) return ctx.fail(kExitUsage, *e);
  if (!a.options.contains(QStringLiteral("--out"))) return ctx.fail(kExitUsage, QStringLiteral("train: --out MODEL.json is required"));
  ClassifierKind kind;
  impact::ClassifierOptions options;
  int folds = kDefaultFolds;
  try {
    kind = classifierOption(a, "train", false).front();
    options = classifierOptions(a, "train");
    folds = integerOption(a, "train", "--folds", kDefaultFolds, 0, kMaxFolds);
    if (folds == 1) throw UsageError{QStringLiteral("train: --folds takes 0 (no cross-validation) or 2 and more")};
  } catch (const UsageError& e) {
    return ctx.fail(kExitUsage, e.message);
  }
  const QString path = a.positionals.first();
  const QString out = a.value(QStringLiteral("--out"));
  if (!QFileInfo::exists(path)) return ctx.fail(kExitBadInput, QStringLiteral("%1: no such file").arg(path));

  TrainingData data;
  try {
    data = loadTrainingData(ctx, path);
  } catch (const ImportCanceled&) {
    return ctx.fail(kExitFailure, QStringLiteral("interrupted; nothing written"));
  } catch (const ImportError& e) {
    return ctx.fail(kExitBadInput, QString::fromStdString(e.what()));
  }
  const auto counts = data.set.classCounts();
  std::shared_ptr<impact::Classifier> classifier;
  try {
    classifier = impact::makeClassifier(kind, options);
    classifier->fit(data.set);
  } catch (const std::invalid_argument& e) {
    return ctx.fail(kExitBadInput, QStringLiteral("%1: %2").arg(path, QString::fromStdString(e.what())));
  }
  ImpactTrainingSummary summary;
  summary.class_counts = counts;
  summary.created = currentModelTimestamp();
  summary.source = QFileInfo(path).fileName().toStdString();
  QString cv_line;
  if (folds > 0) {
    if (data.set.size() < static_cast<std::size_t>(folds)) {
      cv_line = QStringLiteral("no cross-validation: %1 observations for %2 folds").arg(data.set.size()).arg(folds);
    } else {
      try {
        const auto r = impact::crossValidate(kind, options, data.set, folds, 1, ctx.progress(QStringLiteral("cv")));
        summary.cv_folds = folds;
        summary.cv_accuracy = r.confusion.accuracy();
        cv_line = QStringLiteral("%1-fold cross-validation: accuracy %2").arg(folds).arg(percent(r.confusion.accuracy()));
      } catch (const impact::CrossValidationCanceled&) {
        return ctx.fail(kExitFailure, QStringLiteral("interrupted; nothing written"));
      } catch (const std::invalid_argument& e) {
        cv_line = QStringLiteral("no cross-validation: %1").arg(QString::fromStdString(e.what()));
      }
    }
  }
  impact::ImpactModel model;
  model.tuning = data.tuning;
  model.standardisation = data.standardisation;
  model.classifier = classifier;
  try {
    saveImpactModelFile(out.toStdString(), model, summary);
  } catch (const WriteError& e) {
    return ctx.fail(kExitFailure, QString::fromStdString(e.what()));
  }
  QJsonObject doc{{QStringLiteral("classifier"), qs(impact::name(kind))},
                  {QStringLiteral("output"), out},
                  {QStringLiteral("observations"), static_cast<qint64>(data.set.size())},
                  {QStringLiteral("class_counts"), classCountsJson(counts)},
                  {QStringLiteral("standardisation"),
                   QJsonObject{{QStringLiteral("mean"), QJsonArray{data.standardisation.mean[0], data.standardisation.mean[1]}},
                               {QStringLiteral("stddev"),
                                QJsonArray{data.standardisation.stddev[0], data.standardisation.stddev[1]}}}}};
  if (summary.cv_folds) {
    doc.insert(QStringLiteral("cv_folds"), *summary.cv_folds);
    doc.insert(QStringLiteral("cv_accuracy"), rate(*summary.cv_accuracy));
  }
  QStringList text;
  text << QStringLiteral("trained %1 (%2) on %3 observations (%4) from %5")
              .arg(qs(impact::name(kind)), qs(impact::displayName(kind)))
              .arg(data.set.size())
              .arg(classCountsText(counts), path);
  if (!data.from_labels) text << QStringLiteral("features x1, x2 as given (identity standardisation)");
  if (!cv_line.isEmpty()) text << cv_line;
  text << QStringLiteral("wrote %1").arg(out);
  ctx.result(doc, text.join(QLatin1Char('\n')));
  return kExitOk;
}

int cvCommand(const Context& ctx) {
  const Arguments& a = ctx.args;
  if (auto e = onePositional(a, "cv", "LABELS file")) return ctx.fail(kExitUsage, *e);
  std::vector<ClassifierKind> kinds;
  impact::ClassifierOptions options;
  int folds = kDefaultFolds;
  std::uint64_t seed = 1;
  try {
    kinds = classifierOption(a, "cv", true);
    options = classifierOptions(a, "cv");
    folds = integerOption(a, "cv", "--folds", kDefaultFolds, 2, kMaxFolds);
    seed = static_cast<std::uint64_t>(integerOption(a, "cv", "--seed", 1, 0, std::numeric_limits<int>::max()));
  } catch (const UsageError& e) {
    return ctx.fail(kExitUsage, e.message);
  }
  const QString path = a.positionals.first();
  if (!QFileInfo::exists(path)) return ctx.fail(kExitBadInput, QStringLiteral("%1: no such file").arg(path));
  TrainingData data;
  try {
    data = loadTrainingData(ctx, path);
  } catch (const ImportCanceled&) {
    return ctx.fail(kExitFailure, QStringLiteral("interrupted"));
  } catch (const ImportError& e) {
    return ctx.fail(kExitBadInput, QString::fromStdString(e.what()));
  }
  if (data.set.size() < static_cast<std::size_t>(folds)) {
    return ctx.fail(kExitBadInput, QStringLiteral("%1: %2 observations are too few for %3 folds").arg(path).arg(data.set.size()).arg(folds));
  }
  std::vector<impact::CrossValidationResult> results;
  try {
    const auto progress = ctx.progress(QStringLiteral("cv"));
    const double n = static_cast<double>(kinds.size());
    for (std::size_t i = 0; i < kinds.size(); ++i) {
      results.push_back(impact::crossValidate(kinds[i], options, data.set, folds, seed,
                                              [&](double f) { return progress((static_cast<double>(i) + f) / n); }));
    }
  } catch (const impact::CrossValidationCanceled&) {
    return ctx.fail(kExitFailure, QStringLiteral("interrupted"));
  } catch (const std::invalid_argument& e) {
    return ctx.fail(kExitBadInput, QStringLiteral("%1: %2").arg(path, QString::fromStdString(e.what())));
  }
  if (results.size() == 1) {
    ctx.result(cvJson(results.front(), data.set.size(), seed), cvText(results.front(), data.set.size(), seed));
  } else {
    QJsonArray all;
    for (const auto& r : results) all.append(cvJson(r, data.set.size(), seed));
    ctx.result(QJsonObject{{QStringLiteral("folds"), folds}, {QStringLiteral("classifiers"), all}},
               tableText(results, data.set.size(), seed));
  }
  return kExitOk;
}

int predictCommand(const Context& ctx) {
  const Arguments& a = ctx.args;
  if (a.positionals.size() != 2) return ctx.fail(kExitUsage, QStringLiteral("predict: give MODEL.json and FEATURES.csv"));
  const QString model_path = a.positionals[0];
  const QString features_path = a.positionals[1];
  for (const QString& p : {model_path, features_path}) {
    if (!QFileInfo::exists(p)) return ctx.fail(kExitBadInput, QStringLiteral("%1: no such file").arg(p));
  }
  impact::ImpactModel model;
  FeatureTable table;
  try {
    model = loadImpactModel(model_path.toStdString());
    table = loadFeatureTable(features_path.toStdString(), FeatureLabels::kOptional);
  } catch (const ImportError& e) {
    return ctx.fail(kExitBadInput, QString::fromStdString(e.what()));
  }
  QJsonArray labels;
  std::string text;
  for (const impact::Features& x : table.x) {
    const std::string_view label = impact::label(model.classifier->predict(x).label);
    labels.append(qs(label));
    text.append(label).append("\n");
  }
  if (ctx.json()) {
    ctx.result(QJsonObject{{QStringLiteral("labels"), labels}}, {});
  } else {
    ctx.streams.out << text << std::flush;
  }
  return kExitOk;
}

}  // namespace ridescope::cli
