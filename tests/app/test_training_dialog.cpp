// The training dialog (training_dialog.h) on a labelled ride of closed-form signals: 32 bumps
// of two heights (tests/support/bumpy_ride.h), the 3 cm ones labelled mild and the 8 cm ones
// severe. The cross-validation runs in the worker and its confusion matrix is the engine's
// (crossValidate on the same training set, called here); the separable bumps are all found,
// severe ones 100 % (section 4.6.2); the scatter holds every observation (Figure 4.10), the
// decision surfaces are the classifiers' predictions (Figure 4.13); the saved model reads
// back; used, it flags each bump with the class of its height; cancel stops a run.
// Screenshots of the dialog are left in artifacts/.

#include "app/labelling_controller.h"
#include "app/main_window.h"
#include "app/ride_controller.h"
#include "app/training_dialog.h"
#include "importers/impact_model_file.h"
#include "importers/label_training.h"
#include "importers/ride_loader.h"
#include "widgets/decision_surface_view.h"

#include "../support/artifacts.h"
#include "../support/bumpy_ride.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QLocale>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

using namespace ridescope;
using impact::ImpactClass;

namespace {

constexpr int kBumps = 32;
constexpr double kMild_m = 0.03;
constexpr double kSevere_m = 0.08;

test::BumpySpec twoHeights() {
  test::BumpySpec spec;
  spec.duration_s = 5.0 + 7.0 * kBumps;
  spec.bumps.clear();
  for (int k = 0; k < kBumps; ++k) spec.bumps.push_back({5.0 + 7.0 * k, k % 4 == 3 ? kSevere_m : kMild_m});
  return spec;
}

TEST(TrainingDialog, CrossValidatesTrainsAndShowsTheFeatureSpace) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const test::BumpySpec spec = twoHeights();
  const QString ride_path = dir.filePath(QStringLiteral("bumps.csv"));
  {
    QFile file(ride_path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    const std::string csv = test::bumpyRideCsv(spec);
    file.write(csv.data(), static_cast<qint64>(csv.size()));
  }
  // Every bump labelled at its top by its height.
  const std::string sha = loadRideFile(ride_path.toStdString()).ride.metadata.source_sha256;
  LabelSet labels;
  for (const test::Bump& b : spec.bumps) {
    labels.put(QDir::cleanPath(ride_path).toStdString(), sha,
               {b.t_s, b.height_m == kSevere_m ? ImpactClass::Severe : ImpactClass::Mild, "tester", "2024-05-01T10:00:00Z"});
  }
  const QString labels_path = dir.filePath(QStringLiteral("labels.json"));
  saveLabelsFile(labels_path.toStdString(), labels);

  MainWindow window;
  window.resize(1600, 1000);
  window.show();
  LabellingController* labelling = window.labellingController();
  ASSERT_TRUE(labelling->openLabels(labels_path));
  QSignalSpy opened(window.rideController(), &RideController::rideOpened);
  window.openFiles({ride_path});
  ASSERT_TRUE(opened.wait(60'000));
  const int loaded = opened.takeFirst().at(0).toInt();
  // … and analysed (with the bundled model), as the window's Ride menu does.
  window.rideController()->analyze(loaded);
  ASSERT_TRUE(opened.wait(120'000));
  const int analysed = opened.takeFirst().at(0).toInt();
  ASSERT_NE(window.rides()->find(analysed), nullptr);
  ASSERT_NE(window.rides()->find(analysed)->analysis, nullptr);

  TrainingDialog* dialog = labelling->trainingDialog();
  ASSERT_NE(dialog, nullptr);
  EXPECT_EQ(dialog->classifierBox()->count(), 9);  // Table 4.4
  EXPECT_EQ(dialog->classifier(), impact::ClassifierKind::DecisionTree);
  EXPECT_EQ(dialog->folds(), 5);
  dialog->show();
  QSignalSpy finished(dialog, &TrainingDialog::trainingFinished);
  dialog->run();
  EXPECT_TRUE(dialog->running());
  ASSERT_TRUE(finished.wait(120'000));
  ASSERT_TRUE(finished.takeFirst().at(0).toBool()) << dialog->errorLabel()->text().toStdString();
  const auto outcome = dialog->outcome();
  ASSERT_NE(outcome, nullptr);

  // The training set: every bump once with its label, the rest service loads.
  const auto counts = outcome->set.set.classCounts();
  EXPECT_EQ(counts[1], 24u);
  EXPECT_EQ(counts[2], 8u);
  EXPECT_GT(counts[0], 100u);
  EXPECT_TRUE(dialog->summaryLabel()->text().contains(QStringLiteral("24 mild and 8 severe")))
      << dialog->summaryLabel()->text().toStdString();

  // The same matrix as the engine's cross-validation of the same set.
  const LabelTrainingSet windows = trainingSetFromLabels(labelling->labels());
  const impact::StandardisedSet set = impact::standardise(windows.windows);
  impact::ClassifierOptions options;
  const impact::CrossValidationResult cv =
      impact::crossValidate(impact::ClassifierKind::DecisionTree, options, set.set, 5, 1);
  QTableWidget* table = dialog->confusionTable();
  const QLocale locale;
  for (int a = 0; a < 3; ++a) {
    for (int p = 0; p < 3; ++p) {
      EXPECT_EQ(table->item(a, p)->text(), locale.toString(static_cast<qulonglong>(cv.confusion.counts[a][p])))
          << a << "," << p;
    }
  }
  EXPECT_EQ(cv.confusion.total(), outcome->set.set.size());
  // Bumps of 3 and 8 cm over smooth riding are told apart: severe ones all found.
  EXPECT_GE(cv.confusion.accuracy(), 0.99);
  EXPECT_EQ(cv.confusion.tpr(ImpactClass::Severe), 1.0);
  EXPECT_EQ(table->item(2, 3)->text(), locale.toString(100.0, 'f', 1));  // TPR severe
  EXPECT_EQ(table->item(3, 3)->text(), locale.toString(100.0 * cv.confusion.accuracy(), 'f', 1));

  // Figure 4.10: every observation in its class' colour.
  DecisionSurfaceView* scatter = dialog->scatterView();
  EXPECT_EQ(scatter->pointCount(ImpactClass::Service), static_cast<int>(counts[0]));
  EXPECT_EQ(scatter->pointCount(ImpactClass::Mild), 24);
  EXPECT_EQ(scatter->pointCount(ImpactClass::Severe), 8);
  EXPECT_FALSE(scatter->hasSurface());
  // Figure 4.13: the surface is the trained model's prediction at the cells' centres.
  DecisionSurfaceView* surface = dialog->surfaceView();
  ASSERT_TRUE(surface->hasSurface());
  const DecisionGrid& grid = outcome->surfaces.front().grid;
  ASSERT_FALSE(grid.empty());
  for (int j = 0; j < grid.n2; j += 7) {
    for (int i = 0; i < grid.n1; i += 7) {
      EXPECT_EQ(grid.at(i, j), outcome->model.classifier->predict({grid.x1(i), grid.x2(j)}).label) << i << "," << j;
      EXPECT_EQ(surface->shadedClassAt(grid.x1(i), grid.x2(j)), grid.at(i, j));
    }
  }
  int severe_shaded = 0;
  for (std::size_t k = 0; k < outcome->set.set.size(); ++k) {
    if (outcome->set.set.y[k] == ImpactClass::Severe &&
        surface->shadedClassAt(outcome->set.set.x[k][0], outcome->set.set.x[k][1]) == ImpactClass::Severe)
      ++severe_shaded;
  }
  EXPECT_GE(severe_shaded, 7);
  ASSERT_EQ(dialog->allSurfaces().size(), 9);
  for (DecisionSurfaceView* v : dialog->allSurfaces())
    EXPECT_TRUE(v->hasSurface()) << v->title().toStdString() << ": " << v->toolTip().toStdString();

  dialog->tabs()->setCurrentIndex(1);
  QApplication::processEvents();
  dialog->grab().save(testArtifact(QStringLiteral("training_dialog.png")));
  dialog->tabs()->setCurrentIndex(2);
  QApplication::processEvents();
  dialog->grab().save(testArtifact(QStringLiteral("training_dialog_surfaces.png")));
  dialog->tabs()->setCurrentIndex(0);
  QApplication::processEvents();
  dialog->grab().save(testArtifact(QStringLiteral("training_dialog_scatter.png")));

  // The saved model reads back as trained.
  const QString model_path = dir.filePath(QStringLiteral("model.json"));
  QString error;
  ASSERT_TRUE(dialog->saveModel(model_path, &error)) << error.toStdString();
  const ImpactModelFile file = loadImpactModelFile(model_path.toStdString());
  EXPECT_EQ(file.model.classifier->kind(), impact::ClassifierKind::DecisionTree);
  ASSERT_TRUE(file.training.has_value());
  EXPECT_EQ(file.training->class_counts, std::optional(counts));
  EXPECT_EQ(file.training->cv_folds, std::optional(5));
  EXPECT_EQ(file.training->cv_accuracy, std::optional(cv.confusion.accuracy()));
  EXPECT_EQ(file.training->source, "labels.json");

  // Used, the model flags every bump as the class of its height, in the labelling tool's
  // candidates and in the open ride's analysis, detected again.
  QSignalSpy redetected(labelling, &LabellingController::redetected);
  dialog->useModel();
  ASSERT_NE(labelling->model(), nullptr);
  const impact::CandidateSearch& found = labelling->search();
  EXPECT_TRUE(found.model_standardisation);
  ASSERT_EQ(found.candidates.size(), static_cast<std::size_t>(kBumps));
  for (std::size_t i = 0; i < found.candidates.size(); ++i) {
    const impact::LabelCandidate& c = found.candidates[i];
    EXPECT_TRUE(c.flagged) << i;

    ASSERT_TRUE(found.windows[c.window].prediction.has_value());
    EXPECT_EQ(found.windows[c.window].prediction->label,
              spec.bumps[i].height_m == kSevere_m ? ImpactClass::Severe : ImpactClass::Mild)
        << i;
  }

  ASSERT_TRUE(redetected.wait(120'000));
  const QList<QVariant> replaced = redetected.takeFirst();
  EXPECT_EQ(replaced.at(0).toInt(), analysed);
  EXPECT_EQ(window.rides()->find(analysed), nullptr);
  const OpenRide* again = window.rides()->find(replaced.at(1).toInt());
  ASSERT_NE(again, nullptr);
  ASSERT_NE(again->analysis, nullptr);
  ASSERT_TRUE(again->analysis->result.impacts.has_value());
  const std::vector<impact::ImpactEvent>& events = again->analysis->result.impacts->events;
  ASSERT_EQ(events.size(), static_cast<std::size_t>(kBumps));
  for (std::size_t i = 0; i < events.size(); ++i) {
    EXPECT_NEAR(events[i].t_s, spec.bumps[i].t_s, 0.05) << i;
    EXPECT_EQ(events[i].label, spec.bumps[i].height_m == kSevere_m ? ImpactClass::Severe : ImpactClass::Mild) << i;
  }

  // Cancelled, a run reports nothing and leaves the last outcome shown.
  dialog->setClassifier(impact::ClassifierKind::SvmGaussian);
  dialog->run();
  dialog->cancel();
  ASSERT_TRUE(finished.wait(120'000));
  const QList<QVariant> canceled = finished.takeFirst();
  EXPECT_FALSE(canceled.at(0).toBool());
  EXPECT_TRUE(canceled.at(1).toString().isEmpty());
  EXPECT_EQ(dialog->outcome(), outcome);
  EXPECT_FALSE(dialog->running());
}

}  // namespace
