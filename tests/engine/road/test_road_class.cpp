// ISO 8608 class table against the reference file and the thesis' Tables 3.1 and 3.3.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "reference_json.h"
#include "ridescope/engine/road/road_class.h"
#include "ridescope/engine/road/road_psd.h"

namespace ridescope::road {
namespace {

using test::jsonNumber;
using test::readFile;
using test::sharedPath;

TEST(RoadClass, MeansMatchReferenceFile) {
  const std::string json = readFile(sharedPath("reference/iso8608/iso8608_classes.json"));
  EXPECT_DOUBLE_EQ(jsonNumber(json, "n0_cycles_per_m"), kN0_cpm);
  EXPECT_DOUBLE_EQ(jsonNumber(json, "w"), kWaviness);
  for (RoadClass c : kAllRoadClasses) {
    const std::string key(1, letter(c));
    const double mean = jsonNumber(json, key, "Gd_n0_geometric_mean_1e-6_m3") * 1e-6;
    EXPECT_DOUBLE_EQ(gdN0Mean_m3(c), mean) << key;
    const auto limits =
        test::jsonNumbers(json, key, 2, "class_limits_Gd_n0_1e-6_m3_DERIVED");
    if (c != RoadClass::A) {
      EXPECT_DOUBLE_EQ(gdN0Lower_m3(c), limits[0] * 1e-6) << key;
    }
    EXPECT_DOUBLE_EQ(gdN0Upper_m3(c), limits[1] * 1e-6) << key;
  }
}

TEST(RoadClass, Table31Properties) {
  // Thesis Table 3.1 (E with 4096, see the thesis notes).
  EXPECT_DOUBLE_EQ(gdN0Mean_m3(RoadClass::E), 4096e-6);
  EXPECT_DOUBLE_EQ(info(RoadClass::A).v_max_m_per_s, 60.0);
  EXPECT_DOUBLE_EQ(info(RoadClass::D).v_max_m_per_s, 20.0);
  EXPECT_DOUBLE_EQ(info(RoadClass::H).v_max_m_per_s, 5.0);
  EXPECT_DOUBLE_EQ(info(RoadClass::C).iri_lower_bound_m_per_km, 6.3);
  EXPECT_DOUBLE_EQ(info(RoadClass::H).iri_lower_bound_m_per_km, 198.5);
  EXPECT_EQ(info(RoadClass::B).description, "Normal pavements");
  EXPECT_NEAR(iriAtClassMean_m_per_km(RoadClass::C), 6.3 * std::sqrt(2.0), 1e-12);
}

TEST(RoadClass, LettersRoundTrip) {
  for (RoadClass c : kAllRoadClasses) {
    const std::string s(1, letter(c));
    ASSERT_TRUE(parseRoadClass(s).has_value());
    EXPECT_EQ(*parseRoadClass(s), c);
  }
  EXPECT_EQ(parseRoadClass("d"), RoadClass::D);
  EXPECT_FALSE(parseRoadClass("I").has_value());
  EXPECT_FALSE(parseRoadClass("").has_value());
  EXPECT_FALSE(parseRoadClass("AB").has_value());
}

TEST(RoadClass, ClassifyByLimits) {
  EXPECT_EQ(classify(1e-9), RoadClass::A);
  EXPECT_EQ(classify(0.0), RoadClass::A);
  EXPECT_EQ(classify(std::nan("")), RoadClass::A);
  EXPECT_EQ(classify(1.0), RoadClass::H);
  for (RoadClass c : kAllRoadClasses) {
    EXPECT_EQ(classify(gdN0Mean_m3(c)), c);
    EXPECT_EQ(classify(gdN0Upper_m3(c) * 0.999), c);
    if (c != RoadClass::A) {
      EXPECT_EQ(classify(gdN0Lower_m3(c)), c);
    }
  }
}

TEST(RoadClass, OctaveBandsAndMeansOfTable33) {
  const auto& bands = octaveBands();
  EXPECT_EQ(bands.front().exponent, -7);
  EXPECT_EQ(bands.back().exponent, 2);
  EXPECT_NEAR(bands[0].n_c_cpm, 0.0078, 5e-5);
  EXPECT_NEAR(bands[1].n_c_cpm, 0.0156, 5e-5);
  EXPECT_NEAR(bands[2].n_c_cpm, 0.0313, 6e-5);
  EXPECT_DOUBLE_EQ(bands[9].n_c_cpm, 4.0);
  // Table 3.3 (1e-6 m^3), printed rounded.
  struct Row { std::size_t band; RoadClass c; double value; double tol; };
  const Row rows[] = {
      {0, RoadClass::A, 2621, 1},        {0, RoadClass::H, 42949668, 10},
      {1, RoadClass::A, 655, 1},         {2, RoadClass::B, 655, 1},
      {3, RoadClass::D, 2621, 1},        {4, RoadClass::A, 10, 0.5},
      {4, RoadClass::H, 167772, 1},      {5, RoadClass::A, 2.56, 0.01},
      {6, RoadClass::E, 164, 1},         {7, RoadClass::A, 0.16, 0.01},
      {8, RoadClass::F, 41, 0.5},        {9, RoadClass::A, 0.01, 0.005},
      {9, RoadClass::H, 164, 1},         {7, RoadClass::G, 655, 1},
  };
  for (const Row& r : rows) {
    EXPECT_NEAR(classOctavePsd_m3(r.c, r.band) * 1e6, r.value, r.tol)
        << "band " << r.band << " class " << letter(r.c);
  }
}

}  // namespace
}  // namespace ridescope::road
