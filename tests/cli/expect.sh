#!/usr/bin/env bash
# usage: expect.sh STATUS REGEX COMMAND...  — runs COMMAND, checks its exit
# status and that its stderr matches REGEX (one line).
set -u
export OMP_PROC_BIND=${OMP_PROC_BIND:-false}  # no Kokkos advice on stderr
want=$1 regex=$2
shift 2
err=$("$@" 2>&1 >/dev/null)
status=$?
lines=$(printf '%s\n' "$err" | grep -c . || true)
echo "exit $status, stderr: $err"
[ "$status" -eq "$want" ] || { echo "FAIL: expected exit $want"; exit 1; }
printf '%s' "$err" | grep -Eq -- "$regex" || { echo "FAIL: stderr does not match /$regex/"; exit 1; }
[ "$lines" -eq 1 ] || { echo "FAIL: expected a one-line error, got $lines lines"; exit 1; }
