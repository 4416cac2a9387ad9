// The Verlet list's rows against the brute-force O(N^2) search: row i must
// hold exactly the partners j > i within R_i + R_j + reach + skin (minimum
// image in x and y), in increasing order, whether or not the rebuild sorts
// the particles by cell (a sorted rebuild searches half the cell stencil),
// with many cells across the box, with fewer than three (the stencil wraps
// onto itself), with more than one tile of cells (CellGrid numbers cells
// tile by tile, and a cell below may then have a higher number), and on
// several threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstdint>
#include <random>
#include <vector>

#include "boundary/domain.hpp"
#include "neighbor/verlet_list.hpp"
#include "state/particles.hpp"

namespace finepack {
namespace {

Particles random_spheres(std::size_t n, const Domain& domain, double height, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Particles p;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = 20e-6 + 10e-6 * unit(rng);
    p.add(r, 2500.0, {domain.lx * unit(rng), domain.ly * unit(rng), r + height * unit(rng)});
  }
  return p;
}

std::vector<std::vector<std::uint32_t>> brute_force_rows(const Particles& p, const Domain& domain,
                                                         double extra) {
  std::vector<std::vector<std::uint32_t>> rows(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double cut = p.radius[i] + p.radius[j] + extra;
      if (norm2(domain.minimum_image(p.position[i] - p.position[j])) < cut * cut) {
        rows[i].push_back(static_cast<std::uint32_t>(j));
      }
    }
  }
  return rows;
}

void expect_rows_match_brute_force(double box, bool sort, std::uint64_t seed, std::size_t n = 600,
                                   int threads = 1) {
  SCOPED_TRACE(testing::Message() << "box " << box << (sort ? ", sorted" : ", unsorted") << ", "
                                  << threads << " threads");
  const int saved_threads = omp_get_max_threads();
  omp_set_num_threads(threads);
  Domain domain;
  domain.lx = domain.ly = box;
  domain.floor = true;
  const double reach = 4e-7, skin = 5e-6;
  Particles p = random_spheres(n, domain, 4e-4, seed);
  VerletList list(reach, skin);
  list.rebuild(p, domain, sort);  // may re-order p: compare after it
  omp_set_num_threads(saved_threads);
  const auto expected = brute_force_rows(p, domain, reach + skin);
  std::size_t entries = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::vector<std::uint32_t> row;
    for (std::uint32_t k = list.row_begin(i); k < list.row_end(i); ++k)
      row.push_back(list.partner(k));
    ASSERT_EQ(row, expected[i]) << "row " << i;
    entries += row.size();
  }
  EXPECT_GT(entries, p.size());  // the gas must be dense enough to test something
}

TEST(VerletList, RowsMatchBruteForceSortedOrNot) {
  for (const bool sort : {true, false}) {
    expect_rows_match_brute_force(6e-4, sort, 1);    // about 8 cells across
    expect_rows_match_brute_force(1.4e-4, sort, 2);  // 2 cells across: the stencil wraps
    // 21 cells across: tiles of 16 and 5 columns in x and y
    expect_rows_match_brute_force(1.4e-3, sort, 3, 4000);
  }
}

// Each thread finds the rows of a run of its own and copies them into place
// (VerletList::build_rows): the same rows for any thread count.
TEST(VerletList, RowsMatchBruteForceOnSeveralThreads) {
  for (const int threads : {2, 3}) {
    expect_rows_match_brute_force(6e-4, true, 4, 600, threads);
    expect_rows_match_brute_force(6e-4, false, 5, 601, threads);
  }
}

}  // namespace
}  // namespace finepack
