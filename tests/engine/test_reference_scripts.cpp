// The reference files of tests/data/impact and tests/data/fleet are what the make_reference.py
// beside them writes: each script is run again with Debian's python3-numpy and
// python3-sklearn (scripts/debian-packages.txt) into a temporary folder and every file
// compared line by line and field by field: text the same, numbers the same to 1e-9 of
// their size or 1e-15 (numpy's BLAS picks its kernels by processor, and a posterior of
// 1e-16 computed with AVX-512 can differ from AVX2's in its 12th printed digit). Skipped
// where python3 or scikit-learn is missing.

#include "../support/file_bytes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) { return ridescope::test::fileBytes(p.string()); }

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, separator);) out.push_back(part);
  return out;
}

// The field of a committed file and the one the script made now: the same text, or numbers
// equal to within the processors' rounding (see the top of this file).
bool sameField(const std::string& made, const std::string& committed) {
  if (made == committed) return true;
  char* end_made = nullptr;
  char* end_committed = nullptr;
  const double a = std::strtod(made.c_str(), &end_made);
  const double b = std::strtod(committed.c_str(), &end_committed);
  if (made.empty() || committed.empty() || *end_made != '\0' || *end_committed != '\0') return false;
  return std::abs(a - b) <= std::max(1e-15, 1e-9 * std::abs(b));
}

void expectSameTable(const std::string& made, const std::string& committed, const std::string& what) {
  const std::vector<std::string> made_lines = split(made, '\n');
  const std::vector<std::string> committed_lines = split(committed, '\n');
  ASSERT_EQ(made_lines.size(), committed_lines.size()) << what << ": lines";
  for (std::size_t l = 0; l < made_lines.size(); ++l) {
    const std::vector<std::string> a = split(made_lines[l], ',');
    const std::vector<std::string> b = split(committed_lines[l], ',');
    ASSERT_EQ(a.size(), b.size()) << what << ":" << l + 1 << ": fields";
    for (std::size_t f = 0; f < a.size(); ++f) {
      ASSERT_TRUE(sameField(a[f], b[f])) << what << ":" << l + 1 << ": " << a[f] << " made, " << b[f] << " committed";
    }
  }
}

void expectTheScriptWritesTheCommittedFiles(const std::string& data_folder, std::initializer_list<const char*> files) {
  const std::string python = RIDESCOPE_PYTHON3;
  if (python.empty()) GTEST_SKIP() << "no python3";
  if (std::system((python + " -c 'import sklearn, numpy' >/dev/null 2>&1").c_str()) != 0) {
    GTEST_SKIP() << python << " has no scikit-learn (Debian: python3-sklearn)";
  }
  const fs::path committed = fs::path(RIDESCOPE_TEST_DATA_DIR) / data_folder;
  std::string folder = (fs::temp_directory_path() / "ridescope-reference-XXXXXX").string();
  ASSERT_NE(mkdtemp(folder.data()), nullptr);
  const std::string script = (committed / "make_reference.py").string();
  const std::string command = python + " '" + script + "' --out '" + folder + "' >/dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  for (const char* name : files) {
    const std::string made = slurp(fs::path(folder) / name);
    EXPECT_FALSE(made.empty()) << name;
    expectSameTable(made, slurp(committed / name), data_folder + "/" + name);
  }
  fs::remove_all(folder);
}

TEST(ImpactReferenceScript, CommittedFilesAreWhatTheScriptWrites) {
  expectTheScriptWritesTheCommittedFiles("impact", {"train.csv", "test.csv", "sklearn_lda.csv", "sklearn_qda.csv",
                                                    "sklearn_nb.csv", "sklearn_knn.csv", "sklearn_logreg.csv"});
}

TEST(FleetReferenceScript, CommittedFilesAreWhatTheScriptWrites) {
  expectTheScriptWritesTheCommittedFiles("fleet", {"values.csv", "numpy_quantiles.csv", "bins.csv", "numpy_binwise.csv",
                                                   "blobs.csv", "sklearn_kmeans.csv", "sklearn_labels.csv"});
}

}  // namespace
