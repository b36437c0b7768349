#!/bin/sh
# Every test of seastrip, as CI runs it (after scripts/setup-debian.sh):
#   1. the whole suite under AddressSanitizer + UndefinedBehaviorSanitizer (clang), with the deck
#      fuzzer run for SEASTRIP_FUZZ_SECONDS (default 60 s) as one of its tests, and the golden
#      outputs (GCC Release numbers, compared within their .tol files: phases modulo 360 and not
#      where the amplitude is round-off, so that clang's last-digit differences pass);
#   2. the Release build with warnings as errors (GCC) and the whole suite.
#   3. only with SEASTRIP_TSAN=1: the suite under ThreadSanitizer (scripts/test-tsan.sh; about 10 more
#      minutes on two cores, so CI leaves it to the release check).
# Both configurations set SEASTRIP_BUILD_TESTS=ON (a plain configure builds the program alone) and
# ctest refuses to find no tests. Exits non-zero if anything fails.
set -e
cd "$(dirname "$0")/.."
FUZZ_SECONDS="${SEASTRIP_FUZZ_SECONDS:-60}"
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
      -DSEASTRIP_BUILD_TESTS=ON -DSEASTRIP_SANITIZE=ON -DSEASTRIP_FUZZ=ON -DSEASTRIP_FUZZ_SECONDS="$FUZZ_SECONDS"
cmake --build build-sanitize -j2
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-sanitize --output-on-failure --no-tests=error -j2
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSEASTRIP_WERROR=ON -DSEASTRIP_BUILD_TESTS=ON
cmake --build build -j2
ctest --test-dir build --output-on-failure --no-tests=error -j2
if [ "${SEASTRIP_TSAN:-0}" = 1 ]; then
  sh scripts/test-tsan.sh
fi
