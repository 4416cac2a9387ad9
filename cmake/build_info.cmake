# Writes OUT (a C++ source defining finepack::build_info()) from the
# project's version, the git commit of SOURCE_DIR and BUILD_TYPE; run at
# every build, it rewrites OUT only when that changes, so a new commit
# recompiles one small file.
execute_process(COMMAND git -C "${SOURCE_DIR}" rev-parse --short=12 HEAD
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE no_git ERROR_QUIET)
if(no_git)
  set(commit "unknown")
else()
  # Tracked files changed since the commit: the build is not the commit's.
  execute_process(COMMAND git -C "${SOURCE_DIR}" diff --quiet HEAD --
                  RESULT_VARIABLE dirty ERROR_QUIET)
  if(dirty)
    set(commit "${commit}+dirty")
  endif()
endif()
file(WRITE "${OUT}.new" "// Written by cmake/build_info.cmake at build time.
#include \"core/build_info.hpp\"

namespace finepack {
const BuildInfo& build_info() {
  static const BuildInfo info{\"${VERSION}\", \"${commit}\", \"${BUILD_TYPE}\"};
  return info;
}
}  // namespace finepack
")
configure_file("${OUT}.new" "${OUT}" COPYONLY)
