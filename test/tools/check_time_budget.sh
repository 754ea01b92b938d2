#!/usr/bin/env bash
# olsa_reconstruct -seconds and the progress in a log, on the bunny scan:
#   1. -seconds 1.5: the optimize stage ends within 1.1 * 1.5 s, and the whole run within that
#      plus its other stages (load, projection, save: the report's times); the start (greedy
#      insertion, not interruptible) may take the budget's first quarter, and what it takes beyond
#      that is added (a sanitizer build's start alone is longer than 1.5 s);
#   2. the report's iterations and steps_per_level, without -seconds, give the same bytes, and
#      -quiet prints nothing on stderr;
#   3. -seconds 6 with more steps than fit (-iterations 20000000, short levels) and stderr in a file: plain
#      progress lines (step/total, E/E0, elapsed, ETA), at least one before the end and the final
#      one, no '\r'.
#   check_time_budget.sh TOOL INPUT OUTDIR
set -u
tool=$1
input=$2
out=$3
mkdir -p "$out"

problem() {
  echo "check_time_budget.sh: FAILED: $*" >&2
  exit 1
}

# The value of a top-level key of a report (numbers, true/false; the shells come after them).
key() { sed -n "s/^  \"$2\": \([^,]*\),\{0,1\}$/\1/p" "$1" | head -n 1; }
# awk does the floating-point comparisons.
holds() { awk "BEGIN { exit !($1) }"; }

budget=1.5
start=$(date +%s%N)
"$tool" "$input" "$out/budget.ply" -seconds "$budget" -no_evaluate -report "$out/budget.json" 2>"$out/budget.log" >/dev/null ||
  problem "the -seconds run failed"
wall=$(awk -v a="$start" -v b="$(date +%s%N)" 'BEGIN { print (b - a) / 1e9 }')
optimize=$(key "$out/budget.json" optimizing_seconds)
others=$(awk -v l="$(key "$out/budget.json" load_ms)" -v p="$(key "$out/budget.json" project_ms)" \
             -v s="$(key "$out/budget.json" save_ms)" 'BEGIN { print (l + p + s) / 1000 }')
start_up=$(key "$out/budget.json" init_seconds)
late=$(awk -v i="$start_up" -v b="$budget" 'BEGIN { x = i - b / 4; print (x > 0 ? x : 0) }')
echo "-seconds $budget: optimize $optimize s (its start $start_up s), other stages $others s, whole run $wall s"
holds "$optimize <= 1.1 * $budget + $late" || problem "the optimize stage took $optimize s for a budget of $budget s (start $start_up s)"
holds "$wall <= 1.1 * $budget + $late + $others" ||
  problem "the run took $wall s: over 1.1 * $budget s plus its other stages ($others s) and a late start ($late s)"
[ "$(key "$out/budget.json" seconds_budget)" = "$budget" ] || problem "the report's seconds_budget is not $budget"

steps=$(key "$out/budget.json" iterations)
per_level=$(key "$out/budget.json" steps_per_level)
echo "steps taken $steps, steps per level $per_level, planned $(key "$out/budget.json" requested_iterations)," \
     "stopped_by_time $(key "$out/budget.json" stopped_by_time)"
"$tool" "$input" "$out/again.ply" -iterations "$steps" -steps_per_temperature "$per_level" -no_evaluate -quiet \
  2>"$out/again.log" >/dev/null || problem "the rerun with -iterations $steps failed"
cmp -s "$out/budget.ply" "$out/again.ply" || problem "-iterations $steps -steps_per_temperature $per_level gives other bytes"
[ ! -s "$out/again.log" ] || problem "-quiet wrote to stderr: $(head -c 200 "$out/again.log")"

"$tool" "$input" "$out/logged.ply" -seconds 6 -iterations 20000000 -steps_per_temperature 20000 -no_evaluate 2>"$out/progress.log" >/dev/null ||
  problem "the logged run failed"
cat "$out/progress.log"
lines=$(grep -c '^annealing: step [0-9]*/[0-9]* .* elapsed .* E/E0 [0-9.]* *ETA ' "$out/progress.log")
[ "$lines" -ge 2 ] || problem "$lines progress lines in the log, expected one every 5 s and a final one"
if grep -q $'\r' "$out/progress.log"; then problem "the log holds carriage returns"; fi
echo "check_time_budget.sh: ok"
