#!/bin/sh
# Figure of manual/ch03_close_fit.md: Lewis forms (multipoles) against Frank close-fit on three
# sections of the project's decks — the box barge (sharp bilge), the Series 60 C_B = 0.80 midship
# section (Todd station 12) and its stern section with the skeg (Todd station 19.5).
#   sh scripts/figure-ch03-close-fit.sh [BUILD_DIR]      (default: build; needs gnuplot)
# Writes manual/figures/ch03_close_fit_deck_sections.png; the numbers come from
# `seastrip section --offsets FILE --method lewis|close-fit` (64 close-fit panels).
set -e
cd "$(dirname "$0")/.."
S="${1:-build}/src/seastrip"
[ -x "$S" ] || { echo "no $S: build first"; exit 2; }
command -v gnuplot >/dev/null || { echo "gnuplot is needed (scripts/setup-debian.sh installs it)"; exit 2; }
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT

# half-breadth y, height z above the keel [m], keel (centre line) to waterline (decks/*.dat)
printf '0 0\n10 0\n10 5\n' > "$TMP/barge.txt"
printf '0 0\n8.466 0\n9.6709 0.6\n10 2\n10 4\n10 6\n10 8\n' > "$TMP/midship.txt"
printf '0 0\n0.1105 0\n0.2522 0.6\n0.32 2\n0.35 4\n0.71 6\n3.53 8\n' > "$TMP/stern.txt"

for sec in barge midship stern; do
  f="$TMP/$sec.txt"
  # breadth B and area A of the wet section (trapezoids of 2 y dz)
  set -- $(awk 'NR>1 {a += (y + $1) * ($2 - z)} {y = $1; z = $2} END {print 2 * y, a}' "$f")
  B=$1 A=$2
  # the same range of omega sqrt(B/2g), 0.05 .. 1.6, for every section
  W=$(awk -v B="$B" 'BEGIN { c = sqrt(B / (2 * 9.81)); printf "%.6f:%.6f:%.6f", 0.05 / c, 1.6 / c, 0.02 / c }')
  for m in lewis close-fit; do
    "$S" section --offsets "$f" --method $m --segments 64 --omega "$W" --rho 1025 2>/dev/null |
      awk -F, -v B="$B" -v A="$A" -v g=9.81 '
        NR > 1 && ($3 == "heave" || $3 == "sway") {
          w = $1; key = w; ws = w * sqrt(B / (2 * g))
          if ($3 == "heave") { m3[key] = $4 / (1025 * A); n3[key] = $5 / (1025 * A) * sqrt(B / (2 * g)) }
          else { m2[key] = $4 / (1025 * A); n2[key] = $5 / (1025 * A) * sqrt(B / (2 * g)) }
          wsk[key] = ws; order[++n] = key
        }
        END { for (i = 1; i <= n; i++) { k = order[i]; if (seen[k]++) continue
              print wsk[k], m3[k], n3[k], m2[k], n2[k] } }' > "$TMP/$sec-$m.dat"
  done
done

cat > "$TMP/plot.gp" <<EOF
set terminal pngcairo size 1100,800 font ",10" noenhanced
set output 'manual/figures/ch03_close_fit_deck_sections.png'
set multiplot layout 2,2 title "Lewis form + multipoles (dashed) against Frank close-fit, 64 panels (solid); per unit length, A = section area"
set xlabel "omega sqrt(B/2g)"
set grid
set key top right
set format y "%g"
files = "barge midship stern"
names = "'barge (box)' 'Series 60 midship' 'Series 60 stern, skeg'"
set title "heave added mass M33'/(rho A)"
plot for [i=1:3] sprintf('$TMP/%s-close-fit.dat', word(files,i)) u 1:2 w l lw 2 lc i title word(names,i), \
     for [i=1:3] sprintf('$TMP/%s-lewis.dat', word(files,i)) u 1:2 w l lw 2 dt 2 lc i notitle
set title "heave damping N33'/(rho A) sqrt(B/2g)"
plot for [i=1:3] sprintf('$TMP/%s-close-fit.dat', word(files,i)) u 1:3 w l lw 2 lc i notitle, \
     for [i=1:3] sprintf('$TMP/%s-lewis.dat', word(files,i)) u 1:3 w l lw 2 dt 2 lc i notitle
set title "sway added mass M22'/(rho A)"
set logscale y
plot for [i=1:3] sprintf('$TMP/%s-close-fit.dat', word(files,i)) u 1:4 w l lw 2 lc i notitle, \
     for [i=1:3] sprintf('$TMP/%s-lewis.dat', word(files,i)) u 1:4 w l lw 2 dt 2 lc i notitle
unset logscale y
set title "sway damping N22'/(rho A) sqrt(B/2g)"
set logscale y
plot for [i=1:3] sprintf('$TMP/%s-close-fit.dat', word(files,i)) u 1:5 w l lw 2 lc i notitle, \
     for [i=1:3] sprintf('$TMP/%s-lewis.dat', word(files,i)) u 1:5 w l lw 2 dt 2 lc i notitle
unset multiplot
EOF
gnuplot "$TMP/plot.gp"
echo "wrote manual/figures/ch03_close_fit_deck_sections.png"
