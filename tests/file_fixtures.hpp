// Files for tests: a fresh folder under the system's temporary directory,
// and a file's whole content.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace finepack::testing {

// A path for a fresh folder (removed if it exists; not created), named after
// the test and this process, so that tests running side by side do not
// meet, nor do two suites at once (a clean clone's beside a working
// tree's: one removed the other's folder mid-run).
// Removed when the test program ends, unless FINEPACK_KEEP_TEST_FILES is set
// (for a look after a failure).
inline std::filesystem::path fresh_dir(const std::string& name) {
  struct RemovedAtExit {
    std::vector<std::filesystem::path> paths;
    ~RemovedAtExit() {
      if (std::getenv("FINEPACK_KEEP_TEST_FILES") != nullptr) return;
      std::error_code ignored;
      for (const std::filesystem::path& p : paths) std::filesystem::remove_all(p, ignored);
    }
  };
  static RemovedAtExit handed_out;
  const std::filesystem::path d = std::filesystem::temp_directory_path() /
                                  ("finepack_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  handed_out.paths.push_back(d);
  return d;
}

inline std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace finepack::testing
