#pragma once
// The no-allocation tests' counter: allocation_counter.cpp replaces the global operator new
// of its binary with one that counts (not under ASan, which brings its own operator new).

#include <atomic>

#if defined(__SANITIZE_ADDRESS__)
#define RIDESCOPE_COUNT_ALLOCATIONS 0
#else
#define RIDESCOPE_COUNT_ALLOCATIONS 1
#endif

namespace ridescope::test {
extern std::atomic<long> g_allocations;
}
