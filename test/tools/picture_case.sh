#!/usr/bin/env bash
# Runs one olsa_reconstruct invocation with -svg / -plot and checks every file it should (not) write.
#   picture_case.sh ok   MESH REPORT SVG PLOT -- command...
#       exit 0; all four files exist; both SVGs are well-formed XML (xmllint --noout); the picture
#       has one coloured <polygon> per triangle of the report and a colour bar; with -domain hull
#       no removed triangle and no legend, else (the data domain) the legend of the kept and the
#       hatched removed triangles with their counts (and with -domain data at least one removed);
#       the plot has a curve and a log-scale y axis with decade ticks.
#   picture_case.sh fail MESH REPORT SVG PLOT -- command...
#       exit 1..127 (an error, not a crash), a one-line message, and none of the files (nor a
#       temporary <file>.tmp-*) exists afterwards.
#   picture_case.sh help - - - - -- command...     -h lists -svg and -plot with their defaults.
# Use "-" for a file the command does not name.
set -u
mode=$1
files=("$2" "$3" "$4" "$5")
shift 5
if [ "${1:-}" = "--" ]; then shift; fi
report=${files[1]} svg=${files[2]} plot=${files[3]}

problem() {
  echo "picture_case.sh: FAILED: $*" >&2
  exit 1
}
for f in "${files[@]}"; do
  if [ "$f" != "-" ]; then rm -f -- "$f" "$f".tmp-* 2>/dev/null; fi
done
echo "+ $*"
log=$("$@" 2>&1)
rc=$?
printf '%s\n' "$log"
echo "exit status: $rc"
for f in "${files[@]}"; do
  [ "$f" = "-" ] && continue
  leftovers=$(ls -d -- "$f".tmp-* 2>/dev/null || true)
  [ -z "$leftovers" ] || problem "temporary file left behind: $leftovers"
done

case "$mode" in
  ok)
    [ "$rc" -eq 0 ] || problem "expected exit status 0, got $rc"
    for f in "${files[@]}"; do
      [ "$f" = "-" ] || [ -s "$f" ] || problem "expected the file $f"
    done
    command -v xmllint >/dev/null || problem "xmllint is missing (scripts/setup.sh installs libxml2-utils)"
    if [ "$svg" != "-" ]; then
      xmllint --noout "$svg" || problem "$svg is not well-formed XML"
      polygons=$(grep -c '<polygon points=' "$svg")
      removed=$(grep -c '<polygon class="removed"' "$svg")
      triangles=$(sed -n 's/^  "triangles": *\([0-9]*\).*/\1/p' "$report" | head -n 1)
      [ -n "$triangles" ] || problem "no triangle count in $report"
      [ "$polygons" -eq "$triangles" ] || problem "$svg has $polygons kept polygons for $triangles triangles"
      if printf '%s\n' "$*" | grep -q -- '-domain hull'; then
        [ "$removed" -eq 0 ] || problem "$svg draws $removed removed triangles with the hull domain"
        ! grep -q 'surface-legend' "$svg" || problem "$svg has a data domain legend with the hull domain"
      else
        grep -q 'class="surface-legend"' "$svg" || problem "$svg has no legend of kept and removed triangles"
        grep -q ">kept (output): $triangles<" "$svg" || problem "$svg's legend does not count $triangles kept triangles"
        grep -q ">removed: $removed<" "$svg" || problem "$svg's legend does not count $removed removed triangles"
        if printf '%s\n' "$*" | grep -q -- '-domain data'; then
          [ "$removed" -gt 0 ] || problem "$svg draws no removed triangle of the data domain"
        fi
      fi
      echo "picture_case.sh: $polygons kept and $removed removed triangles drawn"
      grep -q 'class="colorbar"' "$svg" || problem "$svg has no colour bar"
      grep -q 'linearGradient id="viridis"' "$svg" || problem "$svg has no colour map gradient"
      grep -q 'class="points"' "$svg" || problem "$svg draws no points"
      grep -q 'class="title"' "$svg" || problem "$svg has no title"
      size=$(wc -c <"$svg")
      [ "$size" -lt 8000000 ] || problem "$svg is $size bytes (expected a few MB at most)"
    fi
    if [ "$plot" != "-" ]; then
      xmllint --noout "$plot" || problem "$plot is not well-formed XML"
      grep -q '<polyline class="series"' "$plot" || problem "$plot has no curve"
      grep -q 'log scale' "$plot" || problem "$plot has no log-scale axis label"
      grep -q 'class="xlabel"' "$plot" || problem "$plot has no x axis label"
      grep -q '<tspan dy="-6" font-size="10">-1</tspan>' "$plot" || problem "$plot has no decade tick 10^-1"
    fi
    ;;
  fail)
    [ "$rc" -ne 0 ] || problem "expected a non-zero exit status"
    [ "$rc" -lt 128 ] || problem "exit status $rc: the tool crashed instead of reporting an error"
    [ -n "$log" ] || problem "a failure must print a message"
    for f in "${files[@]}"; do
      [ "$f" = "-" ] || [ ! -e "$f" ] || problem "$f must not exist after a failure"
    done
    ;;
  help)
    [ "$rc" -eq 0 ] || problem "expected exit status 0, got $rc"
    for option in -svg -plot; do
      printf '%s\n' "$log" | grep -- "^  $option " | grep -q "default" || problem "-h does not list $option with its default"
    done
    ;;
  *) problem "unknown mode $mode" ;;
esac
echo "picture_case.sh: ok ($mode)"
