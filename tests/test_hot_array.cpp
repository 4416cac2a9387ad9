// HotArray (core/hot_array.hpp): the elements start on a page boundary and
// no other allocation shares their pages, whatever the size, through the
// vector's growth, copies and moves; the values are those of a plain vector.
// Large arrays are advised onto huge pages (Linux).
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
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

// The VmFlags of the mapping that holds `address`, from /proc/self/smaps,
// or "" where there is no such file.
std::string mapping_flags(const void* address) {
  std::ifstream smaps("/proc/self/smaps");
  const auto at = reinterpret_cast<std::uintptr_t>(address);
  bool inside = false;
  for (std::string line; std::getline(smaps, line);) {
    std::uintptr_t from = 0, to = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> from >> dash >> to && dash == '-') {
      inside = from <= at && at < to;
    } else if (inside && line.rfind("VmFlags:", 0) == 0) {
      return line;
    }
  }
  return "";
}

TEST(HotArray, LargeArraysAreAdvisedOntoHugePages) {
  static const int in_static_data = 0;
  if (mapping_flags(&in_static_data).empty()) GTEST_SKIP() << "no /proc/self/smaps here";
  HotArray<double> large(4 * kHugePageBytes /
                         sizeof(double));  // 8 MiB: at least 3 whole huge pages
  EXPECT_NE(mapping_flags(large.data() + large.size() / 2).find(" hg"), std::string::npos)
      << mapping_flags(large.data() + large.size() / 2);
  HotArray<double> small(1000);  // a few pages: left as they are
  EXPECT_EQ(mapping_flags(small.data()).find(" hg"), std::string::npos)
      << mapping_flags(small.data());
}

}  // namespace
}  // namespace finepack
