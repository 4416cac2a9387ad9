#include "study/plot_launcher.hpp"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "config/config_error.hpp"

extern char** environ;

namespace finepack {
namespace {

namespace fs = std::filesystem;

fs::path executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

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

int run_program(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  if (const int err = posix_spawn(&pid, args[0], nullptr, nullptr, args.data(), environ);
      err != 0) {
    fmt::print(stderr, "finepack: cannot start {}: {}\n", argv[0], std::strerror(err));
    return 127;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return 127;
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}

}  // namespace finepack
