// The estimators' tuning of a vehicle file (vehicle.md, "Estimator tuning"; tuning_file.h):
// one table serves the reader, its messages and docs/tuning.md. Round trip, the defaults
// of the structs, the thesis' values in the shipped preset, and every refusal naming the
// file and the key.

#include "importers/tuning_file.h"
#include "importers/vehicle_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <algorithm>
#include <cstdlib>
#include <type_traits>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

namespace ridescope {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kReferencePath = std::string(RIDESCOPE_SOURCE_DIR) + "/resources/vehicles/reference.json";
const std::string kTuningDoc = std::string(RIDESCOPE_SOURCE_DIR) + "/docs/tuning.md";

QJsonObject json(const char* text) { return QJsonDocument::fromJson(QByteArray(text)).object(); }

std::string refusal(const QJsonObject& tuning, const std::string& source = "bike.json") {
  try {
    parseTuningObject(tuning, source);
  } catch (const ImportError& e) {
    return e.what();
  }
  return "(accepted)";
}

// A value for `key` that its rule admits and that differs from `current`.
QJsonValue otherValue(const TuningKey& key, const QJsonValue& current) {
  switch (key.rule) {
    case TuningRule::kResidue: return current.toString() == QLatin1String("ignore") ? QStringLiteral("half_cycles")
                                                                                    : QStringLiteral("ignore");
    case TuningRule::kOddOrZero: return current.toDouble() == 7.0 ? 9.0 : 7.0;
    case TuningRule::kBins: return current.toDouble() == 64.0 ? 50.0 : 64.0;
    case TuningRule::kFraction: return current.toDouble() == 0.25 ? 0.5 : 0.25;
    case TuningRule::kBoolean: return !current.toBool();
    case TuningRule::kThreeOrFive: return current.toDouble() == 5.0 ? 3.0 : 5.0;
    case TuningRule::kTwoThreeOrFive: return current.toDouble() == 2.0 ? 3.0 : 2.0;
    default: break;
  }
  const bool whole = std::visit(
      [](auto* field) {
        loads::LoadsConfig c;
        return !std::is_same_v<std::remove_reference_t<decltype(field(c))>, double>;
      },
      key.field);
  if (whole) return current.toDouble() + 3.0;
  return current.toDouble() == 0.0 ? 0.125 : current.toDouble() * 1.5 + 0.125;
}

TEST(TuningTable, EveryKeyIsNamedOnceAndDocumented) {
  std::set<std::string> paths;
  for (const TuningKey& k : tuningKeys()) {
    EXPECT_TRUE(paths.insert(k.path()).second) << k.path() << " twice";
    EXPECT_FALSE(k.unit.empty()) << k.path();
    EXPECT_GT(k.doc.size(), 10u) << k.path() << ": undocumented";
    bool group_known = false;
    for (const std::string_view g : tuningGroups()) group_known = group_known || g == k.group;
    EXPECT_TRUE(group_known) << k.path();
  }
  for (const std::string_view g : tuningGroups()) {
    EXPECT_TRUE(std::any_of(tuningKeys().begin(), tuningKeys().end(), [g](const TuningKey& k) { return k.group == g; }))
        << g << " has no key";
  }
}

// A field added to one of the tuning structs without a row in the table fails here: the
// rows of a group must account for every byte of its struct (the three pitch-compliance
// values of the slope estimator are derived from the vehicle by the loads chain and are not
// in the file).
std::size_t bytesOf(std::string_view group) {
  std::size_t bytes = 0;
  for (const TuningKey& k : tuningKeys()) {
    if (k.group != group) continue;
    bytes += std::visit(
        [](auto* field) {
          loads::LoadsConfig c;
          return sizeof(field(c));
        },
        k.field);
  }
  return bytes;
}

std::size_t roundUp8(std::size_t n) { return (n + 7) / 8 * 8; }

TEST(TuningTable, CoversEveryFieldOfTheTuningStructs) {
  EXPECT_EQ(roundUp8(bytesOf("slope") + 3 * sizeof(double)), sizeof(loads::SlopeEstimatorTuning));
  EXPECT_EQ(roundUp8(bytesOf("mass")), sizeof(loads::MassEstimatorTuning));
  EXPECT_EQ(roundUp8(bytesOf("driveline")), sizeof(loads::DrivelineTuning));
  EXPECT_EQ(roundUp8(bytesOf("preprocessing")), sizeof(loads::PreprocessorSettings));
  EXPECT_EQ(roundUp8(bytesOf("forces")), sizeof(loads::WheelForceSettings));
  EXPECT_EQ(roundUp8(bytesOf("curves")), sizeof(road::CurveEstimatorTuning));
  EXPECT_EQ(roundUp8(bytesOf("hilliness")), sizeof(road::HillinessTuning));
  EXPECT_EQ(roundUp8(bytesOf("roughness")), sizeof(road::RoughnessTuning));
  EXPECT_EQ(sizeof(loads::SlopeEstimatorTuning) + sizeof(loads::MassEstimatorTuning) + sizeof(loads::DrivelineTuning) +
                sizeof(loads::PreprocessorSettings) + sizeof(loads::WheelForceSettings) + roundUp8(bytesOf("rainflow")) +
                sizeof(road::CurveEstimatorTuning) + sizeof(road::HillinessTuning) + sizeof(road::RoughnessTuning),
            sizeof(loads::LoadsConfig))
      << "a field of LoadsConfig itself has no row in the table";
}

TEST(TuningTable, AnEmptyTuningIsTheStructDefaults) {
  const loads::LoadsConfig read = parseTuningObject({}, "bike.json");
  const loads::LoadsConfig defaults;
  for (const TuningKey& k : tuningKeys()) EXPECT_EQ(tuningValue(k, read), tuningValue(k, defaults)) << k.path();
  // Spot checks through the structs themselves, not the table: the thesis' R_s = 0.01
  // (section 2.3.1), n = 100 bins (Figure 2.15).
  EXPECT_EQ(read.slope.velocity_noise_variance_m2_per_s2, 0.01);
  EXPECT_EQ(read.bins, 100u);
  EXPECT_EQ(read.residue, loads::ResidueMethod::kRepeated);
}

TEST(TuningTable, KeysReachTheirOwnFields) {
  const loads::LoadsConfig c = parseTuningObject(
      json(R"({"slope": {"max_yaw_rate_radps": 0.2}, "mass": {"min_traction_force_N": 450},
               "driveline": {"max_clutch_slip": 0.1}, "preprocessing": {"filter_taps": 51},
               "forces": {"spin_smoothing_radps": 0.8},
               "rainflow": {"bins": 64, "fx_lower_N": -5000, "damage_exponent": 4, "residue": "half_cycles"}})"),
      "bike.json");
  EXPECT_EQ(c.slope.max_yaw_rate_radps, 0.2);
  EXPECT_EQ(c.mass.max_yaw_rate_radps, loads::MassEstimatorTuning{}.max_yaw_rate_radps);  // same name, other group
  EXPECT_EQ(c.mass.min_traction_force_N, 450.0);
  EXPECT_EQ(c.driveline.max_clutch_slip, 0.1);
  EXPECT_EQ(c.preprocessing.filter_taps, 51);
  EXPECT_EQ(c.forces.spin_smoothing_radps, 0.8);
  EXPECT_EQ(c.bins, 64u);
  EXPECT_EQ(c.fx_lower_N, -5000.0);
  EXPECT_EQ(c.damage_exponent, 4.0);
  EXPECT_EQ(c.residue, loads::ResidueMethod::kHalfCycles);
}

TEST(TuningTable, TheRoadEstimatorsKeysReachTheirOwnFields) {
  const loads::LoadsConfig c = parseTuningObject(
      json(R"({"curves": {"start_roll_deg": 6, "min_mean_angle_deg": 45},
               "hilliness": {"scoring_length_m": 500},
               "roughness": {"max_yaw_rate_radps": 0.2, "tukey_r": 0.1, "min_points_per_band": 2, "use_rear": false}})"),
      "bike.json");
  EXPECT_EQ(c.curves.start_roll_deg, 6.0);
  EXPECT_EQ(c.curves.end_roll_deg, road::CurveEstimatorTuning{}.end_roll_deg);
  EXPECT_EQ(c.curves.min_mean_angle_deg, 45.0);
  EXPECT_EQ(c.curves.scoring_length_m, 1000.0);  // eq. 3.7: l = 1 km
  EXPECT_EQ(c.hilliness.scoring_length_m, 500.0);
  EXPECT_EQ(c.roughness.max_yaw_rate_radps, 0.2);
  EXPECT_EQ(c.slope.max_yaw_rate_radps, loads::SlopeEstimatorTuning{}.max_yaw_rate_radps);  // same name, other group
  EXPECT_EQ(c.roughness.tukey_r, 0.1);
  EXPECT_EQ(c.roughness.min_points_per_band, 2u);
  EXPECT_FALSE(c.roughness.use_rear);
  EXPECT_TRUE(c.roughness.use_front);
  // The thesis' values as defaults: Tukey r = 0.05 and v ≥ 3 m/s (section 4.4.2), 1 s windows.
  const loads::LoadsConfig d = parseTuningObject({}, "bike.json");
  EXPECT_EQ(d.roughness.tukey_r, 0.05);
  EXPECT_EQ(d.roughness.min_speed_mps, 3.0);
  EXPECT_EQ(d.roughness.window_s, 1.0);
  EXPECT_EQ(d.curves.min_mean_angle_deg, 60.0);  // section 3.3
}

TEST(TuningTable, RoundTripOfEveryValue) {
  // Every key set to a value other than its default, written out and read back.
  QJsonObject in = tuningToJson(loads::LoadsConfig{});
  for (const TuningKey& k : tuningKeys()) {
    const QString group = QString::fromUtf8(k.group.data(), static_cast<qsizetype>(k.group.size()));
    const QString name = QString::fromUtf8(k.name.data(), static_cast<qsizetype>(k.name.size()));
    QJsonObject values = in.value(group).toObject();
    values.insert(name, otherValue(k, values.value(name)));
    in.insert(group, values);
  }
  const loads::LoadsConfig read = parseTuningObject(in, "bike.json");
  EXPECT_EQ(tuningToJson(read), in);
  const loads::LoadsConfig defaults;
  for (const TuningKey& k : tuningKeys()) EXPECT_NE(tuningValue(k, read), tuningValue(k, defaults)) << k.path();
  EXPECT_EQ(tuningToJson(parseTuningObject(tuningToJson(read), "again.json")), in);
}

TEST(TuningTable, UnknownKeyNamesFileKeyAndTheValidOnes) {
  const std::string m = refusal(json(R"({"slope": {"foo": 1}})"));
  EXPECT_THAT(m, StartsWith("bike.json: tuning.slope.foo: unknown key (valid: velocity_noise_variance_m2_per_s2, "));
  EXPECT_THAT(m, HasSubstr("max_yaw_rate_radps"));
  EXPECT_THAT(m, HasSubstr("reactivation_delay_s"));
  EXPECT_THAT(m, ::testing::Not(HasSubstr("min_traction_force_N")));  // a mass key
  EXPECT_THAT(refusal(json(R"({"slop": {}})")),
              StartsWith("bike.json: tuning.slop: unknown group (valid: slope, mass, driveline, preprocessing, forces, "
                         "rainflow, curves, hilliness, roughness)"));
  // The keys of the later chapters' estimators are not read by this version.
  EXPECT_THAT(refusal(json(R"({"tukey_taper": 0.05})")), StartsWith("bike.json: tuning.tukey_taper: unknown group"));
}

TEST(TuningTable, WrongTypeOrRangeNamesTheKey) {
  EXPECT_EQ(refusal(json(R"({"slope": 0.1})")), "bike.json: tuning.slope: expected an object");
  EXPECT_EQ(refusal(json(R"({"slope": {"max_yaw_rate_radps": "fast"}})")),
            "bike.json: tuning.slope.max_yaw_rate_radps: expected a number > 0");
  EXPECT_EQ(refusal(json(R"({"slope": {"max_yaw_rate_radps": 0}})")),
            "bike.json: tuning.slope.max_yaw_rate_radps: must be a number > 0");
  EXPECT_EQ(refusal(json(R"({"mass": {"min_traction_force_N": -1}})")),
            "bike.json: tuning.mass.min_traction_force_N: must be a number ≥ 0");
  EXPECT_EQ(refusal(json(R"({"preprocessing": {"filter_taps": 50}})")),
            "bike.json: tuning.preprocessing.filter_taps: must be 0 or an odd whole number");
  EXPECT_EQ(refusal(json(R"({"rainflow": {"bins": 2.5}})")), "bike.json: tuning.rainflow.bins: must be a whole number ≥ 2");
  EXPECT_EQ(refusal(json(R"({"rainflow": {"residue": "twice"}})")),
            "bike.json: tuning.rainflow.residue: must be one of \"ignore\", \"half_cycles\", \"repeated\"");
  EXPECT_EQ(refusal(json(R"({"rainflow": {"fyz_lower_N": 30000}})")),
            "bike.json: tuning.rainflow.fyz_upper_N: must be above fyz_lower_N");
  EXPECT_EQ(refusal(json(R"({"curves": {"end_roll_deg": 6}})")),
            "bike.json: tuning.curves.end_roll_deg: must be at most start_roll_deg");
  EXPECT_EQ(refusal(json(R"({"roughness": {"min_frequency_hz": 60}})")),
            "bike.json: tuning.roughness.max_frequency_hz: must be above min_frequency_hz");
  EXPECT_EQ(refusal(json(R"({"roughness": {"stack_min_speed_mps": 80}})")),
            "bike.json: tuning.roughness.stack_max_speed_mps: must be above stack_min_speed_mps");
  EXPECT_EQ(refusal(json(R"({"roughness": {"tukey_r": 1.5}})")),
            "bike.json: tuning.roughness.tukey_r: must be a number from 0 to 1");
  EXPECT_EQ(refusal(json(R"({"roughness": {"use_front": 1}})")),
            "bike.json: tuning.roughness.use_front: expected true or false");
}

std::string referenceWithTuning(const std::string& tuning) {
  std::ifstream in(kReferencePath);
  std::stringstream text;
  text << in.rdbuf();
  QJsonObject o = QJsonDocument::fromJson(QByteArray::fromStdString(text.str())).object();
  o.insert(QStringLiteral("tuning"), QJsonDocument::fromJson(QByteArray::fromStdString(tuning)).isNull()
                                         ? QJsonValue(QString::fromStdString(tuning))
                                         : QJsonValue(QJsonDocument::fromJson(QByteArray::fromStdString(tuning)).object()));
  return QJsonDocument(o).toJson().toStdString();
}

TEST(VehicleFileTuning, TheVehicleFileCarriesItsTuning) {
  const VehicleFile f = parseVehicleFile(referenceWithTuning(R"({"mass": {"running_mean_time_constant_s": 12}})"),
                                         "bike.json");
  EXPECT_EQ(f.vehicle.wheelbase_m, 1.5);  // Table 3.2
  EXPECT_EQ(f.tuning.mass.running_mean_time_constant_s, 12.0);
  try {
    parseVehicleFile(referenceWithTuning(R"({"mass": {"running_mean_time_constant": 12}})"), "bike.json");
    ADD_FAILURE() << "accepted";
  } catch (const ImportError& e) {
    EXPECT_THAT(e.what(), StartsWith("bike.json: tuning.mass.running_mean_time_constant: unknown key (valid: "));
  }
}

TEST(VehicleFileTuning, TheShippedReferenceHasTheThesisValues) {
  const VehicleFile f = loadVehicleFile(kReferencePath);
  EXPECT_EQ(f.tuning.slope.velocity_noise_variance_m2_per_s2, 0.01);  // R_s, section 2.3.1
  EXPECT_EQ(f.vehicle.initial_mass_kg, 100.0);                        // m_0, section 2.4.2
}

TEST(VehicleFileTuning, ATuningFileOfItsOwnBesideTheVehicleFile) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  auto write = [&dir](const QString& name, const std::string& text) {
    QFile f(dir.filePath(name));
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(QByteArray::fromStdString(text));
  };
  write(QStringLiteral("bike.json"), referenceWithTuning("bike_tuning.json"));
  write(QStringLiteral("bike_tuning.json"), R"({"rainflow": {"bins": 50}})");
  const std::string bike = QFile::encodeName(dir.filePath(QStringLiteral("bike.json"))).toStdString();
  EXPECT_EQ(loadVehicleFile(bike).tuning.bins, 50u);

  write(QStringLiteral("bike_tuning.json"), R"({"rainflow": {"bin": 50}})");
  try {
    loadVehicleFile(bike);
    ADD_FAILURE() << "accepted";
  } catch (const ImportError& e) {
    EXPECT_THAT(e.what(), HasSubstr("bike_tuning.json: tuning.rainflow.bin: unknown key (valid: bins, "));
  }
  QFile::remove(dir.filePath(QStringLiteral("bike_tuning.json")));
  EXPECT_THROW(loadVehicleFile(bike), ImportError);
}

// docs/tuning.md is generated from the table; set RIDESCOPE_WRITE_TUNING_DOC=1 to rewrite
// it after adding a key.
TEST(TuningTable, TheReferenceDocumentIsTheTable) {
  const std::string expected = tuningReferenceMarkdown();
  if (std::getenv("RIDESCOPE_WRITE_TUNING_DOC")) std::ofstream(kTuningDoc) << expected;
  std::ifstream in(kTuningDoc);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), expected) << "docs/tuning.md differs from the table in importers/tuning_file.cpp; rerun "
                                     "this test with RIDESCOPE_WRITE_TUNING_DOC=1 to regenerate it";
  for (const TuningKey& k : tuningKeys()) EXPECT_THAT(text.str(), HasSubstr("`" + std::string(k.name) + "`"));
}

}  // namespace
}  // namespace ridescope
