#pragma once
// Reads numbers out of the reference JSON files by key, enough for the flat numeric
// fields and arrays of tests/../reference/*.json (no general JSON parser needed).

#include <cstdlib>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "ridescope/engine/road/road_class.h"

namespace ridescope::road {
// Test names and messages show the class letter.
inline void PrintTo(RoadClass c, std::ostream* os) { *os << letter(c); }
}  // namespace ridescope::road

namespace ridescope::road::test {

inline std::string readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The first `count` numbers after "key": in `text` (nested arrays flattened), searching
// from the first occurrence of `after` if given.
inline std::vector<double> jsonNumbers(const std::string& text, const std::string& key,
                                       std::size_t count, const std::string& after = {}) {
  std::size_t from = after.empty() ? 0 : text.find('"' + after + '"');
  if (from == std::string::npos) throw std::runtime_error("no section " + after);
  std::size_t pos = text.find('"' + key + '"', from);
  if (pos == std::string::npos) throw std::runtime_error("no key " + key);
  pos = text.find(':', pos) + 1;
  std::vector<double> out;
  while (out.size() < count && pos < text.size()) {
    const char ch = text[pos];
    if (ch == '-' || ch == '+' || ch == '.' || (ch >= '0' && ch <= '9')) {
      char* end = nullptr;
      out.push_back(std::strtod(text.c_str() + pos, &end));
      pos = static_cast<std::size_t>(end - text.c_str());
    } else if (ch == '[' || ch == ']' || ch == ',' || ch == ' ' || ch == '\n' || ch == '\r' ||
               ch == '\t') {
      ++pos;
    } else {
      break;
    }
  }
  if (out.size() != count) throw std::runtime_error("too few numbers for " + key);
  return out;
}

inline double jsonNumber(const std::string& text, const std::string& key,
                         const std::string& after = {}) {
  return jsonNumbers(text, key, 1, after).front();
}

inline std::string sharedPath(const std::string& relative) {
  std::string path(RIDESCOPE_SHARED_DIR);
  path += '/';
  path += relative;
  return path;
}

}  // namespace ridescope::road::test
