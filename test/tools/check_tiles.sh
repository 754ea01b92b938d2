#!/usr/bin/env bash
# check_tiles.sh OLSA_TILES CHECK_TILE_SEAMS SURVEY_SCRIPT WORKDIR
# olsa_tiles on a synthetic 4 x 4 survey (scripts/synthetic_survey.sh): on 1 and 2 threads the
# same bytes in every file (the index but for its timings and the merged mesh's path), no open
# seam in the index nor in the files as check_tile_seams reads them; -vertices N gives the merged
# mesh exactly N vertices, -max_error e every tile an RMS within e; a tile that cannot be meshed
# is named, and leaves no file and no output directory behind.
set -euo pipefail
tool=$1
check=$2
survey=$3
work=$4
rm -rf "$work"
mkdir -p "$work"
"$survey" 4 4 3000 "$work/survey"
for threads in 1 2; do
  "$tool" "$work/survey" "$work/t$threads" -tile_size 1000 -vertices_per_tile 120 -iterations 20000 -threads $threads \
    -merged "$work/t$threads/merged.ply" -quiet
done
count=0
for f in "$work"/t1/*.ply; do
  cmp "$f" "$work/t2/$(basename "$f")"
  count=$((count + 1))
done
[ "$count" -eq 17 ] || { echo "expected 16 tiles and the merged mesh, got $count files" >&2; exit 1; }
strip() { grep -v -E '"(seconds|merged)"' "$1"; }
diff <(strip "$work/t1/index.json") <(strip "$work/t2/index.json")
grep -q '"seam_edges_open": 0,' "$work/t1/index.json"
grep -q '"seam_edges_non_manifold": 0,' "$work/t1/index.json"
grep -q '"meshed_tiles": 16,' "$work/t1/index.json"
[ "$(grep -c '"vertices": 120,' "$work/t1/index.json")" -eq 16 ]
"$check" "$work/t1" 500000,4000000 1000 4,4

# A total for the merged mesh: exactly that many vertices, crack-free.
"$tool" "$work/survey" "$work/total" -tile_size 1000 -vertices 1500 -iterations 20000 -merged "$work/total/merged.ply" -quiet
grep -q '"merged_vertices": 1500,' "$work/total/index.json" || { echo "the merged mesh has not 1500 vertices" >&2; exit 1; }
"$check" "$work/total" 500000,4000000 1000 4,4

# An error bound: every tile within it, crack-free.
"$tool" "$work/survey" "$work/bound" -tile_size 1000 -max_error 0.35 -iterations 20000 -merged "$work/bound/merged.ply" -quiet
awk '/"final_rms": /{gsub(/,/, ""); n++; if ($2 > 0.35) bad++} END {exit !(n == 16 && bad == 0)}' "$work/bound/index.json" ||
  { echo "a tile's RMS is above the bound -max_error 0.35" >&2; exit 1; }
"$check" "$work/bound" 500000,4000000 1000 4,4

# A tile with too few points for its budget: named, nothing left behind.
cp -r "$work/survey" "$work/sparse"
head -n 10 "$work/survey/tile_3_3.xyz" > "$work/sparse/tile_3_3.xyz"
set +e
log=$("$tool" "$work/sparse" "$work/t_sparse" -tile_size 1000 -vertices_per_tile 120 -iterations 2000 -min_points 3 2>&1)
rc=$?
set -e
echo "$log"
[ "$rc" -ne 0 ] && [ "$rc" -lt 128 ] || { echo "expected an error exit, got $rc" >&2; exit 1; }
echo "$log" | grep -q "tile (3, 3)" || { echo "the error does not name tile (3, 3)" >&2; exit 1; }
[ ! -e "$work/t_sparse" ] || { echo "output directory left behind: $(ls "$work/t_sparse")" >&2; exit 1; }

# A corrupt tile file: named, nothing written.
cp -r "$work/survey" "$work/corrupt"
echo "501200 4002300 oops" >> "$work/corrupt/tile_1_2.xyz"
set +e
log=$("$tool" "$work/corrupt" "$work/t_corrupt" -tile_size 1000 -quiet 2>&1)
rc=$?
set -e
echo "$log"
[ "$rc" -ne 0 ] && [ "$rc" -lt 128 ] || { echo "expected an error exit, got $rc" >&2; exit 1; }
echo "$log" | grep -q "tile_1_2.xyz" || { echo "the error does not name the file" >&2; exit 1; }
[ ! -e "$work/t_corrupt" ] || { echo "output directory left behind" >&2; exit 1; }
echo "check_tiles: all checks passed"
