#pragma once
// Impact model files: what `ridescope train` writes and the impact detector reads (section
// 4.5): the feature settings (ImpactTuning), the standardisation of eq. 4.8 and the trained
// classifier of Table 4.4 as its named parameter arrays, with an optional summary of how it
// was trained. One JSON object:
//
//   {"format": "ridescope-impact-model", "version": 1,
//    "tuning": {"window_s": 1, "hop_s": 0.1, "merge_gap_s": 0.2},
//    "standardisation": {"features": ["alpha_pp_radps2", "sdot_pp_mps"],
//                        "mean": [µ_α, µ_ṡ], "stddev": [σ_α, σ_ṡ]},
//    "classifier": {"kind": "tree", "parameters": {"feature": [1, 0, 0, -1, …], …}},
//    "training": {"class_counts": {"service": 2459, "mild": 46, "severe": 6},
//                 "cv_folds": 5, "cv_accuracy": 0.996,
//                 "created": "2024-05-01T10:00:00Z", "source": "labels.json"}}
//
// "kind" is the classifier's command-line name (classifier.h, cli.md); "parameters" holds
// the arrays of ClassifierParameters under their names (each method's source lists them).
// "training" may be absent, and so may each of its keys. A model trained from a feature
// table (x1, x2 already standardised) has the identity standardisation: mean 0, stddev 1.
//
// A bad file is refused whole, naming the file and the key:
//   "model.json: key 'standardisation.stddev[1]': must be a positive number",
//   "model.json: key 'classifier.parameters': tree parameters: 'threshold' is missing".
// Writes are atomic (atomic_file.h).

#include "importers/import_error.h"
#include "ridescope/engine/impact/impact_detector.h"

#include <QByteArray>

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace ridescope {

inline constexpr std::string_view kImpactModelFormat = "ridescope-impact-model";
inline constexpr int kImpactModelVersion = 1;

// How a model was trained (all of it optional in the file).
struct ImpactTrainingSummary {
  std::optional<std::array<std::size_t, impact::kImpactClassCount>> class_counts;
  std::optional<int> cv_folds;
  std::optional<double> cv_accuracy;  // 0 … 1
  std::string created;                // ISO 8601 in UTC, "2024-05-01T10:00:00Z"; empty when unknown
  std::string source;                 // what it was trained from (a file name); empty when unknown
  bool operator==(const ImpactTrainingSummary&) const = default;
};

struct ImpactModelFile {
  impact::ImpactModel model;
  std::optional<ImpactTrainingSummary> training;
};

// The file's bytes (indented JSON). Throws std::invalid_argument when the model has no
// classifier.
QByteArray impactModelJson(const impact::ImpactModel& model, const std::optional<ImpactTrainingSummary>& training = {});

// Reads a model file held in memory; `source_name` names it in messages. Throws
// ImportError ("FILE:LINE: not JSON: …" for malformed JSON, "FILE: key 'K': …" otherwise).
ImpactModelFile parseImpactModelJson(std::string_view json_text, const std::string& source_name);

// Throws ImportError for an unreadable or a bad file.
ImpactModelFile loadImpactModelFile(const std::string& path);
// Only the model, for the detector.
impact::ImpactModel loadImpactModel(const std::string& path);

// Writes atomically (temp file + rename); throws WriteError naming the path.
void saveImpactModelFile(const std::string& path, const impact::ImpactModel& model,
                         const std::optional<ImpactTrainingSummary>& training = {});

// Now, as a summary's `created` ("2024-05-01T10:00:00Z").
std::string currentModelTimestamp();

}  // namespace ridescope
