// Reads the triangles of an STL file, binary or ASCII (the two forms every
// CAD program writes): the corners as written, in the file's units; the
// facet normals are not read (the corners' order gives them).
#pragma once

#include <array>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "core/vec3.hpp"

namespace finepack {

// An unreadable or malformed STL file; the message names the file and,
// for ASCII, the line.
class StlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

[[nodiscard]] std::vector<std::array<Vec3, 3>> read_stl(const std::filesystem::path& file);

// Writes triangles as an ASCII STL file, each corner to 17 digits (read
// back, the same doubles).
void write_stl(const std::filesystem::path& file,
               const std::vector<std::array<Vec3, 3>>& triangles);

}  // namespace finepack
