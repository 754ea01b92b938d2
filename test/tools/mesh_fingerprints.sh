#!/usr/bin/env bash
# Runs a fixed set of olsa_reconstruct / olsa_triangulate jobs and prints the SHA-256 of every mesh
# they write, one "hash  name" line each. The set covers every mode of the pipeline: one field, a
# hierarchy, the error bound, the three automatic splits, given cuts, other planes, formats,
# heights and both domains. The jobs written before the data domain became the default run with
# -domain hull (and -plane lsq where a plane applies): the paper's behaviour, byte for byte as it
# was. test/tools/mesh_fingerprints.sha256 holds the hashes of main; the ctest
# tools.meshes_are_byte_identical compares (restructurings must keep every mesh byte for byte).
# Usage: mesh_fingerprints.sh TOOLS_DIR OUT_DIR
set -euo pipefail
tools="$1"
out="$2"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
share="$root/share"
data="$root/test/data"
mkdir -p "$out"
rm -f "$out"/fp_*

run() {
  "$@" -quiet >/dev/null || { echo "mesh_fingerprints: failed: $*" >&2; exit 1; }
}
r="$tools/olsa_reconstruct"
run "$r" "$share/bun045.ply" "$out/fp_bun045_400.ply" -vertices 400 -iterations 200000
run "$r" "$share/bun045.ply" "$out/fp_bun045_400_hull.ply" -vertices 400 -iterations 200000 -domain hull -plane lsq
run "$r" "$share/bun045.ply" "$out/fp_bun045_400_data.ply" -vertices 400 -iterations 200000 -domain data -plane lsq
run "$r" "$share/bun045.ply" "$out/fp_bun045_400_data_z.ply" -vertices 400 -iterations 200000 -domain data -plane 0,0,1,0
run "$r" "$share/bun045.ply" "$out/fp_bun045_plane.obj" -vertices 150 -iterations 60000 -plane 0,0,1,0 -domain hull
run "$r" "$share/bun0.pcd" "$out/fp_bun0_viewpoint.ply" -vertices 80 -iterations 40000 -viewpoint -ascii -domain hull
run "$r" "$share/samp54.txt" "$out/fp_samp54_levels.ply" -levels 60,120,250 -iterations 60000 -domain hull -plane lsq
run "$r" "$share/samp54.txt" "$out/fp_samp54_max_error.vtk" -max_error 1.5 -iterations 40000 -domain hull -plane lsq
run "$r" "$share/samp54.txt" "$out/fp_samp54_data_random.ply" -vertices 200 -iterations 60000 -heights data -init random -domain hull -plane lsq
run "$r" "$data/chef.pcd" "$out/fp_chef_auto.ply" -cuts auto -vertices 2000 -iterations 100000 -domain hull
run "$r" "$data/chef.pcd" "$out/fp_chef_halfspaces.ply" -cuts halfspaces -vertices 1500 -iterations 60000 -domain hull
run "$r" "$data/sphere_3000.xyz" "$out/fp_sphere_patches.ply" -cuts patches -vertices 1000 -iterations 60000 -domain hull
run "$r" "$data/sphere_3000.xyz" "$out/fp_sphere_auto_levels.ply" -cuts auto -levels 300,600 -iterations 40000 -domain hull
run "$r" "$data/sphere_3000.xyz" "$out/fp_sphere_auto_max_error.ply" -cuts auto -max_error 0.002 -iterations 30000 -domain hull
printf '0 0 1 -260\n' >"$out/fp_cut.txt"
run "$r" "$share/samp54.txt" "$out/fp_samp54_given_cut.ply" -cuts "$out/fp_cut.txt" -vertices 300 -iterations 40000 -domain hull
# The defaults (the automatic plane, the data domain for one field and for surface patches, the hull for half-space cuts).
run "$r" "$share/bun0.pcd" "$out/fp_bun0_default.ply" -vertices 100 -iterations 40000
run "$r" "$share/samp54.txt" "$out/fp_samp54_default_levels.ply" -levels 60,120,250 -iterations 60000
run "$r" "$share/samp54.txt" "$out/fp_samp54_default_max_error.ply" -max_error 1.5 -iterations 40000
run "$r" "$data/chef.pcd" "$out/fp_chef_default_auto.ply" -cuts auto -vertices 1000 -iterations 60000
t="$tools/olsa_triangulate"
run "$t" "$share/samp54.txt" "$out/fp_samp54_delaunay.ply"
run "$t" "$share/bun045.ply" "$out/fp_bun045_delaunay.obj" -plane 0,0,1,0

cd "$out"
for f in fp_*.ply fp_*.obj fp_*.vtk; do
  [ -e "$f" ] && sha256sum "$f"
done | sort -k2
