#pragma once
// Numbers out of the published rainflow cases in reference/rainflow/ (reference/README.md):
// the arrays of a JSON key, flattened, and the one-column series CSV files.

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace ridescope::loads::test {

inline std::string referencePath(const std::string& name) {
  return std::string(RIDESCOPE_SHARED_DIR) + "/reference/rainflow/" + name;
}

inline std::string readText(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The numbers of the value of "key" (a number or a nested array, flattened), looking from
// the first occurrence of "after" (a key or a quoted value such as a case name) on.
inline std::vector<double> jsonArray(const std::string& text, const std::string& key, const std::string& after = {}) {
  std::size_t pos = after.empty() ? 0 : text.find('"' + after + '"');
  if (pos == std::string::npos) throw std::runtime_error("no " + after);
  pos = text.find('"' + key + '"', pos);
  if (pos == std::string::npos) throw std::runtime_error("no key " + key);
  pos = text.find(':', pos) + 1;
  std::vector<double> out;
  int depth = 0;
  while (pos < text.size()) {
    const char ch = text[pos];
    if (ch == '[') {
      ++depth;
      ++pos;
    } else if (ch == ']') {
      --depth;
      ++pos;
      if (depth <= 0) break;
    } else if (ch == '-' || ch == '+' || ch == '.' || (ch >= '0' && ch <= '9')) {
      char* end = nullptr;
      out.push_back(std::strtod(text.c_str() + pos, &end));
      pos = static_cast<std::size_t>(end - text.c_str());
      if (depth == 0) break;
    } else if (ch == ',' || ch == ' ' || ch == '\n' || ch == '\r' || ch == '\t') {
      if (depth == 0 && ch == ',') break;
      ++pos;
    } else {
      throw std::runtime_error("not a number array: " + key);
    }
  }
  return out;
}

// The `column`-th comma-separated field of every line after `header_lines`.
inline std::vector<double> csvColumn(const std::string& path, std::size_t column, std::size_t header_lines) {
  std::istringstream in(readText(path));
  std::vector<double> out;
  std::string line;
  for (std::size_t n = 0; std::getline(in, line); ++n) {
    if (n < header_lines || line.empty()) continue;
    std::size_t start = 0;
    for (std::size_t c = 0; c < column; ++c) start = line.find(',', start) + 1;
    out.push_back(std::strtod(line.c_str() + start, nullptr));
  }
  return out;
}

}  // namespace ridescope::loads::test
