// ParaView output of the walls: one VTK XML PolyData file (.vtp) per
// snapshot with every wall's surface where it is at that time, as
// polygons, and a cell array `wall` (0: the floor, then the [[walls]] in
// order). A plane is drawn as a square that covers the box; a cylinder or
// cone as 48 facets around its axis; a mesh as its triangles.
#pragma once

#include <filesystem>
#include <vector>

#include "boundary/domain.hpp"
#include "boundary/wall.hpp"

namespace finepack {

// `walls` the [[walls]] after the floor; the floor is drawn where
// domain.floor.
void write_walls_vtp(const std::filesystem::path& file, const std::vector<Wall>& walls,
                     const Domain& domain, double time);

}  // namespace finepack
