#!/usr/bin/env bash
# Sets everything up (Debian packages, build), runs the test suite, builds
# the benchmarks, then runs the suite once more built with AddressSanitizer
# and UndefinedBehaviorSanitizer.
# Usage: scripts/test.sh [--no-sanitize]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-"$here/build"}
"$here/scripts/setup.sh" "$build"
# The code follows .clang-format (Debian 12's clang-format 14): a file that
# does not fails here, with the lines it would change.
(cd "$here" && find src tests bench fuzz python -name '*.cpp' -o -name '*.hpp' | sort |
   xargs clang-format --dry-run --Werror) || { echo "test.sh: run clang-format -i on the files above" >&2; exit 1; }
# Each folder of src/ includes only the layers below it (docs/ARCHITECTURE.md).
"$(command -p -v python3)" "$here/scripts/check_layers.py" "$here"
ctest --test-dir "$build" --output-on-failure -j2 --timeout 900
# The benchmarks are commands, not tests, but they must keep building (a
# change of the engine's array types once broke them unnoticed).
cmake -S "$here" -B "$build" -DFINEPACK_BENCH=ON >/dev/null
cmake --build "$build" -j"$(nproc)" --target finepack_micro finepack_core_handoff finepack_machine_limits

if [ "${1:-}" != "--no-sanitize" ]; then
  asan="$here/build-asan"
  cmake -S "$here" -B "$asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFINEPACK_SANITIZE=ON \
    -DFINEPACK_PYTHON=OFF >/dev/null
  cmake --build "$asan" -j"$(nproc)"
  # Leak checks stay on; ParaView is a separate, unsanitized program, and
  # the Python module is not built here (the interpreter is not sanitized).
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir "$asan" --output-on-failure -j2 --timeout 1800 -E ParaView
fi
