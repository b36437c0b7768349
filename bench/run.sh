#!/bin/sh
# seastrip benchmark: one command, prints Markdown tables for bench/README.md.
#   sh bench/run.sh [BUILD_DIR]      (default: build; a Release build of the project)
# Wall times are medians of 5 runs on this machine, in one invocation; peak memory is the largest
# resident set size reported by /usr/bin/time. Never used as a pass/fail test.
set -e
cd "$(dirname "$0")/.."
B="${1:-build}"
S="$B/src/seastrip"
[ -x "$S" ] || { echo "no $S: build first (cmake --build $B)"; exit 2; }
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT

median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }

echo "## Machine"
echo
echo "$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(nproc) cores, load $(cut -d' ' -f1 /proc/loadavg) at start"
echo
echo "## Whole runs (median of 5, wall time; peak resident memory)"
echo
echo "| deck | threads | wall time [s] | peak memory [MiB] |"
echo "|---|---|---|---|"
for d in standard large; do
  for t in 1 2; do
    : > "$TMP/t"; : > "$TMP/m"
    for i in 1 2 3 4 5; do
      /usr/bin/time -f "%e %M" -o "$TMP/one" "$S" bench/decks/$d.dat --out "$TMP/out" --quiet --threads $t >/dev/null 2>&1
      cut -d' ' -f1 "$TMP/one" >> "$TMP/t"; cut -d' ' -f2 "$TMP/one" >> "$TMP/m"
    done
    echo "| $d | $t | $(median < "$TMP/t") | $(awk '{if($1>m)m=$1} END {printf "%.1f", m/1024}' "$TMP/m") |"
  done
done
echo
echo "## PDStrip comparison case, parabolic Wigley (median of 3, 1 thread; PDStrip: 14.7 s)"
echo
echo "| deck | wall time [s] | user CPU [s] | peak memory [MiB] | PDStrip / seastrip |"
echo "|---|---:|---:|---:|---:|"
for d in wigley_pdstrip_lewis wigley_pdstrip_close_fit; do
  : > "$TMP/t"; : > "$TMP/u"; : > "$TMP/m"
  for i in 1 2 3; do
    /usr/bin/time -f "%e %U %M" -o "$TMP/one" "$S" bench/decks/$d.dat --out "$TMP/out" --quiet --threads 1 >/dev/null 2>&1
    cut -d' ' -f1 "$TMP/one" >> "$TMP/t"; cut -d' ' -f2 "$TMP/one" >> "$TMP/u"; cut -d' ' -f3 "$TMP/one" >> "$TMP/m"
  done
  tw=$(median < "$TMP/t")
  echo "| $d | $tw | $(median < "$TMP/u") | $(awk '{if($1>m)m=$1} END {printf "%.1f", m/1024}' "$TMP/m") | $(awk -v t="$tw" 'BEGIN {printf "%.1f", 14.7 / t}') |"
done
echo
echo "## Time per chapter (one run each, --timing)"
for d in standard large; do
  echo
  echo "### $d, 1 thread"
  echo
  echo '```'
  "$S" bench/decks/$d.dat --out "$TMP/out" --quiet --threads 1 --timing 2>&1 | sed 's/^seastrip: timing: //'
  echo '```'
done
echo
echo "## Kernels"
echo
echo '```'
[ -x "$B/bench/bench_section_solver" ] && "$B/bench/bench_section_solver" 5 | head -3
[ -x "$B/bench/bench_motions" ] && "$B/bench/bench_motions" | head -30
echo '```'
