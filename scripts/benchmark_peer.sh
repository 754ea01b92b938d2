#!/usr/bin/env bash
# Both directions of the distance, olsa against the range-grid peer, on the Stanford range scans.
# For every scan and vertex count it runs
#   peer: bench/olsa_peer_grid_collapse (the scanner's range grid meshed, 2x2 cells, no edge over
#         5x the median, then CGAL edge collapse with Lindstrom-Turk cost and placement, the
#         placement refusing to flip a face normal, to exactly V)
#   olsa: olsa_reconstruct with default options and -seed 1 (each seed of OLSA_SEEDS if set)
# evaluates each mesh with olsa_evaluate and prints one Markdown table: cloud->mesh RMS,
# mesh->cloud RMS and max, two-sided RMS = sqrt((c2m^2 + m2c^2) / 2), all in % of the cloud's
# bounding-box diagonal, the cloud's median nearest-neighbour spacing in % of the diagonal, the
# vertex count of the written mesh and the seconds the method took.
#
# Usage: scripts/benchmark_peer.sh [V ...]      (default: 400 1000)
# Environment: OLSA_DATA_DIR (default ../shared/data from the project root), OLSA_BUILD_DIR
# (default build-rel; configured in Release if new, always brought up to date), OLSA_PEER_ARGS
# (extra peer options, e.g. -plain), OLSA_SEEDS (olsa seeds, default "1"; the peer has none).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
build_dir="${OLSA_BUILD_DIR:-build-rel}"
data="${OLSA_DATA_DIR:-$root/../shared/data}"
vertices=("$@")
if [ ${#vertices[@]} -eq 0 ]; then vertices=(400 1000); fi
for n in "${vertices[@]}" ${OLSA_SEEDS:-1}; do
  case "$n" in ''|*[!0-9]*) echo "benchmark_peer: '$n' is not a number (vertex count or seed)" >&2; exit 2 ;; esac
done
scans=(bun045.ply top2.ply dragonStandRight_48.ply happyStandRight_264.ply)
for scan in "${scans[@]}"; do
  [ -f "$data/$scan" ] || { echo "benchmark_peer: $data/$scan not found (set OLSA_DATA_DIR)" >&2; exit 1; }
done

. scripts/bench_common.sh
bench_build olsa_reconstruct olsa_evaluate olsa_cloud_spacing
# The peer exists only where CGAL was found; a build directory configured before setup.sh
# installed it is configured again.
if ! cmake --build "$build_dir" -j "${OLSA_JOBS:-2}" --target olsa_peer_grid_collapse >/dev/null 2>&1; then
  cmake -S . -B "$build_dir" >/dev/null
  cmake --build "$build_dir" -j "${OLSA_JOBS:-2}" --target olsa_peer_grid_collapse >/dev/null
fi
peer="$build_dir/bench/olsa_peer_grid_collapse"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# evaluate SCAN MESH: olsa_evaluate's report in $work/e.json.
evaluate() { "$build_dir/tools/olsa_evaluate" "$1" "$2" -quiet -report "$work/e.json" >/dev/null; }
e() { jq -r "$1" "$work/e.json"; }

# row SCAN V METHOD SECONDS SPACING: one table row from $work/e.json.
row() {
  awk -v scan="$1" -v V="$2" -v method="$3" -v s="$4" -v sp="$5" -v diag="$(e .cloud_diagonal)" \
      -v c2m="$(e .rms_3d)" -v m2c="$(e '.rms_mesh_to_cloud // .mesh_to_cloud_rms')" \
      -v m2cmax="$(e '.max_mesh_to_cloud // .mesh_to_cloud_max')" -v nv="$(e .vertices)" 'BEGIN {
    c = 100 * c2m / diag; m = 100 * m2c / diag;
    printf "| %s | %d | %s | %.3f | %.3f | %.2f | %.3f | %.3f | %d | %.1f |\n",
           scan, V, method, c, m, 100 * m2cmax / diag, sqrt((c * c + m * m) / 2), 100 * sp / diag, nv, s }'
}

echo "| scan | V | method | cloud->mesh RMS % | mesh->cloud RMS % | mesh->cloud max % | two-sided RMS % | median spacing % | vertices | seconds |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for scan in "${scans[@]}"; do
  cloud="$data/$scan"
  spacing="$("$build_dir/bench/olsa_cloud_spacing" "$cloud" | awk '$1 == "median_spacing" { print $2 }')"
  for V in "${vertices[@]}"; do
    # shellcheck disable=SC2086  # OLSA_PEER_ARGS is a list of options
    "$peer" "$cloud" "$V" "$work/peer.ply" ${OLSA_PEER_ARGS:-} >"$work/peer.log"
    evaluate "$cloud" "$work/peer.ply"
    row "${scan%.ply}" "$V" "grid + CGAL edge collapse" "$(awk '$1 == "seconds" { print $2 }' "$work/peer.log")" "$spacing"

    for seed in ${OLSA_SEEDS:-1}; do
      "$build_dir/tools/olsa_reconstruct" "$cloud" "$work/olsa.ply" -vertices "$V" -seed "$seed" -quiet -report "$work/r.json" >/dev/null
      evaluate "$cloud" "$work/olsa.ply"
      row "${scan%.ply}" "$V" "olsa (default, -seed $seed)" "$(jq -r .seconds "$work/r.json")" "$spacing"
    done
  done
done
