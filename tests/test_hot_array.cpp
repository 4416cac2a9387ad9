// HotArray (core/hot_array.hpp): the elements start on a page boundary and
// no other allocation shares their pages, whatever the size, through the
// vector's growth, copies and moves; the values are those of a plain vector.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "core/hot_array.hpp"
#include "core/vec3.hpp"

namespace finepack {
namespace {

template <class T>
bool starts_on_a_page(const HotArray<T>& a) {
  return reinterpret_cast<std::uintptr_t>(a.data()) % kPageBytes == 0;
}

// The page just before the elements is the allocation's own: freeing and
// allocating small blocks must never land there or on the elements' pages.
template <class T>
void expect_no_neighbour_in_its_pages(const HotArray<T>& a) {
  const auto first_page = reinterpret_cast<std::uintptr_t>(a.data()) / kPageBytes;
  const auto last_page =
      (reinterpret_cast<std::uintptr_t>(a.data() + a.capacity()) - 1) / kPageBytes;
  std::vector<std::vector<char>> small;
  for (int k = 0; k < 64; ++k) {
    small.emplace_back(200, 'x');
    const auto page = reinterpret_cast<std::uintptr_t>(small.back().data()) / kPageBytes;
    EXPECT_FALSE(page + 1 >= first_page && page <= last_page + 1)
        << "a small block on page " << page;
  }
}

TEST(HotArray, ElementsOnPagesOfTheirOwn) {
  for (std::size_t n : {std::size_t{1}, std::size_t{100}, std::size_t{4500}, std::size_t{70000}}) {
    HotArray<Vec3> a(n);
    EXPECT_TRUE(starts_on_a_page(a)) << n;
    expect_no_neighbour_in_its_pages(a);
  }
  HotArray<std::uint8_t> bytes(10, 7);
  EXPECT_TRUE(starts_on_a_page(bytes));
  expect_no_neighbour_in_its_pages(bytes);
}

TEST(HotArray, GrowsCopiesAndMovesLikeAVector) {
  HotArray<double> a;
  std::vector<double> plain;
  for (int i = 0; i < 5000; ++i) {
    a.push_back(0.5 * i);
    plain.push_back(0.5 * i);
    ASSERT_TRUE(starts_on_a_page(a)) << "after " << i + 1 << " elements";
  }
  ASSERT_EQ(a.size(), plain.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], plain[i]);
  HotArray<double> copy = a;
  EXPECT_TRUE(starts_on_a_page(copy));
  EXPECT_NE(copy.data(), a.data());
  EXPECT_EQ(copy, a);
  const double* const data = a.data();
  HotArray<double> moved = std::move(a);
  EXPECT_EQ(moved.data(), data);  // the allocator is stateless: a move keeps the block
  EXPECT_EQ(moved, copy);
}

}  // namespace
}  // namespace finepack
