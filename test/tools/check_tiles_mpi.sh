#!/usr/bin/env bash
# check_tiles_mpi.sh OLSA_TILES OLSA_TILES_MPI MPIEXEC SURVEY_SCRIPT WORKDIR
# olsa_tiles_mpi on 1, 2 and 4 ranks writes the bytes of the threaded olsa_tiles on a synthetic 4 x 4
# survey (the index but for its timings and the merged mesh's path), also when each rank writes
# its own tiles (no -merged); a tile that fails on the last rank is named by the first, and
# nothing is left behind.
set -euo pipefail
tool=$1
tool_mpi=$2
mpiexec=$3
survey=$4
work=$5
flags=(-np 2)
# Open MPI refuses more ranks than cores and running as root (CI) unless told.
if "$mpiexec" --allow-run-as-root --version 2>&1 | grep -q -i -E "open ?mpi|openrte"; then flags+=(--oversubscribe --allow-run-as-root); fi
rm -rf "$work"
mkdir -p "$work"
"$survey" 4 4 3000 "$work/survey"
common=(-tile_size 1000 -vertices_per_tile 120 -iterations 20000 -quiet)
"$tool" "$work/survey" "$work/threads" "${common[@]}" -threads 2 -merged "$work/threads/merged.ply"
strip() { grep -v -E '"(seconds|merged)"' "$1"; }
for ranks in 1 2 4; do  # 4: a row of tiles a rank, which holds only the strips of its own and the next rows
  one=(-np "$ranks" "${flags[@]:2}")
  "$mpiexec" "${one[@]}" "$tool_mpi" "$work/survey" "$work/ranks$ranks" "${common[@]}" -threads 1 -merged "$work/ranks$ranks/merged.ply"
  count=0
  for f in "$work"/threads/*.ply; do
    cmp "$f" "$work/ranks$ranks/$(basename "$f")"
    count=$((count + 1))
  done
  [ "$count" -eq 17 ] || { echo "expected 16 tiles and the merged mesh, got $count files" >&2; exit 1; }
  diff <(strip "$work/threads/index.json") <(strip "$work/ranks$ranks/index.json")
done

# Without -merged every rank writes its own tiles and rank 0 holds no mesh: the same tile files,
# the merged count from the tiles' counts, the seams not checked (null).
"$mpiexec" -np 2 "${flags[@]:2}" "$tool_mpi" "$work/survey" "$work/own" "${common[@]}" -threads 1
for f in "$work"/threads/tile_*.ply; do cmp "$f" "$work/own/$(basename "$f")"; done
grep -q "$(grep '"merged_vertices"' "$work/threads/index.json")" "$work/own/index.json"
grep -q '"seam_edges_open": null,' "$work/own/index.json"

# Tile (3, 3), the 16th, is the second rank's: too few points for its budget.
cp -r "$work/survey" "$work/sparse"
head -n 10 "$work/survey/tile_3_3.xyz" > "$work/sparse/tile_3_3.xyz"
set +e
log=$("$mpiexec" "${flags[@]}" "$tool_mpi" "$work/sparse" "$work/failed" -tile_size 1000 -vertices_per_tile 120 -iterations 2000 \
  -min_points 3 -quiet 2>&1)
rc=$?
set -e
echo "$log"
[ "$rc" -ne 0 ] || { echo "expected an error exit" >&2; exit 1; }
echo "$log" | grep -q "tile (3, 3)" || { echo "the error does not name tile (3, 3)" >&2; exit 1; }
[ ! -e "$work/failed" ] || { echo "output left behind: $(ls "$work/failed")" >&2; exit 1; }
echo "check_tiles_mpi: all checks passed"
