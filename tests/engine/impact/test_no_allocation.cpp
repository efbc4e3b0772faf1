// classifier.h promises that predict() allocates nothing (an ECU could run it): this binary
// counts every operator new (allocation_counter.cpp), trains every classifier and
// counts the allocations of many predictions.

#include "ridescope/engine/impact/classifier.h"

#include "allocation_counter.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <new>

using ridescope::test::g_allocations;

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
