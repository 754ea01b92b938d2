# Sourced by the benchmark scripts: their shared argument parsing and build step.
#
# bench_parse_args DEFAULT_VERTICES ARGS...: sets `vertices` (-vertices "V1 V2", else the
# default), `seed` (-seed S, else 1), `inputs` (everything after --) and `extra` (every other
# argument, passed on to olsa_reconstruct).
bench_parse_args() {
  vertices="$1"; shift
  seed=1
  extra=()
  inputs=()
  while [ $# -gt 0 ]; do
    case "$1" in
      -vertices) vertices="$2"; shift 2 ;;
      -seed) seed="$2"; shift 2 ;;
      --) shift; inputs=("$@"); break ;;
      *) extra+=("$1"); shift ;;
    esac
  done
}

# bench_build TARGET...: installs the benchmark dependencies, configures $build_dir in Release if
# it is not configured yet, and brings the targets up to date (an incremental build: a benchmark
# never measures a stale binary).
bench_build() {
  ./scripts/setup.sh --bench
  if [ ! -f "$build_dir/CMakeCache.txt" ]; then
    cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DOLSA_BUILD_TESTS=OFF >/dev/null
  fi
  cmake --build "$build_dir" -j "${OLSA_JOBS:-2}" --target "$@" >/dev/null
}
