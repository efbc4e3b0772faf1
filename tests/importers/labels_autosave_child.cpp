// Saves the labels file named on the command line over and over, alternating between the
// two sets of labels_autosave_sets.h, and prints a line before and after each save, until it is
// killed. The labels file test kills it at arbitrary moments.

#include "importers/labels_file.h"
#include "labels_autosave_sets.h"

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: labels_autosave_child LABELS.json\n");
    return 2;
  }
  const ridescope::LabelSet sets[2] = {ridescope::labelsAutosaveSet(0), ridescope::labelsAutosaveSet(1)};
  for (unsigned long i = 1;; ++i) {
    std::printf("saving %lu\n", i);
    std::fflush(stdout);
    ridescope::saveLabelsFile(argv[1], sets[i % 2]);
    std::printf("saved %lu\n", i);
    std::fflush(stdout);
  }
}
