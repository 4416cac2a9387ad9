# Sourced by the benchmark scripts, with `here` the repository's root: sets
# `built`, the finepack binary they time. FINEPACK_BIN names another build
# (a portable one, say, to compare with this machine's); by default
# build/finepack, which scripts/setup.sh builds if it is missing.
if [ -n "${FINEPACK_BIN:-}" ]; then
  built=$(realpath -m "$FINEPACK_BIN")
  [ -x "$built" ] || { echo "$(basename "$0"): FINEPACK_BIN=$FINEPACK_BIN is not an executable" >&2; exit 2; }
else
  built="$here/build/finepack"
  [ -x "$built" ] || "$here/scripts/setup.sh" "$here/build"
fi
