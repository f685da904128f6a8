#!/usr/bin/env bash
# End-to-end checks of the command-line programs: help, version, exit codes,
# and the smoke run's outputs.
# Usage: cli_test.sh SPATIAL_SKETCH SPATIAL_CALIB WORK_DIR
set -u
sketch="$1"; calib="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

expect_exit() {  # expect_exit CODE DESCRIPTION -- command...
  local want="$1" what="$2"; shift 3
  "$@" >"$work/out.txt" 2>"$work/err.txt"
  local got=$?
  [ "$got" -eq "$want" ] || fail "$what: exit $got, expected $want; stderr: $(head -c 400 "$work/err.txt")"
}

expect_exit 0 "sketch --help" -- "$sketch" --help
grep -q "smoke" "$work/out.txt" || fail "sketch --help does not list the smoke subcommand"
expect_exit 0 "sketch --version" -- "$sketch" --version
grep -Eq "^spatial-sketch [0-9]+\.[0-9]+\.[0-9]+$" "$work/out.txt" || fail "sketch --version printed: $(cat "$work/out.txt")"
expect_exit 2 "sketch with no command" -- "$sketch"
expect_exit 2 "sketch unknown command" -- "$sketch" frobnicate
expect_exit 2 "sketch unknown option" -- "$sketch" --frobnicate
grep -q "error" "$work/err.txt" || fail "unknown option gives no error message"
expect_exit 2 "smoke with a bad value" -- "$sketch" smoke --frames -3
grep -q -- "--frames" "$work/err.txt" || fail "bad --frames value: message does not name the option: $(cat "$work/err.txt")"
expect_exit 0 "smoke --help" -- "$sketch" smoke --help
grep -q -- "--dump-frame-graph" "$work/out.txt" || fail "smoke --help does not document --dump-frame-graph"

expect_exit 0 "calib --help" -- "$calib" --help
expect_exit 0 "calib --version" -- "$calib" --version
grep -Eq "^spatial-calib [0-9]+\.[0-9]+\.[0-9]+$" "$work/out.txt" || fail "calib --version printed: $(cat "$work/out.txt")"
expect_exit 2 "calib unknown command" -- "$calib" frobnicate

expect_exit 0 "smoke run" -- "$sketch" smoke --frames 200 --dump-frame-graph "$work/g.dot" --timings "$work/t.json"
grep -q "pen_trail.spawn" "$work/g.dot" || fail "DOT dump lacks the example tool's system"
grep -q "cluster_" "$work/g.dot" || fail "DOT dump has no phase clusters"
grep -q '"frames": 200' "$work/t.json" || fail "timings JSON does not count 200 frames"
grep -q "entities:" "$work/out.txt" || fail "smoke run printed no entity count"
expect_exit 1 "smoke run with an unwritable DOT path" -- "$sketch" smoke --frames 2 --dump-frame-graph /nonexistent/dir/g.dot
grep -q "/nonexistent/dir/g.dot" "$work/err.txt" || fail "unwritable path not named in the message"

# run --record refuses to replace its inputs, before any window opens.
printf 't,sensor,x,y,z,qw,qx,qy,qz,buttons\n0,pen,1,2,3,1,0,0,0,0\n' >"$work/t.csv"
cp "$work/t.csv" "$work/t_copy.csv"
expect_exit 2 "run --record over its replayed trace" -- "$sketch" run --tracker "replay:$work/t.csv" \
  --record "$work/t.csv" --open "$work/doc.ssk"
grep -q "is the replayed trace" "$work/err.txt" || fail "run --record over the trace: $(cat "$work/err.txt")"
cmp -s "$work/t.csv" "$work/t_copy.csv" || fail "run --record over the trace changed it"
expect_exit 2 "run --record over its document" -- "$sketch" run --open "$work/doc.ssk" --record "$work/doc.ssk"
grep -q "is the document" "$work/err.txt" || fail "run --record over the document: $(cat "$work/err.txt")"

if [ "$failures" -eq 0 ]; then echo "cli: all checks passed"; else echo "cli: $failures check(s) failed"; exit 1; fi
