#include "files/stl_file.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "files/atomic_file.hpp"
#include "files/line_reader.hpp"
#include "files/whole_file.hpp"

namespace finepack {
namespace {

constexpr std::size_t kHeader = 80, kRecord = 50;

// A binary STL: an 80-byte header, a little-endian uint32 count, then per
// triangle 12 float32 (the normal, three corners) and a 2-byte attribute.
std::vector<std::array<Vec3, 3>> binary(const std::string& bytes) {
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + kHeader, sizeof count);
  std::vector<std::array<Vec3, 3>> out(count);
  for (std::uint32_t t = 0; t < count; ++t) {
    float f[12];
    std::memcpy(f, bytes.data() + kHeader + 4 + t * kRecord, sizeof f);
    for (int c = 0; c < 3; ++c) out[t][c] = {f[3 + 3 * c], f[4 + 3 * c], f[5 + 3 * c]};
  }
  return out;
}

std::string_view trimmed(std::string_view s) {
  const std::size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string_view::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

// An ASCII STL: "solid", then per facet "facet normal ..", "outer loop",
// three "vertex x y z", "endloop", "endfacet"; "endsolid".
std::vector<std::array<Vec3, 3>> ascii(const std::string& text, const std::string& name) {
  std::vector<std::array<Vec3, 3>> out;
  std::size_t line = 0;
  int corners = 0;  // of the current facet
  bool in_facet = false;
  for_each_line(text, [&](std::string_view raw) {
    ++line;
    const std::string_view s = trimmed(raw);
    const auto fail = [&](const std::string& what) {
      throw StlError(fmt::format("{}:{}: {}", name, line, what));
    };
    if (s.starts_with("facet")) {
      if (in_facet) fail("'facet' before the last facet's 'endfacet'");
      in_facet = true, corners = 0;
      out.emplace_back();
    } else if (s.starts_with("vertex")) {
      if (!in_facet) fail("'vertex' outside a facet");
      if (corners == 3) fail("a facet with more than three vertices");
      double v[3];
      const char* p = s.data() + 6;
      const char* end = s.data() + s.size();
      for (double& x : v) {
        while (p < end && (*p == ' ' || *p == '\t')) ++p;
        const auto [next, ec] = std::from_chars(p, end, x);
        if (ec != std::errc()) fail("a vertex needs three numbers");
        p = next;
      }
      out.back()[corners++] = {v[0], v[1], v[2]};
    } else if (s.starts_with("endfacet")) {
      if (!in_facet || corners != 3) fail("a facet needs three vertices");
      in_facet = false;
    } else if (!(s.empty() || s.starts_with("solid") || s.starts_with("endsolid") ||
                 s.starts_with("outer") || s.starts_with("endloop"))) {
      fail(fmt::format("'{}' is not a line of an ASCII STL file", std::string(s.substr(0, 40))));
    }
  });
  if (in_facet) throw StlError(fmt::format("{}: the last facet has no 'endfacet'", name));
  return out;
}

}  // namespace

std::vector<std::array<Vec3, 3>> read_stl(const std::filesystem::path& file) {
  std::string bytes;
  if (!read_whole_file(file, bytes))
    throw StlError(fmt::format("{}: cannot be read", file.string()));
  // Binary when its length is the one its count gives (an ASCII file that
  // begins with "solid" could not have it but by chance).
  if (bytes.size() >= kHeader + 4) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + kHeader, sizeof count);
    if (bytes.size() == kHeader + 4 + std::size_t{count} * kRecord) return binary(bytes);
  }
  if (trimmed(std::string_view(bytes).substr(0, 80)).starts_with("solid"))
    return ascii(bytes, file.string());
  throw StlError(fmt::format(
      "{}: neither a binary STL file (its length is not 84 + 50 per triangle) nor an ASCII one "
      "(it does not begin with 'solid')",
      file.string()));
}

void write_stl(const std::filesystem::path& file,
               const std::vector<std::array<Vec3, 3>>& triangles) {
  std::string text = "solid finepack\n";
  for (const auto& t : triangles) {
    text += "  facet normal 0 0 0\n    outer loop\n";
    for (const Vec3& v : t)
      text += fmt::format("      vertex {:.17g} {:.17g} {:.17g}\n", v.x, v.y, v.z);
    text += "    endloop\n  endfacet\n";
  }
  text += "endsolid finepack\n";
  write_file_atomically(file, text);
}

}  // namespace finepack
