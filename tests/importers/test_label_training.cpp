// The training set from a label set (label_training.h) on the bumpy ride of closed-form
// signals (tests/support/bumpy_ride.h), written as a CSV log: a window for every labelled
// bump at its peak, service windows clear of the labels and of the bump nobody labelled,
// and a ride whose file changed since it was labelled left out with a note.

#include "importers/label_training.h"

#include "importers/ride_loader.h"

#include "../support/bumpy_ride.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <algorithm>

namespace ridescope {
namespace {

using ::testing::HasSubstr;
using impact::ImpactClass;
using test::kBumpRise_s;
using test::kBumps_s;

class LabelTraining : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    writeRide(test::bumpyRideCsv());
    sha256_ = loadRideFile(ridePath()).ride.metadata.source_sha256;
    // The first two bumps labelled at their tops, the third left unlabelled.
    set_.put(ridePath(), sha256_, {kBumps_s[0], ImpactClass::Mild, "kg", "2024-05-01T10:00:00Z"});
    set_.put(ridePath(), sha256_, {kBumps_s[1], ImpactClass::Severe, "kg", "2024-05-01T10:00:05Z"});
  }
  std::string ridePath() const { return QDir(dir_.path()).filePath(QStringLiteral("bumpy.csv")).toStdString(); }
  void writeRide(const std::string& csv) {
    QFile file(QString::fromStdString(ridePath()));
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(csv.data(), static_cast<qint64>(csv.size()));
  }

  QTemporaryDir dir_;
  std::string sha256_;
  LabelSet set_;
};

// Service windows are the whole seconds [k, k + 1] of the ride (Δt_buf = 1 s from its first sample).
bool serviceWindowHolds(const LabelTrainingSet& found, double t_s) {
  return std::any_of(found.windows.begin(), found.windows.end(), [&](const impact::LabelledWindow& w) {
    return w.label == ImpactClass::Service && w.window.t_start_s <= t_s && w.window.t_end_s >= t_s;
  });
}

TEST_F(LabelTraining, EachLabelledBumpGivesItsWindowAndTheRestAreServiceLoads) {
  const LabelTrainingSet found = trainingSetFromLabels(set_);
  EXPECT_TRUE(found.notes.empty()) << found.notes.front();
  EXPECT_EQ(found.labels_used, 2u);
  ASSERT_EQ(found.ride.size(), found.windows.size());
  const auto counts = found.classCounts();
  EXPECT_EQ(counts[1], 1u);
  EXPECT_EQ(counts[2], 1u);
  for (const impact::LabelledWindow& w : found.windows) {
    if (w.label == ImpactClass::Service) {
      EXPECT_EQ(w.source, impact::kServiceWindow);
      continue;
    }
    const double bump = kBumps_s[w.label == ImpactClass::Mild ? 0 : 1];
    // The peak found near the mark: the rise of ṡ_ft, 30 ms before the top.
    EXPECT_GE(w.window.t_peak_s, bump - kBumpRise_s - 1e-9);
    EXPECT_LE(w.window.t_peak_s, bump + 1e-9);
    EXPECT_NEAR(w.window.t_end_s - w.window.t_start_s, 1.0, 1e-9);
  }
  // 60 whole seconds; those reaching within 1 s of a label are not service loads (the four
  // [t − 2, t − 1] … [t + 1, t + 2] of a label on a whole second t), nor the two or three that
  // the unlabelled third bump's candidate window (1 s) touches.
  EXPECT_GE(counts[0], 60u - 4 - 4 - 3);
  EXPECT_LE(counts[0], 60u - 4 - 4 - 2);
  for (double t : {kBumps_s[0], kBumps_s[1], kBumps_s[2]}) EXPECT_FALSE(serviceWindowHolds(found, t)) << t;
  EXPECT_TRUE(serviceWindowHolds(found, 30.5));
}

TEST_F(LabelTraining, WithoutTheCandidateRuleAnUnlabelledBumpWouldBeAServiceLoad) {
  LabelTrainingOptions options;
  options.exclude_unlabelled_candidates = false;
  const LabelTrainingSet found = trainingSetFromLabels(set_, options);
  EXPECT_TRUE(serviceWindowHolds(found, kBumps_s[2]));
  EXPECT_EQ(found.classCounts()[0], 60u - 4 - 4);
  options.service_windows = false;
  EXPECT_EQ(trainingSetFromLabels(set_, options).windows.size(), 2u);
}

TEST_F(LabelTraining, ARideWhoseFileChangedIsLeftOutWithANote) {
  std::string csv = test::bumpyRideCsv();
  csv.replace(csv.find("\n0.01,"), 6, "\n0.010,");  // the same numbers, other bytes
  writeRide(csv);
  const LabelTrainingSet found = trainingSetFromLabels(set_);
  EXPECT_TRUE(found.windows.empty());
  ASSERT_EQ(found.notes.size(), 1u);
  EXPECT_THAT(found.notes[0], HasSubstr(ridePath() + ": changed since it was labelled"));

  QFile::remove(QString::fromStdString(ridePath()));
  const LabelTrainingSet gone = trainingSetFromLabels(set_);
  ASSERT_EQ(gone.notes.size(), 1u);
  EXPECT_THAT(gone.notes[0], HasSubstr(ridePath() + ": cannot open"));
}

TEST_F(LabelTraining, ALabelTooNearTheEndHasNoWindowAndSaysSo) {
  set_.put(ridePath(), sha256_, {59.9, ImpactClass::Mild, "kg", "2024-05-01T10:00:09Z"});
  const LabelTrainingSet found = trainingSetFromLabels(set_);
  EXPECT_EQ(found.labels_used, 2u);
  ASSERT_EQ(found.notes.size(), 1u);
  EXPECT_THAT(found.notes[0], HasSubstr("the label at 59.9 s has no whole window"));
}

TEST_F(LabelTraining, CancelStops) {
  EXPECT_THROW(trainingSetFromLabels(set_, {}, {}, [](double) { return false; }), ImportCanceled);
}

}  // namespace
}  // namespace ridescope
