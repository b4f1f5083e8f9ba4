#include <gtest/gtest.h>

#include <cmath>

#include "common/rng.hpp"
#include "common/stats.hpp"

namespace riprap {
namespace {

TEST(Stats, MatchesTwoPassFormulas) {
  Stats s;
  const double xs[] = {2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0};
  for (double x : xs) s.add(x);
  EXPECT_DOUBLE_EQ(s.mean(), 5.0);
  EXPECT_NEAR(s.stddev(), std::sqrt(32.0 / 7.0), 1e-12);  // sample std, n - 1
  EXPECT_EQ(s.min(), 2.0);
  EXPECT_EQ(s.max(), 9.0);
}

TEST(Rng, ReproducibleIndependentStreamsAndUniformMoments) {
  Rng a(7, "x"), b(7, "x"), c(7, "y");
  EXPECT_EQ(a.next(), b.next());
  EXPECT_NE(Rng(7, "x").next(), c.next());
  Rng u(1, "moments");
  Stats s;
  for (int i = 0; i < 200000; ++i) s.add(u.uniform());
  EXPECT_NEAR(s.mean(), 0.5, 3e-3);                      // 1/2
  EXPECT_NEAR(s.stddev(), std::sqrt(1.0 / 12.0), 3e-3);  // 1/sqrt(12)
  Stats n;
  for (int i = 0; i < 200000; ++i) n.add(u.normal());
  EXPECT_NEAR(n.mean(), 0.0, 1e-2);
  EXPECT_NEAR(n.stddev(), 1.0, 1e-2);
}

}  // namespace
}  // namespace riprap
