#!/usr/bin/env bash
# Tiled surveys (olsa_tiles_mpi): scaling over points and ranks, the cost of the seams against one
# field, and the shared airborne clouds cut into 2 x 2 tiles. Prints markdown tables.
#   scripts/benchmark_tiles.sh BUILD_DIR WORK_DIR [scaling|seams|shared|all]
# BUILD_DIR holds tools/olsa_tiles_mpi and tools/olsa_reconstruct (a Release build); WORK_DIR
# receives the synthetic surveys (scripts/synthetic_survey.sh: 8 x 8 tiles of 312,500 points,
# 20M points, about 1 GB of text; and 4 x 4 tiles of 125,000) and the outputs. Needs GNU time
# (scripts/setup.sh --bench) and Open MPI's mpirun.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="$(cd "$1" && pwd)"
work="$2"
what="${3:-all}"
tiles="$build/tools/olsa_tiles_mpi"
reconstruct="$build/tools/olsa_reconstruct"
data="$here/../../shared/data"
[ -d "$data" ] || data="$here/../share"
mkdir -p "$work"
flags=(--oversubscribe)
[ "$(id -u)" -eq 0 ] && flags+=(--allow-run-as-root)
# Per tile: 5,000 vertices and a fixed step count, so time per point compares across sizes.
per_tile=(-tile_size 1000 -vertices_per_tile 5000 -iterations 300000 -threads 1)

[ -d "$work/s8x8" ] || "$here/synthetic_survey.sh" 8 8 312500 "$work/s8x8"
[ -d "$work/s2m" ] || "$here/synthetic_survey.sh" 4 4 125000 "$work/s2m"

# The vertical RMS over every point of a tiled run, from its index.
tiled_rms() {
  awk '/"points": /{gsub(/[,"]/, ""); p = $2} /"final_rms": /{gsub(/,/, ""); s += $2 * $2 * p; n += p}
       END {printf "%.6g", sqrt(s / n)}' "$1"
}
# A top-level number of an index or report (the last key of that name: the tiles' own come first).
json_number() { grep "\"$2\":" "$1" | tail -n 1 | sed -E 's/.*: ([-0-9.e+]+|null).*/\1/'; }

# One run on R ranks: wall seconds and the largest peak resident size of a rank.
run_ranks() {
  local ranks=$1 out=$2
  shift 2
  rm -rf "$out"
  local start end
  start=$(date +%s.%N)
  mpirun "${flags[@]}" -np "$ranks" /usr/bin/time -f "rank_peak_kb %M" "$tiles" "$@" "$out" "${per_tile[@]}" -quiet \
    2> "$out.time"
  end=$(date +%s.%N)
  local peak
  peak=$(awk '/rank_peak_kb/ {if ($2 > m) m = $2} END {print m}' "$out.time")
  echo "$(echo "$end - $start" | bc) $peak"
}

scaling() {
  echo "| points | tiles | ranks | seconds | seconds per 1M points | peak MB per rank | open seam edges | vertical RMS |"
  echo "|---|---|---|---|---|---|---|---|"
  for size in 5 10 20; do
    case $size in
      5) files=("$work"/s8x8/tile_[0-3]_[0-3].xyz) ;;
      10) files=("$work"/s8x8/tile_[0-7]_[0-3].xyz) ;;
      20) files=("$work"/s8x8/tile_*.xyz) ;;
    esac
    for ranks in 1 2; do
      out="$work/scaling_${size}M_$ranks"
      read -r seconds peak < <(run_ranks "$ranks" "$out" "${files[@]}")
      points=$(json_number "$out/index.json" points)
      printf "| %s | %s | %s | %.1f | %.2f | %.0f | %s | %s |\n" "$points" "${#files[@]}" "$ranks" "$seconds" \
        "$(echo "$seconds * 1000000 / $points" | bc -l)" "$(echo "$peak / 1024" | bc -l)" \
        "$(json_number "$out/index.json" seam_edges_open)" "$(tiled_rms "$out/index.json")"
    done
  done
}

# One field of the same vertex count (the merged mesh's) with as many steps as all tiles
# together, both on the hull of the data in the xy plane: "| name | V | tiled RMS | one field | ratio |".
against_one_field() {
  local name=$1 out=$2 all=$3 steps=$4
  local merged tiled single
  merged=$(json_number "$out/index.json" merged_vertices)
  tiled=$(tiled_rms "$out/index.json")
  "$reconstruct" "$all" "$out/single.ply" -vertices "$merged" -domain hull -plane 0,0,1,0 -no_evaluate -quiet \
    -report "$out/single.json" -iterations "$steps"
  single=$(json_number "$out/single.json" final_rms)
  printf "| %s | %s | %s | %s | %.3f |\n" "$name" "$merged" "$tiled" "$single" "$(echo "$tiled / $single" | bc -l)"
}

seams() {
  echo "| survey | vertices (merged) | tiled vertical RMS | one field | ratio |"
  echo "|---|---|---|---|---|"
  local out="$work/seams_2m"
  rm -rf "$out"
  mpirun "${flags[@]}" -np 2 "$tiles" "$work"/s2m/*.xyz "$out" -tile_size 1000 -vertices 20000 -iterations 600000 \
    -threads 1 -quiet
  cat "$work"/s2m/*.xyz > "$work/s2m_all.xyz"
  against_one_field "synthetic 2M, 4 x 4 tiles" "$out" "$work/s2m_all.xyz" 9600000
}

# The shared airborne clouds as 2 x 2 tiles at 1,000 vertices in all, each tile a quarter of the
# one field's automatic steps.
shared() {
  echo "| cloud | vertices (merged) | tiled vertical RMS | one field | ratio |"
  echo "|---|---|---|---|---|"
  for cloud in CSite3_orig-utm.pcd FSite8_red1-utm.pcd; do
    local out="$work/shared_${cloud%%.*}"
    rm -rf "$out"
    "$reconstruct" "$data/$cloud" "$work/auto.ply" -vertices 1000 -domain hull -plane 0,0,1,0 -no_evaluate -quiet \
      -report "$work/auto.json"
    local steps
    steps=$(json_number "$work/auto.json" iterations)
    mpirun "${flags[@]}" -np 2 "$tiles" "$data/$cloud" "$out" -grid 2x2 -vertices 1000 -iterations $((steps / 4)) -threads 1 -quiet
    against_one_field "$cloud, 2 x 2 tiles" "$out" "$data/$cloud" "$steps"
  done
}

case "$what" in
  scaling) scaling ;;
  seams) seams ;;
  shared) shared ;;
  all) scaling; echo; seams; echo; shared ;;
  *) echo "unknown part $what (scaling, seams, shared, all)" >&2; exit 2 ;;
esac
