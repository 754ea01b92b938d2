#!/usr/bin/env bash
# Writes a synthetic airborne survey as tiles of text (x y z, metres, UTM-like coordinates): a
# grid of COLUMNS x ROWS tiles of 1 km^2 from (east 500,000 m, north 4,000,000 m), N points in
# each, uniform over its tile, on the relief of scripts/synthetic_terrain.sh continued over the
# whole survey (hills, a ridge, a 12 m block per tile) with 0.1 m of uniform noise. Tile (c, r)
# goes to OUT/tile_<c>_<r>.xyz. Deterministic for the same arguments (and the same awk).
# Usage: scripts/synthetic_survey.sh COLUMNS ROWS N OUT [seed]
set -euo pipefail
if [ $# -lt 4 ]; then
  echo "usage: $0 COLUMNS ROWS N OUT [seed]" >&2
  exit 2
fi
columns="$1"
rows="$2"
n="$3"
out="$4"
seed="${5:-1}"
for value in "$columns" "$rows" "$n" "$seed"; do
  case "$value" in '' | *[!0-9]*) echo "$0: COLUMNS, ROWS, N and seed must be whole numbers, got '$value'" >&2; exit 2 ;; esac
done
mkdir -p "$out"
for ((r = 0; r < rows; ++r)); do
  for ((c = 0; c < columns; ++c)); do
    file="$out/tile_${c}_${r}.xyz"
    tmp="$file.tmp.$$"
    trap 'rm -f "$tmp"' EXIT
    awk -v n="$n" -v seed="$((seed * 1000003 + r * 1009 + c))" -v c="$c" -v r="$r" 'BEGIN {
      srand(seed);
      for (i = 0; i < n; ++i) {
        x = 1000 * (c + rand()); y = 1000 * (r + rand());
        z = 120 + 25 * sin(x / 160) * cos(y / 210) + 8 * sin((x + y) / 55) + 30 * sin(x / 1300) * sin(y / 900);
        lx = x - 1000 * c; ly = y - 1000 * r;
        if (lx > 420 && lx < 480 && ly > 610 && ly < 700) z += 12;  # the block
        z += 0.1 * (rand() - 0.5);
        printf "%.3f %.3f %.3f\n", 500000 + x, 4000000 + y, z;
      }
    }' > "$tmp"
    mv "$tmp" "$file"
    trap - EXIT
  done
done
