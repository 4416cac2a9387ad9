// Files for tests: a fresh folder under the system's temporary directory,
// and a file's whole content.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace finepack::testing {

// A path for a fresh folder (removed if it exists; not created), named after
// the test so tests running side by side do not meet.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("finepack_test_" + name);
  std::filesystem::remove_all(d);
  return d;
}

inline std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace finepack::testing
