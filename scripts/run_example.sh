#!/usr/bin/env bash
# Sets up the dependencies, builds olsa and all its tools (Release) into build/, and runs the main
# job on a real scan shipped in share/. Usage: ./scripts/run_example.sh
# Environment: OLSA_BUILD_DIR (default build), OLSA_JOBS (default 2).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
build_dir="${OLSA_BUILD_DIR:-build}"
jobs="${OLSA_JOBS:-2}"

setup() {
  ./scripts/setup.sh
}

build() {
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DOLSA_BUILD_TESTS=OFF -DOLSA_BUILD_BENCHMARKS=OFF -DOLSA_BUILD_TOOLS=ON >"$build_dir/configure.log" 2>&1 ||
    { cat "$build_dir/configure.log" >&2; exit 1; }
  # Every tool (olsa_reconstruct, olsa_evaluate, olsa_triangulate): the README's next lines use them.
  cmake --build "$build_dir" -j "$jobs"
}

# The main job: the optimal linear spline approximation (400 vertices) of the Stanford bunny range
# scan, with its JSON report. Prints the tool's summary (the stage timings stay in the log) and
# the report.
main_job() {
  local input="share/bun045.ply"
  local output="$build_dir/bun045_olsa.ply"
  local report="$build_dir/bun045_report.json"
  local log="$build_dir/bun045_olsa.log"
  if ! "$build_dir/tools/olsa_reconstruct" "$input" "$output" -vertices 400 -report "$report" >"$log" 2>&1; then
    cat "$log" >&2
    echo "run_example: olsa_reconstruct failed (log: $log)" >&2
    exit 1
  fi
  # The summary starts at the line "olsa_reconstruct: ...".
  sed -n '/^olsa_reconstruct:/,$p' "$log"
  echo "$report:"
  cat "$report"
}

mkdir -p "$build_dir"
setup
build
main_job
