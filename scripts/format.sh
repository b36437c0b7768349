#!/bin/sh
# Format the C++ sources with the repository's .clang-format (clang-format 14 or later):
#   scripts/format.sh            rewrite src/, tests/ and bench/ in place
#   scripts/format.sh --check    change nothing; list the files that are not formatted and exit 1
#                                if there are any
# Comments are not reflowed and #include order is left as written (see .clang-format).
set -e
cd "$(dirname "$0")/.."
CLANG_FORMAT="${CLANG_FORMAT:-clang-format}"
files=$(find src tests bench -type f \( -name '*.cpp' -o -name '*.hpp' \) | sort)
if [ "$1" = "--check" ]; then
  bad=0
  for f in $files; do
    if ! "$CLANG_FORMAT" --style=file "$f" | cmp -s - "$f"; then
      echo "not formatted: $f"
      bad=1
    fi
  done
  exit $bad
fi
# shellcheck disable=SC2086
"$CLANG_FORMAT" --style=file -i $files
