// Triangle meshes for tests: squares cut into triangles (verify's), and
// STL files of both forms.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "boundary/triangle_mesh.hpp"
#include "files/stl_file.hpp"
#include "verify/mesh_cases.hpp"

namespace finepack::testing {

using verify::fan_square;
using verify::grid_square;

inline void write_ascii_stl(const std::filesystem::path& file, const std::vector<Triangle>& tris) {
  write_stl(file, tris);
}

inline void write_binary_stl(const std::filesystem::path& file, const std::vector<Triangle>& tris) {
  std::string bytes(80, ' ');
  const auto count = static_cast<std::uint32_t>(tris.size());
  bytes.append(reinterpret_cast<const char*>(&count), 4);
  for (const Triangle& t : tris) {
    float f[12] = {0, 0, 0};
    for (int c = 0; c < 3; ++c) {
      f[3 + 3 * c] = static_cast<float>(t[c].x);
      f[4 + 3 * c] = static_cast<float>(t[c].y);
      f[5 + 3 * c] = static_cast<float>(t[c].z);
    }
    bytes.append(reinterpret_cast<const char*>(f), sizeof f);
    bytes.append(2, '\0');
  }
  std::ofstream(file, std::ios::binary) << bytes;
}

}  // namespace finepack::testing
