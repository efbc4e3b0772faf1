#pragma once
// The two label sets the autosave child alternates between (labels_autosave_child.cpp) and
// the test that kills it checks against: large enough (≈ 2 MB written) that a kill often
// lands in the middle of a write.

#include "importers/labels_file.h"

#include <string>

namespace ridescope {

inline LabelSet labelsAutosaveSet(int which) {
  LabelSet set;
  for (int ride = 0; ride < 4; ++ride) {
    const std::string sha = std::string(63, "0123"[ride]) + (which == 0 ? "a" : "b");
    for (int k = 0; k < 5000; ++k) {
      const auto label = static_cast<impact::ImpactClass>((k + which) % impact::kImpactClassCount);
      set.put("/rides/ride" + std::to_string(ride) + ".csv", sha,
              {0.1 * k + 0.01 * which, label, which == 0 ? "first" : "second", "2024-05-01T10:00:00Z"});
    }
  }
  return set;
}

}  // namespace ridescope
