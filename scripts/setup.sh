#!/usr/bin/env bash
# Installs finepack's build dependencies from Debian 12 and builds it.
# Usage: scripts/setup.sh [BUILD_DIR [CMAKE_OPTION...]]   (default: build)
#   CMAKE_OPTION: passed to the configure step, e.g. -DFINEPACK_NATIVE=OFF
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$here/build"}
shift $(($# > 0 ? 1 : 0))

packages=(build-essential cmake libtomlplusplus-dev libcli11-dev nlohmann-json3-dev libfmt-dev
          libgtest-dev libgmock-dev libbenchmark-dev python3-numpy python3-scipy python3-matplotlib
          clang-format pybind11-dev python3-dev python3-pytest python3-venv python3-pip
          libopenmpi-dev openmpi-bin)
missing=()
for p in "${packages[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  echo "setup: installing ${missing[*]}"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}"
fi

cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build "$build" -j"$(nproc)"

# `import finepack` in Debian's python3: a .pth file in its user site folder
# adds the module built here to its path (the last clone set up wins). The
# line is code so that only Debian's interpreter takes it: another python3
# of the same version (pyenv, a local build) reads the same user site
# folder, and without Debian's numpy the module would not import there
# (`pip install ./python` installs it into any interpreter). Not for builds
# without the module (-DFINEPACK_PYTHON=OFF).
if [ -d "$build/python/finepack" ]; then
  python=$(command -p -v python3)
  site=$("$python" -m site --user-site)
  mkdir -p "$site"
  dir=$(cd "$build/python" && pwd)
  base=$("$python" -c 'import sys; print(sys.base_prefix)')
  echo "import sys; sys.base_prefix == '$base' and sys.path.append('$dir')" >"$site/finepack.pth"
  echo "setup: $python imports finepack from $build/python (listed in $site/finepack.pth)"
fi
