// CellGrid's tiled numbering (neighbor/cell_grid.hpp): every cell gets one
// number and back; each tile's cells are one run of numbers, layer by layer
// inside it; a grid of one tile keeps the plain layer-by-layer numbering
// (so the paper's boxes keep their results); and the stencil is the 3x3x3
// block of cells around a cell, whatever tile each of them is in, and its
// runs (stencil_runs) hold the same particles; a grid that follows its
// particles into cell order is the grid built anew.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <set>
#include <vector>

#include "boundary/domain.hpp"
#include "core/vec3.hpp"
#include "neighbor/cell_grid.hpp"

namespace finepack {
namespace {

constexpr double kCell = 1e-4;  // m

// A grid of `columns` x `columns` cells and `layers` layers: the box is half
// a cell wider than that many cells (no rounding at the edge), and two
// positions fix the height.
CellGrid grid_of(int columns, int layers) {
  Domain domain;
  domain.lx = domain.ly = (columns + 0.5) * kCell;
  const std::vector<Vec3> positions{{0.0, 0.0, 0.0}, {0.0, 0.0, (layers - 0.5) * kCell}};
  CellGrid grid;
  grid.build(positions, domain, kCell);
  return grid;
}

int wrap(int v, int n) { return (v + n) % n; }

TEST(CellGrid, EveryCellHasOneNumberAndBack) {
  for (const int columns : {5, 16, 35}) {  // one tile, exactly one, three with a narrow last
    SCOPED_TRACE(columns);
    const CellGrid grid = grid_of(columns, 4);
    const CellGrid::Coords shape = grid.shape();
    ASSERT_EQ(shape.x, columns);
    ASSERT_EQ(shape.y, columns);
    ASSERT_EQ(shape.z, 4);
    std::vector<int> seen(grid.cell_count(), 0);
    for (int z = 0; z < shape.z; ++z) {
      for (int y = 0; y < shape.y; ++y) {
        for (int x = 0; x < shape.x; ++x) {
          const std::uint32_t c = grid.index(x, y, z);
          ASSERT_LT(c, grid.cell_count());
          ++seen[c];
          const CellGrid::Coords back = grid.coords(c);
          EXPECT_EQ(back.x, x);
          EXPECT_EQ(back.y, y);
          EXPECT_EQ(back.z, z);
        }
      }
    }
    EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int k) { return k == 1; }));
  }
}

TEST(CellGrid, OneTileIsNumberedLayerByLayer) {
  const CellGrid grid = grid_of(CellGrid::kTileColumns, 3);
  const int n = CellGrid::kTileColumns;
  for (int z = 0; z < 3; ++z) {
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x)
        EXPECT_EQ(grid.index(x, y, z), static_cast<std::uint32_t>((z * n + y) * n + x));
    }
  }
}

TEST(CellGrid, EachTileIsOneRunOfNumbersLayerByLayer) {
  const int columns = 35, layers = 4, t = CellGrid::kTileColumns;
  const CellGrid grid = grid_of(columns, layers);
  std::uint32_t next = 0;  // tiles in order: rows of tiles in y, tiles in x within a row
  for (int ty = 0; ty * t < columns; ++ty) {
    for (int tx = 0; tx * t < columns; ++tx) {
      const int w = std::min(t, columns - tx * t), h = std::min(t, columns - ty * t);
      for (int z = 0; z < layers; ++z) {
        for (int ly = 0; ly < h; ++ly) {
          for (int lx = 0; lx < w; ++lx) ASSERT_EQ(grid.index(tx * t + lx, ty * t + ly, z), next++);
        }
      }
    }
  }
  EXPECT_EQ(next, grid.cell_count());
}

void expect_stencils_are_the_blocks_around_cells(int columns, int layers) {
  SCOPED_TRACE(testing::Message() << columns << " columns");
  const CellGrid grid = grid_of(columns, layers);
  std::vector<std::uint32_t> cells;
  for (std::uint32_t c = 0; c < grid.cell_count(); ++c) {
    const CellGrid::Coords at = grid.coords(c);
    std::set<std::uint32_t> block;
    for (int dz = -1; dz <= 1; ++dz) {
      if (at.z + dz < 0 || at.z + dz >= layers) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          block.insert(grid.index(wrap(at.x + dx, columns), wrap(at.y + dy, columns), at.z + dz));
        }
      }
    }
    grid.stencil(c, cells);
    ASSERT_EQ(std::set<std::uint32_t>(cells.begin(), cells.end()), block) << "cell " << c;
    ASSERT_EQ(cells.size(), block.size()) << "cell " << c << ": a cell listed twice";
    std::set<std::uint32_t> forward;
    for (std::uint32_t b : block) {
      if (b >= c) forward.insert(b);
    }
    grid.stencil(c, cells, true);
    ASSERT_EQ(std::set<std::uint32_t>(cells.begin(), cells.end()), forward)
        << "cell " << c << ", from c";
  }
}

TEST(CellGrid, StencilIsTheBlockAroundACellAcrossTiles) {
  expect_stencils_are_the_blocks_around_cells(5, 4);   // one tile (its own decoding)
  expect_stencils_are_the_blocks_around_cells(35, 4);  // three tiles a side, the last 3 wide
}

// stencil_runs against stencil: the same particles, each once, for every
// cell of grids of one tile (rows that wrap across the box at its sides)
// and of several (rows that cross a tile's edge), filled at random so that
// most cells hold a few particles and some none.
void expect_runs_hold_the_stencils_particles(int columns, int layers) {
  SCOPED_TRACE(testing::Message() << columns << " columns");
  Domain domain;
  domain.lx = domain.ly = (columns + 0.5) * kCell;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Vec3> positions;
  for (int k = 0; k < 2 * columns * columns * layers; ++k) {
    positions.push_back(
        {domain.lx * unit(rng), domain.ly * unit(rng), (layers - 0.5) * kCell * unit(rng)});
  }
  CellGrid grid;
  grid.build(positions, domain, kCell);
  ASSERT_EQ(grid.shape().z, layers);
  std::vector<std::uint32_t> cells, scratch;
  std::vector<CellGrid::Run> runs;
  const std::uint32_t* const order = grid.cell_order().data();
  for (const bool from_c : {false, true}) {
    for (std::uint32_t c = 0; c < grid.cell_count(); ++c) {
      grid.stencil(c, cells, from_c);
      std::multiset<std::uint32_t> expected;
      for (const std::uint32_t cell : cells) expected.insert(grid.begin(cell), grid.end(cell));
      grid.stencil_runs(c, runs, from_c, scratch);
      std::multiset<std::uint32_t> found;
      for (const CellGrid::Run& run : runs) found.insert(order + run.begin, order + run.end);
      ASSERT_EQ(found, expected) << "cell " << c << (from_c ? ", from c" : "");
    }
  }
}

// follow_cell_order against a grid built anew from the particles put in
// cell order.
TEST(CellGrid, FollowingTheCellOrderIsBuildingAnew) {
  Domain domain;
  domain.lx = domain.ly = 7.5 * kCell;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Vec3> positions;
  for (int k = 0; k < 600; ++k)
    positions.push_back({domain.lx * unit(rng), domain.ly * unit(rng), 4 * kCell * unit(rng)});
  CellGrid followed;
  followed.build(positions, domain, kCell);
  ASSERT_FALSE(followed.in_particle_order());  // else the test shows nothing
  std::vector<Vec3> sorted;
  for (const std::uint32_t k : followed.cell_order()) sorted.push_back(positions[k]);
  followed.follow_cell_order();
  CellGrid built;
  built.build(sorted, domain, kCell);
  EXPECT_TRUE(followed.in_particle_order());
  EXPECT_EQ(followed.cell_order(), built.cell_order());
  ASSERT_EQ(followed.cell_count(), built.cell_count());
  for (std::size_t k = 0; k < sorted.size(); ++k)
    ASSERT_EQ(followed.cell_of(k), built.cell_of(k)) << "particle " << k;
  for (std::uint32_t c = 0; c < built.cell_count(); ++c) {
    ASSERT_EQ(followed.begin(c) - followed.cell_order().data(),
              built.begin(c) - built.cell_order().data())
        << "cell " << c;
  }
}

TEST(CellGrid, StencilRunsHoldTheStencilsParticles) {
  expect_runs_hold_the_stencils_particles(5, 4);   // one tile
  expect_runs_hold_the_stencils_particles(35, 3);  // three tiles a side, the last 3 wide
}

}  // namespace
}  // namespace finepack
