#pragma once
// The storage of a channel's samples. Long channels (hours at 100 Hz) are allocated on
// 2 MiB boundaries and offered to the kernel for transparent huge pages, so that filling a
// fresh column costs one page fault per 2 MiB instead of one per 4 KiB — on a 1 h,
// 20-channel log that is most of the time an import would otherwise spend.

#include <cstddef>
#include <cstdlib>
#include <new>
#include <span>
#include <vector>

namespace ridescope {

namespace detail {
void* allocateSamples(std::size_t bytes);
void releaseSamples(void* p) noexcept;
}  // namespace detail

template <typename T>
struct SampleAllocator {
  using value_type = T;
  SampleAllocator() noexcept = default;
  template <typename U>
  SampleAllocator(const SampleAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) { return static_cast<T*>(detail::allocateSamples(n * sizeof(T))); }
  void deallocate(T* p, std::size_t) noexcept { detail::releaseSamples(p); }
  template <typename U>
  bool operator==(const SampleAllocator<U>&) const noexcept { return true; }
};

using SampleVector = std::vector<double, SampleAllocator<double>>;

inline SampleVector toSamples(std::span<const double> values) { return SampleVector(values.begin(), values.end()); }

}  // namespace ridescope
