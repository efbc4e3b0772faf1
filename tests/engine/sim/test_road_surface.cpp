#include "ridescope/engine/sim/road_surface.h"

#include "ridescope/engine/road/road_psd.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ridescope::sim {
namespace {

SegmentSpec segment(double length_m, road::RoadClass c) {
  SegmentSpec s;
  s.length_m = length_m;
  s.road_class = c;
  s.speed_start_mps = s.speed_end_mps = 15.0;
  return s;
}

// sqrt of the ISO PSD of eq. 3.12 integrated over the generated band:
// G0 n0^2 (1/n_min - 1/n_max).
double closedFormStd(road::RoadClass c) {
  const double g0 = road::gdN0Mean_m3(c);
  const road::GeneratorOptions band = RoadSurfaceOptions{}.generator;
  return std::sqrt(g0 * road::kN0_cpm * road::kN0_cpm * (1.0 / band.n_min_cpm - 1.0 / band.n_max_cpm));
}

TEST(RoadSurface, EverySegmentMatchesItsClassStd) {
  Scenario sc;
  sc.seed = 7;
  const road::RoadClass classes[] = {road::RoadClass::A, road::RoadClass::C, road::RoadClass::B,
                                     road::RoadClass::E, road::RoadClass::D};
  for (road::RoadClass c : classes) sc.segments.push_back(segment(1000.0, c));
  const Route route = Route::build(sc);
  const RoadSurface rs = RoadSurface::build(sc, route);
  for (std::size_t i = 0; i < sc.segments.size(); ++i) {
    double sum = 0.0, sum2 = 0.0;
    int n = 0;
    for (double s = route.segmentStart_m(i) + 5.0; s < route.segmentEnd_m(i) - 5.0; s += 0.05) {
      const double z = rs.elevation_m(s);
      sum += z;
      sum2 += z * z;
      ++n;
      EXPECT_EQ(rs.roadClass(s), classes[i]);
    }
    const double mean = sum / n;
    const double sd = std::sqrt(sum2 / n - mean * mean);
    const double expected = closedFormStd(classes[i]);
    EXPECT_GT(sd, expected / 1.5) << "segment " << i;
    EXPECT_LT(sd, expected * 1.5) << "segment " << i;
  }
}

TEST(RoadSurface, ClassTransitionIsWindowedAndContinuous) {
  Scenario sc;
  sc.segments = {segment(100.0, road::RoadClass::A), segment(100.0, road::RoadClass::D)};
  const Route route = Route::build(sc);
  const RoadSurface rs = RoadSurface::build(sc, route);
  // Crossfade of 4 m centred on s = 100 m.
  EXPECT_EQ(rs.classBlend(97.9).weight_to, 0.0);
  const ClassBlend mid = rs.classBlend(100.0);
  EXPECT_EQ(mid.from, road::RoadClass::A);
  EXPECT_EQ(mid.to, road::RoadClass::D);
  EXPECT_NEAR(mid.weight_to, 0.5, 1e-12);
  EXPECT_EQ(rs.roadClass(99.0), road::RoadClass::A);
  EXPECT_EQ(rs.roadClass(101.0), road::RoadClass::D);
  EXPECT_EQ(rs.classBlend(102.1).from, road::RoadClass::D);
  // No step: neighbouring grid values differ no more than inside class D.
  double max_step_d = 0.0, max_step_tr = 0.0;
  for (double s = 110.0; s < 190.0; s += 0.05) {
    max_step_d = std::max(max_step_d, std::abs(rs.profile_m(s + 0.05) - rs.profile_m(s)));
  }
  for (double s = 97.0; s < 103.0; s += 0.05) {
    max_step_tr = std::max(max_step_tr, std::abs(rs.profile_m(s + 0.05) - rs.profile_m(s)));
  }
  EXPECT_LE(max_step_tr, 1.5 * max_step_d);
}

TEST(RoadSurface, SameSeedSameRoadOtherSeedOtherRoad) {
  Scenario sc;
  sc.seed = 42;
  sc.segments = {segment(300.0, road::RoadClass::C), segment(300.0, road::RoadClass::C)};
  const Route route = Route::build(sc);
  const RoadSurface a = RoadSurface::build(sc, route);
  const RoadSurface b = RoadSurface::build(sc, route);
  ASSERT_EQ(a.grid().size(), b.grid().size());
  for (std::size_t k = 0; k < a.grid().size(); ++k) ASSERT_EQ(a.grid()[k], b.grid()[k]);
  sc.seed = 43;
  const RoadSurface c = RoadSurface::build(sc, route);
  EXPECT_NE(a.grid()[1000], c.grid()[1000]);
  // The two segments of the same class are different realisations.
  EXPECT_NE(a.profile_m(50.0), a.profile_m(350.0));
}

TEST(RoadSurface, MeasuredProfileIsDetrendedAndRepeated) {
  Scenario sc;
  SegmentSpec seg = segment(100.0, road::RoadClass::B);
  MeasuredProfile m;
  m.source = "test";
  for (int i = 0; i <= 100; ++i) {
    const double x = 0.1 * i;
    m.x_m.push_back(x);
    m.z_m.push_back(0.01 * std::sin(2.0 * std::numbers::pi * x / 10.0) + 0.002 * x);
  }
  seg.road_profile = m;
  sc.segments = {seg};
  const Route route = Route::build(sc);
  const RoadSurface rs = RoadSurface::build(sc, route);
  for (double x = 0.0; x < 10.0; x += 0.25) {
    const double expected = 0.01 * std::sin(2.0 * std::numbers::pi * x / 10.0);
    EXPECT_NEAR(rs.profile_m(x), expected, 1e-4) << x;
    EXPECT_NEAR(rs.profile_m(x + 30.0), expected, 1e-4) << x;
  }
  seg.road_profile->x_m[5] = seg.road_profile->x_m[4];
  sc.segments = {seg};
  try {
    (void)RoadSurface::build(sc, route);
    FAIL() << "a non-increasing x must be refused";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.fault().key, "segments[0].road_profile");
  }
}

Scenario obstacleScenario(ObstacleType type, double at, double h, double len) {
  Scenario sc;
  sc.segments = {segment(100.0, road::RoadClass::A)};
  ObstacleSpec o;
  o.type = type;
  o.at_m = at;
  o.height_m = h;
  o.length_m = len;
  sc.obstacles.push_back(o);
  return sc;
}

TEST(RoadSurface, PotholeHasItsDepthAndLength) {  // Table 4.2 #4
  const Scenario sc = obstacleScenario(ObstacleType::Pothole, 50.0, 0.05, 0.3);
  const Route route = Route::build(sc);
  const RoadSurface rs = RoadSurface::build(sc, route);
  EXPECT_DOUBLE_EQ(rs.obstacle_m(49.99), 0.0);
  EXPECT_DOUBLE_EQ(rs.obstacle_m(50.15), -0.05);
  EXPECT_NEAR(rs.obstacle_m(50.025), -0.025, 1e-12);  // the sloped edge
  EXPECT_DOUBLE_EQ(rs.obstacle_m(50.31), 0.0);
  EXPECT_NEAR(rs.elevation_m(50.15) - rs.profile_m(50.15), -0.05, 1e-15);
  ASSERT_TRUE(rs.obstacleAt(50.1).has_value());
  EXPECT_EQ(rs.obstacleAt(50.1)->type, ObstacleType::Pothole);
  EXPECT_EQ(rs.obstacleAt(50.1)->index, 0u);
  EXPECT_FALSE(rs.obstacleAt(50.4).has_value());
  EXPECT_DOUBLE_EQ(rs.obstacles()[0].height_m, -0.05);
}

TEST(RoadSurface, KerbIsAStepNotAWall) {  // Table 4.2 #6
  const Scenario up = obstacleScenario(ObstacleType::Kerb, 40.0, 0.14, 0.0);
  const Route route = Route::build(up);
  const RoadSurface rs = RoadSurface::build(up, route);
  EXPECT_DOUBLE_EQ(rs.obstacle_m(39.999), 0.0);
  EXPECT_NEAR(rs.obstacle_m(40.0075), 0.07, 1e-12);  // halfway up the 1.5 cm ramp
  EXPECT_DOUBLE_EQ(rs.obstacle_m(40.02), 0.14);
  EXPECT_DOUBLE_EQ(rs.obstacle_m(90.0), 0.14);  // stays up
  const Scenario both = obstacleScenario(ObstacleType::Kerb, 40.0, 0.14, 2.0);
  const RoadSurface rs2 = RoadSurface::build(both, route);
  EXPECT_DOUBLE_EQ(rs2.obstacle_m(41.0), 0.14);
  EXPECT_DOUBLE_EQ(rs2.obstacle_m(42.04), 0.0);
}

TEST(RoadSurface, SpeedTableRampsPlateauRamps) {  // Table 4.2 #3: 20 cm
  const Scenario sc = obstacleScenario(ObstacleType::SpeedTable, 30.0, 0.2, 4.0);
  const Route route = Route::build(sc);
  const RoadSurface rs = RoadSurface::build(sc, route);
  EXPECT_NEAR(rs.obstacle_m(30.5), 0.1, 1e-12);  // 1:5 ramp of 1 m
  EXPECT_DOUBLE_EQ(rs.obstacle_m(31.0), 0.2);
  EXPECT_DOUBLE_EQ(rs.obstacle_m(33.0), 0.2);
  EXPECT_DOUBLE_EQ(rs.obstacle_m(35.0), 0.2);
  EXPECT_NEAR(rs.obstacle_m(35.5), 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(rs.obstacle_m(36.0), 0.0);
  EXPECT_NEAR(rs.obstacles()[0].end_s_m, 36.0, 1e-12);
}

TEST(RoadSurface, RailCrossingHasTwoRailsAndFlangeways) {  // Table 4.2 #1, #2
  const Scenario sc = obstacleScenario(ObstacleType::RailCrossing, 20.0, 0.03, 0.0);
  const Route route = Route::build(sc);
  const RoadSurface rs = RoadSurface::build(sc, route);
  EXPECT_DOUBLE_EQ(rs.obstacle_m(20.035), 0.03);        // rail 1 head
  EXPECT_DOUBLE_EQ(rs.obstacle_m(20.10), -0.04);        // flangeway 1
  EXPECT_DOUBLE_EQ(rs.obstacle_m(20.8), 0.0);           // between the rails
  EXPECT_DOUBLE_EQ(rs.obstacle_m(20.07 + 1.435 - 0.03), -0.04);  // flangeway 2
  EXPECT_DOUBLE_EQ(rs.obstacle_m(20.07 + 1.435 + 0.035), 0.03);  // rail 2 head
  EXPECT_DOUBLE_EQ(rs.obstacle_m(21.6), 0.0);
  EXPECT_NEAR(rs.obstacles()[0].end_s_m - 20.0, 1.575, 1e-12);
}

TEST(RoadSurface, RefusesObstaclesOffTheRouteOrOverlapping) {
  auto key = [](const Scenario& sc) -> std::string {
    try {
      (void)RoadSurface::build(sc, Route::build(sc));
    } catch (const ScenarioError& e) {
      return e.fault().key;
    }
    return "";
  };
  EXPECT_EQ(key(obstacleScenario(ObstacleType::Pothole, 150.0, 0.05, 0.3)), "obstacles[0].at_m");
  EXPECT_EQ(key(obstacleScenario(ObstacleType::Pothole, 10.0, 0.0, 0.3)),
            "obstacles[0].height_m");
  Scenario two = obstacleScenario(ObstacleType::SpeedTable, 10.0, 0.2, 2.0);
  ObstacleSpec p;
  p.type = ObstacleType::Pothole;
  p.at_m = 11.0;
  p.height_m = 0.05;
  p.length_m = 0.3;
  two.obstacles.push_back(p);
  EXPECT_EQ(key(two), "obstacles[1].at_m");
}

TEST(RoadSurface, GridCoversTenKilometresAtItsStep) {
  // How long this takes is measured by bench_simulate, not here.
  Scenario sc;
  for (int i = 0; i < 10; ++i) sc.segments.push_back(segment(1000.0, road::RoadClass::C));
  const Route route = Route::build(sc);
  const RoadSurface rs = RoadSurface::build(sc, route);
  EXPECT_EQ(rs.grid().size(), 200002u);  // 10 km at 0.05 m, both ends
}

// A scenario's road_max_cycles_per_m carries the class line over Table 3.3's top band
// (n_c = 4 cycles/m): the road's Welch PSD there is eq. 3.12's; ISO 8608's default band ends
// at 2.83 cycles/m and leaves it nearly empty.
TEST(RoadSurface, TheScenarioCanCarryTheClassLineOverTheTopOctaveBand) {
  const road::RoadClass c = road::RoadClass::D;
  const std::size_t top = road::kOctaveCount - 1;
  auto topBand = [&](double road_max_cpm) {
    Scenario sc;
    sc.seed = 11;
    sc.road_max_cpm = road_max_cpm;
    sc.segments = {segment(2000.0, c)};
    const Route route = Route::build(sc);
    const RoadSurface rs = RoadSurface::build(sc, route);
    std::vector<double> z;
    for (double s = 10.0; s < 1990.0; s += 0.05) z.push_back(rs.elevation_m(s));
    const road::Psd psd = road::displacementPsd(z, 0.05, road::PsdOptions{.tukey_r = 0.5, .segment = 2048});
    road::OctaveOptions options;
    options.n_max_cpm = 10.0;
    return road::smoothOctaves(psd, options).gd_m3[top];
  };
  const double line = road::classOctavePsd_m3(c, top);
  EXPECT_NEAR(std::log10(topBand(road::kClassifiedBandsMax_cpm) / line), 0.0, 0.1);
  EXPECT_LT(topBand(road::kIsoBandMax_cpm) / line, 0.3);
}

}  // namespace
}  // namespace ridescope::sim
