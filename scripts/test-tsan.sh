#!/bin/sh
# The test suite under ThreadSanitizer (clang), for the multi-threaded chapter loops (core/parallel.hpp):
# the golden runs use all cores, the command-line tests --threads 1 and 2. Any data race reported
# fails the test that showed it (halt_on_error). The fuzzer and the nested default-configure test
# are left out (they test nothing about threads). Build folder: build-tsan (or $1).
# Run before each release (or SEASTRIP_TSAN=1 sh scripts/test-all.sh): it adds a clang build of the
# program and the suite (about the sanitizer build's time, 5-6 min on two cores) and a run of the
# suite some 5-10 times slower than the Release one (3-5 min), so it is not part of every CI run.
set -e
cd "$(dirname "$0")/.."
BUILD="${1:-build-tsan}"
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
      -DSEASTRIP_BUILD_TESTS=ON -DSEASTRIP_TSAN=ON
cmake --build "$BUILD" -j2
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" \
  ctest --test-dir "$BUILD" --output-on-failure --no-tests=error -j2 -E '^(fuzz\.|build\.default_is_program_only$)'
# The small decks of the fuzz corpus (spreading, close-fit, decay, several sea states) with 2 and 3
# threads: the lgamma race of ch.10's spreading weights (issue 22) showed only on such a deck.
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1"
OUT="$(mktemp -d)"
for d in tests/fuzz/corpus/*.dat; do
  for t in 2 3; do
    "$BUILD/src/seastrip" "$d" --out "$OUT/$(basename "$d" .dat)-$t" --reproducible --quiet --threads $t || {
      echo "test-tsan: $d with $t threads failed (exit $?)"; rm -rf "$OUT"; exit 1; }
  done
done
rm -rf "$OUT"
echo "test-tsan: the suite and the corpus decks ran without a data race"
