#include "study/plot_launcher.hpp"

#include <fmt/format.h>

#include <cstdlib>

#include "config/config_error.hpp"
#include "study/child_program.hpp"

namespace finepack {
namespace {

namespace fs = std::filesystem;

fs::path executable_dir() { return this_executable().parent_path(); }

}  // namespace

fs::path find_plot_script() {
  if (const char* env = std::getenv("FINEPACK_PLOT_SCRIPT"); env && *env) {
    if (!fs::exists(env))
      throw ConfigError(fmt::format("FINEPACK_PLOT_SCRIPT names '{}', which does not exist", env));
    return env;
  }
  std::vector<fs::path> candidates;
  if (const fs::path dir = executable_dir(); !dir.empty()) {
    candidates.push_back(dir / ".." / "scripts" / "plot_study.py");
    candidates.push_back(dir / ".." / "share" / "finepack" / "plot_study.py");
  }
#ifdef FINEPACK_SOURCE_DIR
  candidates.push_back(fs::path(FINEPACK_SOURCE_DIR) / "scripts" / "plot_study.py");
#endif
  for (const fs::path& c : candidates) {
    if (fs::exists(c)) return c.lexically_normal();
  }
  std::string tried;
  for (const fs::path& c : candidates) tried += "\n  " + c.lexically_normal().string();
  throw ConfigError("cannot find plot_study.py; looked in:" + tried +
                    "\nset FINEPACK_PLOT_SCRIPT to its path");
}

std::string plot_interpreter() {
  if (const char* env = std::getenv("FINEPACK_PYTHON"); env && *env) return env;
  return "/usr/bin/python3";
}

}  // namespace finepack
