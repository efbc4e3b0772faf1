// The bundled sample ride: it touches everything the product shows.

#include "importers/scenario_file.h"
#include "simulation_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

using namespace ridescope;

namespace {
const sim::Scenario& sampleScenario() {
  static const sim::Scenario s = loadScenario(RIDESCOPE_SOURCE_DIR "/resources/scenarios/sample_ride.json");
  return s;
}
const sim::SimulationResult& sampleRide() {
  static const sim::SimulationResult r = sim::simulate(sampleScenario(), test::referenceVehicle());
  return r;
}
}  // namespace

TEST(SampleRide, LastsAboutTwentyMinutes) {
  const double duration = sampleRide().ride.find("v")->time_s().back();
  EXPECT_GT(duration, 15 * 60.0);
  EXPECT_LT(duration, 30 * 60.0);
}

TEST(SampleRide, EveryObstacleTypeIsASpecialEventOfTheTruth) {
  std::set<sim::ObstacleType> seen;
  std::set<std::string> labels;
  for (const sim::TruthEvent& e : sampleRide().events) {
    if (e.label != "none") seen.insert(e.obstacle);
    labels.insert(e.label);
  }
  EXPECT_EQ(seen.size(), 4u) << "pothole, kerb, speed table and rail crossing";
  EXPECT_TRUE(labels.contains("mild"));
  EXPECT_TRUE(labels.contains("severe"));
  EXPECT_EQ(sampleRide().events.size(), sampleScenario().obstacles.size());
  // The truth channel carries them.
  const auto ev = sampleRide().ride.find("true_event")->values();
  EXPECT_GT(std::count(ev.begin(), ev.end(), 2.0), 0);
  EXPECT_GT(std::count(ev.begin(), ev.end(), 1.0), 0);
}

TEST(SampleRide, RidesEveryRoadOfTheScenario) {
  std::set<int> classes;
  for (const auto& seg : sampleScenario().segments) classes.insert(static_cast<int>(seg.road_class));
  const auto truth = sampleRide().ride.find("true_road_class")->values();
  std::set<int> ridden;
  for (double c : truth) ridden.insert(static_cast<int>(c));
  EXPECT_EQ(ridden, classes);
  // Every curve of the scenario is a curve of the truth.
  std::size_t curves = 0;
  for (const auto& seg : sampleScenario().segments) curves += seg.curves.size();
  const auto id = sampleRide().ride.find("true_curve_id")->values();
  EXPECT_EQ(static_cast<std::size_t>(*std::max_element(id.begin(), id.end())), curves);
}

TEST(SampleRide, APassengerGetsOnAtTheStop) {
  const auto mass = sampleRide().ride.find("true_mass")->values();
  const double solo = test::referenceVehicle().vehicleMass_kg() + sampleScenario().load.total_kg();
  EXPECT_DOUBLE_EQ(mass.front(), solo);
  EXPECT_DOUBLE_EQ(mass.back(), solo + 94.0);
  // The reference motorcycle with an 85 kg rider weighs the thesis' 330 kg (Figure 2.11).
  EXPECT_DOUBLE_EQ(test::referenceVehicle().vehicleMass_kg() + 85.0, 330.0);
}

TEST(SampleRide, ClimbsAndDescendsTheMountain) {
  const auto slope = sampleRide().ride.find("true_slope")->values();
  EXPECT_NEAR(*std::max_element(slope.begin(), slope.end()), std::atan(0.09), 1e-6);
  EXPECT_NEAR(*std::min_element(slope.begin(), slope.end()), -std::atan(0.09), 1e-6);
}
