#pragma once
// The estimators' tuning (vehicle.md, "Estimator tuning"): the `tuning` object of a vehicle
// file, mapped onto loads::LoadsConfig (the loads chain's estimators and, in its curves,
// hilliness and roughness, the road estimators of chapter 3). One table, tuningKeys(), names every value, its
// group, unit, admissible range and meaning; the reader, its error messages and the
// reference docs/tuning.md (tuningReferenceMarkdown()) all come from that table, so they
// cannot disagree. A value the file leaves out keeps the struct's default, which is the
// thesis' value where the thesis prints one.
//
//   "tuning": {"slope": {"velocity_noise_variance_m2_per_s2": 0.01},
//              "mass": {"min_traction_force_N": 300},
//              "rainflow": {"bins": 100, "residue": "repeated"}}
//
// Unlike the vehicle keys, an unknown key inside `tuning` is refused (a misspelt threshold
// would otherwise silently keep its default), naming the file, the key and the valid ones:
//   "bike.json: tuning.slope.foo: unknown key (valid: velocity_noise_variance_m2_per_s2, …)".
// A wrong type or a value out of range names the key the same way:
//   "bike.json: tuning.mass.min_traction_force_N: must be a number ≥ 0".
//
// `tuning` may also be a string: the path of a JSON file of its own holding the tuning
// object (relative to the vehicle file's folder); messages then name that file.
//
// Adding a tuning value: add the field to its struct with its default, and one row to the
// table in tuning_file.cpp; then regenerate docs/tuning.md (the test TuningTable.* says how).

#include "importers/import_error.h"
#include "ridescope/engine/loads/loads_chain.h"

#include <QJsonObject>

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <variant>

namespace ridescope {

// What values a key admits.
enum class TuningRule {
  kAny,          // any finite number
  kPositive,     // > 0
  kNonNegative,  // ≥ 0
  kFraction,     // 0 … 1
  kOddOrZero,    // an integer: 0 or odd ≥ 1
  kBins,         // an integer ≥ 2
  kResidue,      // "ignore", "half_cycles" or "repeated"
  kBoolean,      // true or false
  kThreeOrFive,  // points of a central difference: 3 or 5
  kTwoThreeOrFive,  // points of a difference: 2, 3 or 5
};

// The field of LoadsConfig a key reads into.
using TuningField = std::variant<double& (*)(loads::LoadsConfig&), int& (*)(loads::LoadsConfig&),
                                 std::size_t& (*)(loads::LoadsConfig&), bool& (*)(loads::LoadsConfig&),
                                 loads::ResidueMethod& (*)(loads::LoadsConfig&)>;

struct TuningKey {
  std::string_view group;  // "slope", "mass", "driveline", "preprocessing", "forces", "rainflow", "curves", …
  std::string_view name;   // the JSON key inside the group (unit in the name, as vehicle.md)
  std::string_view unit;   // "-" when dimensionless
  TuningRule rule;
  std::string_view doc;    // what it means, with the thesis' equation or section
  TuningField field;

  std::string path() const;  // "slope.max_yaw_rate_radps"
};

// Every tuning value, grouped, in the order of docs/tuning.md.
std::span<const TuningKey> tuningKeys();

// The groups in table order.
std::span<const std::string_view> tuningGroups();

// The value of `key` in `config` as JSON (a number, a boolean, or the residue method's name).
QJsonValue tuningValue(const TuningKey& key, const loads::LoadsConfig& config);

// Reads a `tuning` object onto the defaults. `source` names the file in messages. Throws
// ImportError("SOURCE: tuning.GROUP.KEY: …").
loads::LoadsConfig parseTuningObject(const QJsonObject& tuning, const std::string& source);

// Every value of `config`, grouped as the file has them (what the analysis used).
QJsonObject tuningToJson(const loads::LoadsConfig& config);

// The reference of every key: docs/tuning.md.
std::string tuningReferenceMarkdown();

}  // namespace ridescope
