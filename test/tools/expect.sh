#!/usr/bin/env bash
# Runs one olsa tool invocation and checks its outcome.
#   expect.sh ok   OUTPUT -- command...   exit 0, OUTPUT exists and is not empty
#   expect.sh fail OUTPUT -- command...   exit 1..127 (an error, not a crash), OUTPUT does not exist
#   expect.sh help -      -- command...   exit 0 and every option line (but -h) gives its default
#   expect.sh MODE OUTPUT --message TEXT -- command...   also: the output of the command contains TEXT
# In every mode no temporary file OUTPUT.tmp-* may remain.
set -u
mode=$1
output=$2
shift 2
message=""
if [ "${1:-}" = "--message" ]; then
  message=$2
  shift 2
fi
if [ "${1:-}" = "--" ]; then shift; fi

problem() {
  echo "expect.sh: FAILED: $*" >&2
  exit 1
}

if [ "$output" != "-" ]; then
  rm -f -- "$output" "$output".tmp-* 2>/dev/null
fi
echo "+ $*"
log=$("$@" 2>&1)
rc=$?
printf '%s\n' "$log"
echo "exit status: $rc"

if [ "$output" != "-" ]; then
  leftovers=$(ls -d -- "$output".tmp-* 2>/dev/null || true)
  [ -z "$leftovers" ] || problem "temporary file left behind: $leftovers"
fi

case "$mode" in
  ok)
    [ "$rc" -eq 0 ] || problem "expected exit status 0, got $rc"
    [ -s "$output" ] || problem "expected output file $output"
    ;;
  fail)
    [ "$rc" -ne 0 ] || problem "expected a non-zero exit status"
    [ "$rc" -lt 128 ] || problem "exit status $rc: the tool crashed instead of reporting an error"
    [ ! -e "$output" ] || problem "output file $output must not exist after a failure"
    [ -n "$log" ] || problem "a failure must print a message"
    ;;
  help)
    [ "$rc" -eq 0 ] || problem "expected exit status 0, got $rc"
    # Every option line but -h's own gives its default.
    options=$(printf '%s\n' "$log" | grep -E '^  -[a-z]' | grep -v -E '^  -h ' || true)
    [ -n "$options" ] || problem "-h lists no option"
    while IFS= read -r line; do
      printf '%s\n' "$line" | grep -q "default" || problem "-h does not give the default of: $line"
    done <<< "$options"
    printf '%s\n' "$log" | grep -q -E '^  -quiet' || problem "-h does not list -quiet"
    
    ;;
  *)
    problem "unknown mode $mode"
    ;;
esac
if [ -n "$message" ]; then
  printf '%s\n' "$log" | grep -qF -- "$message" || problem "the output does not say: $message"
fi
echo "expect.sh: ok ($mode)"
