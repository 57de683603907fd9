// BoundedArray: inline storage with a run-time size, and the std::vector fallback.
#include <gtest/gtest.h>

#include <stdexcept>
#include <type_traits>

#include <inhand/core/bounded_array.hpp>

namespace {

TEST(BoundedArray, GrowsUpToItsCapacityThenThrows) {
  inhand::BoundedArray<int, 3> a;
  EXPECT_TRUE(a.empty());
  a.push_back(1);
  a.push_back(2);
  a.push_back(3);
  EXPECT_EQ(a.size(), 3u);
  EXPECT_EQ(a.back(), 3);
  EXPECT_THROW(a.push_back(4), std::length_error);
  EXPECT_THROW(a.resize(4), std::length_error);
  int sum = 0;
  for (int x : a) sum += x;
  EXPECT_EQ(sum, 6);
  a.resize(1);
  EXPECT_EQ(a.size(), 1u);
  a.resize(2);
  EXPECT_EQ(a[1], 0) << "new elements are value-initialised";
  a.clear();
  EXPECT_TRUE(a.empty());
}

TEST(BoundedArray, DynamicIsAVector) {
  inhand::BoundedArray<double, inhand::Dynamic> a(5);
  EXPECT_EQ(a.size(), 5u);
  a.push_back(1.0);
  EXPECT_EQ(a.size(), 6u);
  static_assert(std::is_same<inhand::FixedOrDynamicArray<int, 4>, std::array<int, 4>>::value, "");
  static_assert(std::is_same<inhand::FixedOrDynamicArray<int, inhand::Dynamic>, std::vector<int>>::value, "");
}

}  // namespace
