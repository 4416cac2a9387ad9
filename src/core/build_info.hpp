// Which build of finepack this is: the project's version, the git commit
// it was built from ("+dirty" when tracked files differed from it,
// "unknown" outside a git checkout) and the CMake build type. Every
// summary.json, checkpoint and study manifest records it, so a result made
// by an older binary shows as such. Defined in a source that the build
// writes (cmake/build_info.cmake).
#pragma once

#include <string>

namespace finepack {

struct BuildInfo {
  const char* version;
  const char* commit;
  const char* build_type;
};

const BuildInfo& build_info();

// "0.1.0 (commit 1a2b3c4d5e6f, Release)"
inline std::string build_description() {
  const BuildInfo& b = build_info();
  return std::string(b.version) + " (commit " + b.commit + ", " + b.build_type + ")";
}

}  // namespace finepack
