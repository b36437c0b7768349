#!/bin/sh
# Run clang-tidy (the checks of .clang-tidy) on the sources of src/, using the compile commands
# of a build folder (default build/, configured with -DCMAKE_EXPORT_COMPILE_COMMANDS=ON):
#   scripts/tidy.sh [build-dir] [file ...]
# Prints the findings; exits non-zero when clang-tidy reports any.
set -e
cd "$(dirname "$0")/.."
BUILD="${1:-build}"
[ $# -gt 0 ] && shift
CLANG_TIDY="${CLANG_TIDY:-clang-tidy}"
if [ ! -f "$BUILD/compile_commands.json" ]; then
  echo "no $BUILD/compile_commands.json: configure with -DCMAKE_EXPORT_COMPILE_COMMANDS=ON" >&2
  exit 2
fi
if [ $# -eq 0 ]; then
  set -- $(find src -type f -name '*.cpp' | sort)
fi
"$CLANG_TIDY" -p "$BUILD" --quiet --warnings-as-errors='*' "$@"
