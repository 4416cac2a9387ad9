// Reads a file whole into one string, sized once from the file's length: the
// usual string-stream idiom holds the text twice, which for a particle list
// or a checkpoint of a million spheres is hundreds of MB more at the peak.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace finepack {

// False if the file cannot be opened or read.
inline bool read_whole_file(const std::filesystem::path& file, std::string& text) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) return false;
  const std::streamoff size = in.tellg();
  if (size < 0) return false;
  text.assign(static_cast<std::size_t>(size), '\0');
  in.seekg(0);
  return static_cast<bool>(in.read(text.data(), static_cast<std::streamsize>(text.size())));
}

}  // namespace finepack
