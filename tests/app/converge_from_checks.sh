#!/bin/sh
# rotorsim converge --from: a window of a recorded run starts from the run's state at T0
# (core/runup/RecordedState.h) and the run's own config; bad input is one line and exit 2.
# The lumped short-bearing case (assets/jeffcott_short_bearing.toml), its first 0.6 s.
#   converge_from_checks.sh ROTORSIM CONFIG WORKDIR
set -e
rs="$1"; cfg="$2"; w="$3"
rm -rf "$w"; mkdir -p "$w"
"$rs" run "$cfg" --duration 0.6 --out "$w/run" --quiet
"$rs" converge --from "$w/run" --window 0.5:0.55 --levels 2 --refine time --quiet --out "$w/conv" > "$w/conv.txt"
grep -q '"from": ".*run/run.h5"' "$w/conv/converge.json" || { echo "converge.json does not name the run it started from"; exit 1; }
grep -q "run-up to T0" "$w/conv.txt" && { echo "a run-up to T0 was made although the state was recorded"; exit 1; }
test -s "$w/conv/converge.png" || { echo "no converge.png"; exit 1; }
expect() {  # expect PATTERN ARGS...: exit 2 and PATTERN on stderr
  pattern="$1"; shift
  set +e; "$rs" "$@" > "$w/out.txt" 2> "$w/err.txt"; code=$?; set -e
  [ "$code" = 2 ] || { echo "exit $code instead of 2: $*"; cat "$w/err.txt"; exit 1; }
  grep -q -- "$pattern" "$w/err.txt" || { echo "no '$pattern' in: $(cat "$w/err.txt")"; exit 1; }
}
expect "T0 must be one of .*sample instants" converge --from "$w/run" --window 0.50001:0.55 --out "$w/bad"
expect "give one" converge "$cfg" --from "$w/run" --window 0.5:0.55 --out "$w/bad"
expect "no_such_run" converge --from "$w/no_such_run" --window 0.5:0.55 --out "$w/bad"
echo "converge --from: the recorded state at T0 is used, bad input refused"
