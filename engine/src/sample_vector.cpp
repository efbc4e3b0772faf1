#include "ridescope/engine/sample_vector.h"

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace ridescope::detail {
namespace {
constexpr std::size_t kHugePage = std::size_t{2} << 20;
// Below this a column is not worth a huge page of its own.
constexpr std::size_t kLargeColumn = std::size_t{1} << 20;
}  // namespace

void* allocateSamples(std::size_t bytes) {
  void* p = nullptr;
  if (bytes >= kLargeColumn) {
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    p = std::aligned_alloc(kHugePage, rounded);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (p) madvise(p, rounded, MADV_HUGEPAGE);  // advice only: no huge pages, no harm
#endif
  } else {
    p = std::malloc(bytes ? bytes : 1);
  }
  if (!p) throw std::bad_alloc();
  return p;
}

void releaseSamples(void* p) noexcept { std::free(p); }

}  // namespace ridescope::detail
