#!/bin/sh
# A short run-up through `rotorsim run` as a user runs it:
#  1. 20 ms of the default run-up completes; summary.json says so; run.h5 is read back by
#     `rotorsim render` (ring speed figure);
#  2. the same input gives the same timeseries.csv, byte for byte (17 significant digits);
#  3. a run stopped at 10 ms and continued with --resume to 20 ms equals the uninterrupted run;
#  4. 200 ms of run-up go through `rotorsim analyze`: a complete analysis.json and figures;
#  5. Ctrl-C (SIGINT) stops a run with exit code 130, status "interrupted" and a readable file;
#     SIGTERM the same way with exit code 143.
#   run_checks.sh ROTORSIM CONFIG_WITH_5MS_CHECKPOINTS WORKDIR
set -e
rs="$1"; cfg="$2"; w="$3"
rm -rf "$w"; mkdir -p "$w"
"$rs" run "$cfg" --duration 0.02 --out "$w/a" --quiet
grep -q '"status": "complete"' "$w/a/summary.json" || { echo "run a not complete"; cat "$w/a/summary.json"; exit 1; }
# The numerics it ran with, defaults resolved, and the films' cost counters.
for key in '"settings"' '"inner_grid": "64x16"' '"outer_grid": "32x8"' '"relative_tolerance": 0.01' \
           '"film_time_scheme": "backward-euler"' '"film_jacobian": "exact"' '"jacobian_reuse": 1' '"newton_iterations_per_film_solve"' \
           '"film_solves_per_step"'; do
  grep -q "$key" "$w/a/summary.json" || { echo "summary.json lacks $key"; cat "$w/a/summary.json"; exit 1; }
done
rows=$(wc -l < "$w/a/timeseries.csv")
[ "$rows" -eq 202 ] || { echo "timeseries.csv has $rows lines, expected 1 header + 201 samples (10 kHz over 20 ms)"; exit 1; }
"$rs" render --input "$w/a/run.h5" --figure ring-speed --out "$w/ring.png" > /dev/null
[ -s "$w/ring.png" ] || { echo "render from run.h5 failed"; exit 1; }
"$rs" run "$cfg" --duration 0.02 --out "$w/b" --quiet
cmp "$w/a/timeseries.csv" "$w/b/timeseries.csv" || { echo "same input, different output"; exit 1; }
"$rs" run "$cfg" --duration 0.012 --out "$w/c" --quiet
"$rs" run "$cfg" --resume "$w/c" --duration 0.02 --quiet
cmp "$w/a/timeseries.csv" "$w/c/timeseries.csv" || { echo "resumed run differs from the uninterrupted one"; exit 1; }
time0=$(date +%s)
"$rs" run "$cfg" --duration 0.2 --out "$w/e" --quiet
echo "200 ms of run-up: $(( $(date +%s) - time0 )) s wall"
"$rs" analyze "$w/e" > "$w/analyze.log"
for key in whip_ranges_Hz whip_frequencies_Hz synchronous_resonance_Hz lubricant_fraction_min at_speed_Hz; do
  grep -q "\"$key\"" "$w/e/analysis.json" || { echo "analysis.json lacks $key"; exit 1; }
done
n=$(ls "$w/e"/*.png | wc -l)
[ "$n" -ge 5 ] || { echo "analyze wrote $n figures"; cat "$w/analyze.log"; exit 1; }
# stop_run SIGNAL EXIT_CODE STATUS DIR: a 2 s run-up stopped by SIGNAL after 6 s of wall time
# ends with EXIT_CODE and a summary.json whose status starts with STATUS.
stop_run() {
  "$rs" run "$cfg" --duration 2 --out "$4" --quiet &
  pid=$!
  sleep 6
  kill -"$1" $pid
  set +e
  wait $pid; code=$?
  set -e
  [ "$code" -eq "$2" ] || { echo "SIG$1 gave exit code $code, expected $2"; exit 1; }
  grep -q "\"status\": \"$3" "$4/summary.json" || { echo "no status '$3'"; cat "$4/summary.json"; exit 1; }
}
stop_run INT 130 "interrupted: stopped by the user" "$w/d"
"$rs" render --input "$w/d/run.h5" --figure ring-speed --out "$w/ring_d.png" > /dev/null
# SIGTERM (kill, timeout, a batch scheduler) stops it the same way, with exit code 143.
stop_run TERM 143 "interrupted: stopped by SIGTERM" "$w/t"
echo "run checks passed"
