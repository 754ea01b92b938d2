#!/usr/bin/env bash
# olsa_reconstruct refuses an output file that is its input, by the same path, another spelling of
# it or a symbolic link, before it writes anything: non-zero exit, a message, the input unchanged.
#   check_output_is_input.sh olsa_reconstruct cloud.ply workdir
set -u
tool=$1
cloud=$2
dir=$3
rm -rf "$dir" && mkdir -p "$dir" || exit 1
cp "$cloud" "$dir/a.ply" && ln -s a.ply "$dir/link.ply" && cp "$dir/a.ply" "$dir/original" || exit 1
cd "$dir" || exit 1
check() {
  echo "+ $tool $*"
  log=$("$tool" "$@" -vertices 20 -iterations 200 2>&1)
  rc=$?
  printf '%s\n' "$log"
  [ "$rc" -ne 0 ] && [ "$rc" -lt 128 ] || { echo "FAILED: exit status $rc"; exit 1; }
  printf '%s\n' "$log" | grep -q "writing it would destroy the input" || { echo "FAILED: no message"; exit 1; }
  cmp -s a.ply original || { echo "FAILED: the input changed"; exit 1; }
  [ -z "$(ls -A | grep -v -e '^a.ply$' -e '^link.ply$' -e '^original$')" ] || { echo "FAILED: files written: $(ls)"; exit 1; }
}
check a.ply a.ply
check a.ply ./a.ply
check a.ply "$PWD/../$(basename "$PWD")/a.ply"
check link.ply a.ply
check a.ply out.ply -report a.ply
check a.ply out.ply -svg ./link.ply
echo "check_output_is_input: ok"
