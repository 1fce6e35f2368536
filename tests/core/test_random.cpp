#include <gtest/gtest.h>

#include "mlei/core/random.hpp"

using namespace mlei;

TEST(Random, SameSeedAndPathGiveSameStream) {
  Rng a(42, {1, 2}), b(42, {1, 2});
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.uniform(), b.uniform());
}

TEST(Random, DifferentPathsGiveDifferentStreams) {
  EXPECT_NE(derive_seed(42, {1, 2}), derive_seed(42, {2, 1}));
  EXPECT_NE(derive_seed(42, {0}), derive_seed(43, {0}));
  EXPECT_NE(derive_seed(42, {}), derive_seed(42, {0}));
}

TEST(Random, UniformInBox) {
  Rng rng(7);
  Vector lo(2), hi(2);
  lo << -1, 10;
  hi << 1, 11;
  for (int i = 0; i < 1000; ++i) {
    Vector x = rng.uniform(lo, hi);
    EXPECT_GE(x[0], -1);
    EXPECT_LT(x[0], 1);
    EXPECT_GE(x[1], 10);
    EXPECT_LT(x[1], 11);
  }
}

TEST(Random, StreamTagsAreTheBytesOfTheirName) {
  static_assert(stream_tag("maps") == 0x6d617073ull);
  static_assert(stream_tag("rand") == 0x72616e64ull);
  EXPECT_NE(stream_tag("mapsa"), stream_tag("maps"));
}
