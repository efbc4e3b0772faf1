#include "importers/feature_table.h"

#include "importers/atomic_file.h"

#include <QFile>
#include <QFileInfo>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace ridescope {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::string_view unquote(std::string_view s) {
  s = trim(s);
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = trim(s.substr(1, s.size() - 2));
  return s;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = std::min(line.find(',', start), line.size());
    out.push_back(unquote(line.substr(start, end - start)));
    if (end == line.size()) return out;
    start = end + 1;
  }
}

std::string labelList() {
  std::string out;
  for (std::size_t c = 0; c < impact::kImpactClassLabels.size(); ++c) {
    out += (c == 0 ? "" : c + 1 == impact::kImpactClassLabels.size() ? " or " : ", ") + std::string(impact::kImpactClassLabels[c]);
  }
  return out;
}

double number(std::string_view cell, const std::string& source, std::size_t line, const char* column) {
  const char* first = cell.data();
  const char* last = first + cell.size();
  if (first != last && *first == '+') ++first;
  double v = 0.0;
  const auto [end, error] = std::from_chars(first, last, v);
  if (cell.empty()) throw ImportError(source, line, std::string("column '") + column + "': empty");
  if (error != std::errc() || end != last || !std::isfinite(v)) {
    throw ImportError(source, line, std::string("column '") + column + "': '" + std::string(cell) + "' is not a finite number");
  }
  return v;
}

}  // namespace

impact::TrainingSet FeatureTable::trainingSet() const {
  if (!has_labels) throw std::invalid_argument("the feature table has no label column");
  return impact::TrainingSet{x, labels};
}

FeatureTable parseFeatureTable(std::string_view text, const std::string& source, FeatureLabels need) {
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  if (text.find('\0') != std::string_view::npos) throw ImportError(source, "binary data, not a CSV text file");
  FeatureTable table;
  std::optional<std::array<std::size_t, 3>> column;  // x1, x2, label (npos: none)
  std::size_t fields = 0;
  std::size_t line = 0;
  while (!text.empty()) {
    const std::size_t end = std::min(text.find('\n'), text.size());
    const std::string_view raw = text.substr(0, end);
    text.remove_prefix(std::min(end + 1, text.size()));
    ++line;
    if (trim(raw).empty()) continue;
    const std::vector<std::string_view> cells = split(raw);
    if (!column) {
      std::array<std::size_t, 3> at{std::string_view::npos, std::string_view::npos, std::string_view::npos};
      const std::array<std::string_view, 3> names{"x1", "x2", "label"};
      for (std::size_t i = 0; i < cells.size(); ++i) {
        for (std::size_t k = 0; k < names.size(); ++k) {
          if (cells[i] != names[k]) continue;
          if (at[k] != std::string_view::npos) throw ImportError(source, line, "column '" + std::string(names[k]) + "' twice");
          at[k] = i;
        }
      }
      std::string columns;
      for (std::string_view c : cells) columns += (columns.empty() ? "" : ", ") + std::string(c);
      for (std::size_t k = 0; k < (need == FeatureLabels::kRequired ? 3u : 2u); ++k) {
        if (at[k] == std::string_view::npos) {
          throw ImportError(source, line, "no column '" + std::string(names[k]) + "' (the header needs x1,x2" +
                                              (need == FeatureLabels::kRequired ? ",label" : "") + "; it has " + columns + ")");
        }
      }
      column = at;
      fields = cells.size();
      table.has_labels = at[2] != std::string_view::npos;
      continue;
    }
    if (cells.size() != fields) {
      throw ImportError(source, line, std::to_string(cells.size()) + " fields where the header has " + std::to_string(fields));
    }
    table.x.push_back({number(cells[(*column)[0]], source, line, "x1"), number(cells[(*column)[1]], source, line, "x2")});
    if (table.has_labels) {
      const std::string_view cell = cells[(*column)[2]];
      const auto c = impact::parseImpactClass(cell);
      if (!c) throw ImportError(source, line, "column 'label': unknown label '" + std::string(cell) + "' (" + labelList() + ")");
      table.labels.push_back(*c);
    }
    table.lines.push_back(line);
  }
  if (!column) throw ImportError(source, 1, "empty file: a header row x1,x2,label is needed");
  return table;
}

FeatureTable loadFeatureTable(const std::string& path, FeatureLabels labels) {
  const QString name = QFile::decodeName(QByteArray::fromStdString(path));
  if (QFileInfo(name).isDir()) throw ImportError(path, "cannot open: it is a folder");
  QFile file(name);
  if (!file.open(QIODevice::ReadOnly)) throw ImportError(path, "cannot open: " + file.errorString().toStdString());
  const QByteArray bytes = file.readAll();
  if (file.error() != QFileDevice::NoError) throw ImportError(path, "cannot read: " + file.errorString().toStdString());
  return parseFeatureTable(std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())), path, labels);
}

QByteArray featureTableCsv(const impact::TrainingSet& set) {
  if (set.x.size() != set.y.size()) throw std::invalid_argument("training set: features and labels differ in number");
  std::string out = "x1,x2,label\n";
  char buffer[64];
  for (std::size_t i = 0; i < set.size(); ++i) {
    for (double v : set.x[i]) {
      if (!std::isfinite(v)) throw std::invalid_argument("training set: observation " + std::to_string(i + 1) + " is not finite");
      const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
      out.append(buffer, r.ptr);
      out += ',';
    }
    out += impact::label(set.y[i]);
    out += '\n';
  }
  return QByteArray::fromStdString(out);
}

void saveFeatureTable(const std::string& path, const impact::TrainingSet& set) {
  writeFileAtomically(QFile::decodeName(QByteArray::fromStdString(path)), featureTableCsv(set));
}

bool looksLikeJson(std::string_view text) {
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  return first != std::string_view::npos && text[first] == '{';
}

}  // namespace ridescope
