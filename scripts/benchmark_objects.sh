#!/usr/bin/env bash
# Runs olsa_reconstruct -cuts auto on whole objects and olsa_evaluate on the result; prints a table:
#   cloud, V, the split used (halfspaces or patches; with -cuts auto the one it kept), cuts, shells,
#   triangles, 3D RMS (and % of the bounding-box diagonal), 3D max,
#   mesh->cloud RMS and max, boundary edges, non-manifold edges / vertices, components, the share
#   of the area facing like the cloud's own normals (clouds that carry normals; "-" otherwise),
#   seconds, peak memory.
#
# Usage: scripts/benchmark_objects.sh [-vertices "2000"] [-seed S] [-cuts auto|halfspaces|patches] [extra olsa_reconstruct options]
#        [-- cloud ...]
# Clouds default to the synthetic sphere (test/data) and the full objects in ../shared/data.
# Environment: OLSA_BUILD_DIR (default build-rel; configured in Release if new, always brought up
# to date).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
build_dir="${OLSA_BUILD_DIR:-build-rel}"
. scripts/bench_common.sh
cuts=auto
args=()
while [ $# -gt 0 ]; do
  case "$1" in
    -cuts) cuts="$2"; shift 2 ;;
    --) args+=("$@"); break ;;
    *) args+=("$1"); shift ;;
  esac
done
bench_parse_args "2000" "${args[@]}"
clouds=("${inputs[@]}")
if [ ${#inputs[@]} -eq 0 ]; then
  data="$root/../shared/data"
  clouds=("$root/test/data/sphere_3000.xyz" "$data/chef.pcd" "$data/dragon_vrip_res3.ply")
fi

bench_build olsa_reconstruct olsa_evaluate
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

printf "%-24s %5s %-10s %4s %6s %9s %22s %10s %21s %8s %7s %5s %7s %8s %7s\n" cloud V split cuts shells triangles \
  "3D_RMS (% diag)" 3D_max "mesh->cloud RMS/max" boundary nm_e/v comps outward seconds peak_MB
for cloud in "${clouds[@]}"; do
  name="$(basename "$cloud")"
  for V in $vertices; do
    /usr/bin/time -f "%M" -o "$work/rss" "$build_dir/tools/olsa_reconstruct" "$cloud" "$work/mesh.ply" -cuts "$cuts" \
      -vertices "$V" -seed "$seed" "${extra[@]}" -quiet -report "$work/r.json" >/dev/null
    "$build_dir/tools/olsa_evaluate" "$cloud" "$work/mesh.ply" -quiet -report "$work/e.json" >/dev/null
    diag=$(jq -r '.cloud_diagonal' "$work/e.json")
    r() { jq -r ".$1" "$work/r.json"; }
    e() { jq -r ".$1" "$work/e.json"; }
    awk -v n="$name" -v V="$V" -v sp="$(jq -r '.split' "$work/r.json")" -v cuts="$(jq -r '.cuts | length' "$work/r.json")" -v shells="$(jq -r '.shells | length' "$work/r.json")" \
        -v tri="$(r triangles)" -v rms="$(e rms_3d)" -v mx="$(e max_3d)" -v diag="$diag" \
        -v mrms="$(e mesh_to_cloud_rms)" -v mmax="$(e mesh_to_cloud_max)" -v b="$(r boundary_edges)" \
        -v nme="$(r non_manifold_edges)" -v nmv="$(r non_manifold_vertices)" -v comps="$(r components)" \
        -v s="$(r seconds)" -v rss="$(cat "$work/rss")" -v agree="$(e normal_agreement)" 'BEGIN {
      pct = diag > 0 ? sprintf("%.3f %%", 100 * rms / diag) : "?";
      out = agree >= 0 ? sprintf("%.1f %%", 100 * agree) : "-";
      printf "%-24s %5d %-10s %4d %6d %9d %11.4g (%8s) %10.4g %10.4g/%-10.4g %8d %3d/%-3d %5d %7s %8.2f %7.1f\n",
             n, V, sp, cuts, shells, tri, rms, pct, mx, mrms, mmax, b, nme, nmv, comps, out, s, rss / 1024 }'
  done
done
