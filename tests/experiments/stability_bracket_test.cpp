// The stability experiment's dt_max search (experiments/stability/bracket.hpp)
// on synthetic thresholds: the bracket must contain the true threshold, its
// reported precision must be its width and at most the requested one, and the
// reason kept must be the failing trial's, wherever the threshold lies
// relative to the scan points.
#include <gtest/gtest.h>

#include <cmath>

#include "experiments/stability/bracket.hpp"

namespace wavetank::stability {
namespace {

Bracket with_threshold(double threshold, double rel, int* calls = nullptr) {
  auto trial = [&](double dt) {
    if (calls) ++*calls;
    return dt <= threshold ? Trial{} : Trial{Stop::energy_growth, "grew"};
  };
  return find_bracket(trial, 1e-3, 20.0, 2.0, rel);
}

TEST(StabilityBracket, ContainsTheThresholdToTheReportedWidth) {
  for (double threshold : {0.0011, 0.0295, 0.5372, 0.512, 1.0, 3.3, 4.6881, 19.99}) {
    for (double rel : {1e-2, 1e-4}) {
      int calls = 0;
      const Bracket b = with_threshold(threshold, rel, &calls);
      EXPECT_LE(b.lo, threshold) << threshold;
      EXPECT_GT(b.hi, threshold) << threshold;
      EXPECT_DOUBLE_EQ(b.rel_width(), b.hi / b.lo - 1);
      EXPECT_LE(b.rel_width(), rel) << threshold;
      EXPECT_GT(b.rel_width(), 0);
      EXPECT_EQ(b.at_hi, Stop::energy_growth);
      EXPECT_EQ(b.message, "grew");
      EXPECT_EQ(b.trials, calls);
    }
  }
}

TEST(StabilityBracket, ThresholdOnAScanPointOrJustBelowIt) {
  // 1e-3 * 2^9 = 0.512 is a scan point: stable there, the bracket starts at it
  const Bracket on = with_threshold(0.512, 1e-3);
  EXPECT_DOUBLE_EQ(on.lo, 0.512);
  const Bracket below = with_threshold(0.512 * (1 - 1e-9), 1e-3);
  EXPECT_LT(below.lo, 0.512 * (1 - 1e-9));
  EXPECT_GE(below.hi, 0.512 * (1 - 1e-9));
}

TEST(StabilityBracket, OpenEnds) {
  const Bracket none = with_threshold(1e-4, 1e-2);  // fails at the smallest step
  EXPECT_EQ(none.lo, 0);
  EXPECT_DOUBLE_EQ(none.hi, 1e-3);
  EXPECT_TRUE(std::isinf(none.rel_width()));
  const Bracket all = with_threshold(100.0, 1e-2);  // never fails: the limit, not a threshold
  EXPECT_DOUBLE_EQ(all.lo, 20.0);
  EXPECT_TRUE(std::isinf(all.hi));
  EXPECT_EQ(all.at_hi, Stop::search_limit);
  EXPECT_TRUE(std::isinf(all.rel_width()));
}

TEST(StabilityBracket, KeepsTheReasonOfTheSmallestFailure) {
  // solver failure far above, growth just above the threshold: the reason
  // reported is the one at the bracket's upper end
  auto trial = [](double dt) {
    if (dt <= 0.3) return Trial{};
    if (dt < 1.0) return Trial{Stop::non_finite, "nan"};
    return Trial{Stop::solver_failure, "newton"};
  };
  const Bracket b = find_bracket(trial, 1e-3, 20.0, 2.0, 1e-3);
  EXPECT_LE(b.lo, 0.3);
  EXPECT_GT(b.hi, 0.3);
  EXPECT_EQ(b.at_hi, Stop::non_finite);
}

}  // namespace
}  // namespace wavetank::stability
