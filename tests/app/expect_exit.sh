#!/bin/sh
# Runs a command and checks its exit code and, optionally, that its output
# (stdout + stderr) matches a grep -E pattern and has exactly one line on stderr.
#   expect_exit.sh CODE PATTERN -- COMMAND ARGS...
want="$1"; pattern="$2"; shift 2; [ "$1" = "--" ] && shift
out=$("$@" 2>/tmp/expect_exit_err.$$); code=$?
err=$(cat /tmp/expect_exit_err.$$); rm -f /tmp/expect_exit_err.$$
if [ "$code" != "$want" ]; then
  echo "exit code $code, expected $want"; echo "stdout: $out"; echo "stderr: $err"; exit 1
fi
if [ -n "$pattern" ] && ! printf '%s\n%s\n' "$out" "$err" | grep -Eq -- "$pattern"; then
  echo "output does not match /$pattern/"; echo "stdout: $out"; echo "stderr: $err"; exit 1
fi
if [ "$want" = "2" ] && [ "$(printf '%s\n' "$err" | grep -c .)" != "1" ]; then
  echo "bad input must give exactly one line on stderr, got:"; echo "$err"; exit 1
fi
exit 0
