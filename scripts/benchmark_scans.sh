#!/usr/bin/env bash
# Runs olsa_reconstruct on real scans and prints a table:
#   scan, V, E/E_random, E/E_greedy, RMS, max, steps/s, seconds, peak memory.
# E_random: the paper's initial configuration (hull + random data sites, Delaunay, data heights).
# E_greedy: max-error greedy insertion (Garland-Heckbert) with least-squares heights.
# Both baselines are olsa_reconstruct runs with -iterations 0.
#
# Usage: scripts/benchmark_scans.sh [-vertices "400 1000"] [-seed S] [extra olsa_reconstruct options] [-- scan ...]
# Scans default to the height-field scans in ../shared/data (range scans and airborne LiDAR).
# Environment: OLSA_BUILD_DIR (default build-rel; configured in Release if new, always brought up
# to date).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
build_dir="${OLSA_BUILD_DIR:-build-rel}"
. scripts/bench_common.sh
bench_parse_args "400 1000" "$@"
scans=("${inputs[@]}")
if [ ${#inputs[@]} -eq 0 ]; then
  data="$root/../shared/data"
  scans=("$data/bun045.ply" "$data/top2.ply" "$data/dragonStandRight_48.ply" "$data/happyStandRight_264.ply"
         "$data/samp11.txt" "$data/samp54.txt" "$data/FSite8_red1-utm.pcd")
fi

bench_build olsa_reconstruct
tool="$build_dir/tools/olsa_reconstruct"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# run NAME ARGS...: runs the tool quietly; leaves report $work/NAME.json and peak RSS in $work/NAME.rss (KiB).
run() {
  local name="$1"; shift
  /usr/bin/time -f "%M" -o "$work/$name.rss" "$tool" "$@" -quiet -report "$work/$name.json" >/dev/null
}
field() { jq -r ".$2" "$work/$1.json"; }

printf "%-28s %6s %9s %9s %11s %11s %9s %8s %8s\n" scan V E/E_rand E/E_greedy RMS max steps/s seconds peak_MB
for scan in "${scans[@]}"; do
  name="$(basename "$scan")"
  for V in $vertices; do
    run rand "$scan" "$work/rand.ply" -vertices "$V" -seed "$seed" -iterations 0 -init random -heights data
    run greedy "$scan" "$work/greedy.ply" -vertices "$V" -seed "$seed" -iterations 0 -init greedy_max -heights lsq
    run olsa "$scan" "$work/olsa.ply" -vertices "$V" -seed "$seed" "${extra[@]}"
    e=$(field olsa final_error); er=$(field rand final_error); eg=$(field greedy final_error)
    awk -v n="$name" -v V="$V" -v e="$e" -v er="$er" -v eg="$eg" -v rms="$(field olsa final_rms)" \
        -v mx="$(field olsa final_max)" -v sps="$(field olsa iterations_per_second)" -v s="$(field olsa seconds)" \
        -v rss="$(cat "$work/olsa.rss")" \
      'BEGIN { printf "%-28s %6d %9.3f %9.3f %11.4g %11.4g %9.0f %8.2f %8.1f\n", n, V, e/er, e/eg, rms, mx, sps, s, rss/1024 }'
  done
done
