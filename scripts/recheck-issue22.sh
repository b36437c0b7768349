#!/bin/sh
# Re-check the cases of issue 22 ("deck checks that are missing or come too late", "absurd results
# printed after only a warning"): each case is a small deck, run with --check and then in full, and
# must answer as the issue demands: ERROR = exit 4 at --check; FAIL = exit 4, or exit 5 naming the
# chapter; WARN = a warning with exit 0 and a run without nan/inf; RUN = runs (OMEGA_RANGE 1 100 66:
# no frequency beyond its end, 100 rad/s). Never exit 70, never a hang
# (timeout 60 s). Prints one line per case and a summary; exit 1 if any case answers otherwise.
# Usage: sh scripts/recheck-issue22.sh [path/to/seastrip]   (default build/src/seastrip)
cd "$(dirname "$0")/.."
SEASTRIP="$(readlink -f "${1:-build/src/seastrip}")"
W="$(mktemp -d)"
trap 'rm -rf "$W"' EXIT
BASE='LPP 10
BREADTH 2
DRAUGHT 1
GYRADII 0.7 2.5 2.5
STATION 0   0 0  1 0  1 1  1 2
STATION 5   0 0  1 0  1 1  1 2
STATION 10  0 0  1 0  1 1  1 2
OMEGA 0.5 1 2
HEADINGS 180'
bad=0
n=0
# case NAME EXPECT DECK-TEXT (the text replaces cards of BASE by appending: later cards are added;
# a card given twice is an error, so the cases give only cards BASE lacks, or their own full deck)
check() {
  name=$1 expect=$2 deck=$3
  n=$((n + 1))
  printf '%s\n' "$deck" > "$W/$name.dat"
  timeout 60 "$SEASTRIP" --check "$W/$name.dat" > "$W/$name.check" 2>&1
  crc=$?
  rrc=-
  if [ $crc -eq 0 ]; then
    timeout 120 "$SEASTRIP" "$W/$name.dat" --out "$W/$name.out" --reproducible > "$W/$name.run" 2>&1
    rrc=$?
  fi
  verdict=ok
  case $expect in
    ERROR) [ $crc -eq 4 ] || verdict=WRONG ;;
    FAIL) [ $crc -eq 4 ] || { [ "$rrc" = 5 ] && grep -q "error: ch\.[0-9]" "$W/$name.run"; } || verdict=WRONG ;;
    RUN) { [ $crc -eq 0 ] && [ "$rrc" = 0 ] && awk -F, 'NR > 1 && $4 > 100 { exit 1 }' "$W/$name.out/rao.csv"; } || verdict=WRONG ;;
    WARN) { [ $crc -eq 0 ] && [ "$rrc" = 0 ] && grep -q "warning" "$W/$name.check" "$W/$name.run"; } || verdict=WRONG
          if [ -d "$W/$name.out" ] && grep -qil '\bnan\b\|\binf\b' "$W/$name.out"/*.csv; then verdict=WRONG; fi ;;
  esac
  [ $crc -eq 70 ] || [ "$rrc" = 70 ] || [ $crc -eq 124 ] || [ "$rrc" = 124 ] && verdict=WRONG
  [ $verdict = ok ] || bad=$((bad + 1))
  first=$(cat "$W/$name.check" "$W/$name.run" 2>/dev/null | grep -m1 "error\|warning" | cut -c1-150)
  printf '%-5s %-28s expect %-5s check %-3s run %-3s %s\n' "$verdict" "$name" "$expect" "$crc" "$rrc" "$first"
}
check omega_subnormal FAIL "$(echo "$BASE" | sed 's/^OMEGA .*/OMEGA 1e-310 0.5/')
KG 0.5"
check kg_negative FAIL "$BASE
KG -0.5"
check gm_1000 FAIL "$BASE
GM 1000"
check roll_decay_with_ikeda WARN "$BASE
KG 0.5
ROLL_DECAY 0 2 0.05 10 0.1"
check output_none_all ERROR "$BASE
KG 0.5
OUTPUT none all"
check gm_l_negative WARN "$(grep -v '^#' tests/bad_decks/negative_gm_l.dat)"
check no_waterplane ERROR "$(echo "$BASE" | sed 's/  1 1  1 2/  0 1  0 2/')
KG 0.5"
check two_bodies ERROR "$(echo "$BASE" | sed 's/^STATION 5 .*/STATION 5   0 0  1 0  0 0.5  1 1  1 2/')
KG 0.5"
check reentrant ERROR "$(echo "$BASE" | sed 's/^STATION 5 .*/STATION 5   0 0  1 0  1 0.6  0.5 0.5  1 1  1 2/')
KG 0.5"
check omega_100000 ERROR "$(echo "$BASE" | grep -v '^OMEGA')
KG 0.5
OMEGA $(seq -s ' ' 0.0001 0.0001 10)"
check omega_range_5001 ERROR "$(echo "$BASE" | sed 's/^OMEGA .*/OMEGA_RANGE 0.5 50.5 0.01/')
KG 0.5"
check omega_range_past_end RUN "$(echo "$BASE" | sed 's/^OMEGA .*/OMEGA_RANGE 1 100 66/')
KG 0.5"
check lambda_l_above_limit ERROR "$(echo "$BASE" | sed 's/^OMEGA .*/LAMBDA_L 0.00001 1/')
KG 0.5"
check speeds_ms_1000 ERROR "$BASE
KG 0.5
SPEEDS MS 1000"
check speeds_knots_1e6 ERROR "$BASE
KG 0.5
SPEEDS KNOTS 1e6"
mkdir -p "$W/folder"
check include_folder ERROR "$BASE
KG 0.5
INCLUDE $W/folder"
check table_spectrum_outside WARN "$BASE
KG 0.5
SPECTRUM swell TABLE 0.1 1  0.2 1"
check jonswap_outside WARN "$BASE
KG 0.5
SPECTRUM sea JONSWAP 1 30"
check point_duplicate ERROR "$BASE
KG 0.5
POINT bow 9 0 1
POINT bow 9 0.5 1"
check point_numeric ERROR "$BASE
KG 0.5
POINT 12 9 0 1"
check point_far_outside WARN "$BASE
KG 0.5
POINT far 100 0 1"
check wave_amplitude_huge ERROR "$BASE
KG 0.5
WAVE_AMPLITUDE 1000"
check half_breadth_1e6 ERROR "$(echo "$BASE" | sed 's/^STATION 5 .*/STATION 5   0 0  1e6 0  1e6 1  1e6 2/')
KG 0.5"
check sections_1e-9 ERROR "LPP 10
BREADTH 2e-9
DRAUGHT 1e-9
KG 0.5e-9
GYRADII 0.7e-9 2.5 2.5
STATION 0   0 0  1e-9 0  1e-9 1e-9  1e-9 2e-9
STATION 5   0 0  1e-9 0  1e-9 1e-9  1e-9 2e-9
STATION 10  0 0  1e-9 0  1e-9 1e-9  1e-9 2e-9
OMEGA 0.5 1 2"
check number_1e999 ERROR "$BASE
KG 1e999"
check decay_without_roll_decay ERROR "$BASE
KG 0.5
ROLL_DAMPING DECAY"
# a deck path that is a device reads without end unless refused
n=$((n + 1))
timeout 20 "$SEASTRIP" --check /dev/zero > "$W/dev.check" 2>&1
rc=$?
v=ok
[ $rc -eq 4 ] || [ $rc -eq 3 ] || { v=WRONG; bad=$((bad + 1)); }
printf '%-5s %-28s expect %-5s check %-3s run -   %s\n' "$v" dev_zero_deck ERROR $rc "$(head -1 "$W/dev.check" | cut -c1-150)"
echo "$n cases, $bad answer otherwise than issue 22 demands"
[ $bad -eq 0 ]
