// classifier.h promises that predict() allocates nothing (an ECU could run it): this binary
// replaces the global operator new with one that counts, trains every classifier and
// counts the allocations of many predictions.

#include "ridescope/engine/impact/classifier.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <new>

#if defined(__SANITIZE_ADDRESS__)
#define RIDESCOPE_COUNT_ALLOCATIONS 0  // ASan brings its own operator new
#else
#define RIDESCOPE_COUNT_ALLOCATIONS 1
#endif

namespace {
std::atomic<long> g_allocations{0};
}

#if RIDESCOPE_COUNT_ALLOCATIONS
void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace {

using namespace ridescope::impact;

TEST(ClassifierPredict, AllocatesNothing) {
  if (!RIDESCOPE_COUNT_ALLOCATIONS) GTEST_SKIP() << "allocations are not counted under AddressSanitizer";
  {
    const long before = g_allocations.load();
    auto probe = std::make_unique<int>(1);
    ASSERT_EQ(g_allocations.load() - before, 1) << "operator new is not counted";
  }
  TrainingSet set;
  for (int i = 0; i < 300; ++i) {
    const double t = 0.05 * i;
    const auto c = static_cast<ImpactClass>(i < 200 ? 0 : i < 280 ? 1 : 2);
    const double r = c == ImpactClass::Service ? 1.0 : c == ImpactClass::Mild ? 4.0 : 9.0;
    set.x.push_back({r * (0.6 + 0.4 * std::cos(7.0 * t)), r * (0.6 + 0.4 * std::sin(5.0 * t))});
    set.y.push_back(c);
  }
  for (ClassifierKind kind : kAllClassifierKinds) {
    ClassifierOptions options;
    if (kind == ClassifierKind::NearestNeighbour) options.knn_k = 5;
    auto c = makeClassifier(kind, options);
    c->fit(set);
    const auto restored = restoreClassifier(c->parameters());
    const long before = g_allocations.load();
    double sink = 0.0;
    for (double x1 = -2.0; x1 < 12.0; x1 += 0.5) {
      for (double x2 = -2.0; x2 < 12.0; x2 += 0.5) {
        sink += c->predict(Features{x1, x2}).confidence();
        sink += restored->predict(Features{x1, x2}).confidence();
      }
    }
    EXPECT_EQ(g_allocations.load() - before, 0) << name(kind);
    EXPECT_TRUE(std::isfinite(sink));
  }
}

}  // namespace
