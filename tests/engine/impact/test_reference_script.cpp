// The reference files of tests/data/impact are what make_reference.py writes: the script is
// run again with Debian's python3-sklearn (scripts/debian-packages.txt) into a temporary
// folder and every file compared byte for byte. Skipped where python3 or scikit-learn is
// missing.

#include "reference_data.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(ImpactReferenceScript, CommittedFilesAreWhatTheScriptWrites) {
  const std::string python = RIDESCOPE_PYTHON3;
  if (python.empty()) GTEST_SKIP() << "no python3";
  if (std::system((python + " -c 'import sklearn, numpy' >/dev/null 2>&1").c_str()) != 0) {
    GTEST_SKIP() << python << " has no scikit-learn (Debian: python3-sklearn)";
  }
  std::string folder = (fs::temp_directory_path() / "ridescope-impact-reference-XXXXXX").string();
  ASSERT_NE(mkdtemp(folder.data()), nullptr);
  const std::string script = ridescope::impact::test::referencePath("make_reference.py");
  const std::string command = python + " '" + script + "' --out '" + folder + "' >/dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  for (const char* name : {"train.csv", "test.csv", "sklearn_lda.csv", "sklearn_qda.csv", "sklearn_nb.csv",
                           "sklearn_knn.csv", "sklearn_logreg.csv"}) {
    const std::string made = slurp(fs::path(folder) / name);
    EXPECT_FALSE(made.empty()) << name;
    EXPECT_TRUE(made == slurp(ridescope::impact::test::referencePath(name))) << name << " differs from the script's output";
  }
  fs::remove_all(folder);
}

}  // namespace
