#pragma once
// Feature tables: impact observations as CSV, one a row, with a header naming the columns
// x1 and x2 (the standardised features of eq. 4.8) and, for training, label (service, mild
// or severe; cli.md). Columns may come in any order; other columns are ignored.
//
//   x1,x2,label
//   -0.41,-0.22,service
//   4.80,5.10,mild
//
// What `ridescope train` and `cv` read besides labels files, and what `predict` classifies
// (its label column, if any, is not needed). A bad file is refused whole with FILE:LINE:
//   "features.csv:7: column 'label': unknown label 'medium' (service, mild or severe)".

#include "importers/import_error.h"
#include "ridescope/engine/impact/classifier.h"

#include <QByteArray>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace ridescope {

enum class FeatureLabels {
  kRequired,  // a label column must be there (training)
  kOptional,  // read when there (prediction)
};

struct FeatureTable {
  std::vector<impact::Features> x;
  std::vector<impact::ImpactClass> labels;  // one per row when has_labels, else empty
  std::vector<std::size_t> lines;           // the file line of each row (1-based)
  bool has_labels = false;

  std::size_t size() const { return x.size(); }
  // The rows as a training set; throws std::invalid_argument without a label column.
  impact::TrainingSet trainingSet() const;
};

// Reads a table held in memory; `source_name` names it in messages. Blank lines are
// skipped; a header row is required, data rows are not. Throws ImportError.
FeatureTable parseFeatureTable(std::string_view text, const std::string& source_name, FeatureLabels labels);
// Throws ImportError for an unreadable or a bad file.
FeatureTable loadFeatureTable(const std::string& path, FeatureLabels labels);

// A training set as such a table (header x1,x2,label; numbers in their shortest exact
// form), and written atomically (throws WriteError naming the path).
QByteArray featureTableCsv(const impact::TrainingSet& set);
void saveFeatureTable(const std::string& path, const impact::TrainingSet& set);

// True when the file's first character other than white space (and a byte order mark) is
// '{': a JSON document (such as a labels file) rather than a feature table.
bool looksLikeJson(std::string_view text);

}  // namespace ridescope
