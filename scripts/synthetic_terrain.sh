#!/usr/bin/env bash
# Writes a synthetic airborne tile as text (x y z, metres, UTM-like coordinates): N points with x
# and y uniform over 1 km^2 (east 500,000 m, north 4,000,000 m), a smooth relief of hills, a 12 m
# block (a building) and 0.1 m of uniform noise. Deterministic for a given N and seed.
# Usage: scripts/synthetic_terrain.sh N out.xyz [seed]
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 N out.xyz [seed]" >&2
  exit 2
fi
n="$1"
out="$2"
seed="${3:-1}"
case "$n" in '' | *[!0-9]*) echo "$0: N must be a positive integer, got '$n'" >&2; exit 2 ;; esac
case "$seed" in '' | *[!0-9]*) echo "$0: seed must be a non-negative integer, got '$seed'" >&2; exit 2 ;; esac
tmp="$out.tmp.$$"
trap 'rm -f "$tmp"' EXIT
awk -v n="$n" -v seed="$seed" 'BEGIN {
  srand(seed);
  for (i = 0; i < n; ++i) {
    x = 1000 * rand(); y = 1000 * rand();
    z = 120 + 25 * sin(x / 160) * cos(y / 210) + 8 * sin((x + y) / 55) + 0.00004 * (x - 400) * (x - 400);
    if (x > 420 && x < 480 && y > 610 && y < 700) z += 12;  # the block
    z += 0.1 * (rand() - 0.5);
    printf "%.3f %.3f %.3f\n", 500000 + x, 4000000 + y, z;
  }
}' > "$tmp"
mv "$tmp" "$out"
trap - EXIT
