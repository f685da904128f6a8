#!/usr/bin/env bash
# End-to-end checks of `spatial-sketch gesture`: generated traces (classic and
# widened generators) classified as their label, gesture-eval's tables, malformed files and traces without a drag reported per
# file, exit code 1 after all files.
# Usage: gesture_cli_test.sh SPATIAL_SKETCH WORK_DIR
set -u
sketch="$1"; work="$2"
rm -rf "$work"; mkdir -p "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

"$sketch" gesture-generate --generator classic --out "$work/traces" --users 4 --per-class 3 --seed 99 >/dev/null ||
  fail "gesture-generate failed"
"$sketch" gesture "$work"/traces/*.csv >"$work/out.txt" 2>"$work/err.txt"
rc=$?
[ "$rc" -eq 0 ] || fail "classifying good traces: exit $rc: $(cat "$work/err.txt")"
[ "$(wc -l <"$work/out.txt")" -eq 36 ] || fail "expected 36 lines, got $(wc -l <"$work/out.txt")"
wrong=0
while IFS=$'\t' read -r file label; do
  want="$(basename "$file" | cut -d_ -f1)"
  [ "$label" = "$want" ] || wrong=$((wrong + 1))
done <"$work/out.txt"
[ "$wrong" -le 1 ] || fail "$wrong of 36 generated drags misclassified"

# The widened generator's held-out users: 14 families each.
"$sketch" gesture-generate --generator wide --split held-out --out "$work/wide" --users 3 --per-family 1 >/dev/null ||
  fail "gesture-generate --generator wide failed"
"$sketch" gesture "$work"/wide/*.csv >"$work/wide.txt" 2>&1 || fail "classifying wide traces: $(cat "$work/wide.txt")"
[ "$(wc -l <"$work/wide.txt")" -eq 42 ] || fail "expected 42 wide traces, got $(wc -l <"$work/wide.txt")"
wrong=0
while IFS=$'\t' read -r file label; do
  want="$(basename "$file" | cut -d_ -f1)"
  [ "$label" = "$want" ] || wrong=$((wrong + 1))
done <"$work/wide.txt"
[ "$wrong" -le 1 ] || fail "$wrong of 42 wide generated drags misclassified"

# gesture-eval: every generator and split, a table per family.
"$sketch" gesture-eval --generator independent --split held-out --users 3 --per-family 1 >"$work/eval.txt" 2>&1 ||
  fail "gesture-eval failed: $(cat "$work/eval.txt")"
grep -q "^independent generator, held-out users" "$work/eval.txt" || fail "gesture-eval header: $(head -2 "$work/eval.txt")"
grep -q "^| spline drifting shake | delete | 3 |" "$work/eval.txt" || fail "gesture-eval family table: $(cat "$work/eval.txt")"
grep -q "^accuracy " "$work/eval.txt" || fail "gesture-eval summary"
"$sketch" gesture-eval --generator wide --split nowhere >/dev/null 2>&1 && fail "gesture-eval accepted --split nowhere"

printf 't,sensor,x,y,z,qw,qx,qy,qz,buttons\n0,pen,1,2,3,1,0,0,0,0\n0.01,pen,1,2,3,1,0,0,0,0\n' >"$work/nodrag.csv"
printf 't,sensor,x,y,z,qw,qx,qy,qz,buttons\n0,pen,1,2,3,1,0,0,0,1\n0.01,pen,1,two,3,1,0,0,0,1\n' >"$work/bad.csv"
"$sketch" gesture "$work/traces/move_0000_000.csv" "$work/nodrag.csv" "$work/bad.csv" "$work/missing.csv" >"$work/out2.txt" 2>&1
rc=$?
[ "$rc" -eq 1 ] || fail "bad files: exit $rc, expected 1"
grep -q "^$work/traces/move_0000_000.csv	move$" "$work/out2.txt" || fail "the good file is not classified first: $(cat "$work/out2.txt")"
grep -q "^$work/nodrag.csv	error: no pen drag" "$work/out2.txt" || fail "no-drag message: $(cat "$work/out2.txt")"
grep -q "^$work/bad.csv	error: line 3: y is not a number ('two')" "$work/out2.txt" || fail "malformed-line message: $(cat "$work/out2.txt")"
grep -q "^$work/missing.csv	error: cannot open" "$work/out2.txt" || fail "missing-file message: $(cat "$work/out2.txt")"

# The replay command runs the whole chain on a trace and can record it.
"$sketch" replay "$work/traces/copy_0000_001.csv" --fast --record "$work/rec.csv" >"$work/replay.txt" 2>&1 ||
  fail "replay failed: $(cat "$work/replay.txt")"
grep -q "drag .*: copy" "$work/replay.txt" || fail "replay did not classify the drag as a copy: $(cat "$work/replay.txt")"
grep -q "^# frame: screen" "$work/rec.csv" || fail "the recording lost the screen-frame marker"
"$sketch" replay "$work/rec.csv" --fast >"$work/replay2.txt" 2>&1 || fail "replaying the recording failed"
[ "$(grep drag "$work/replay.txt")" = "$(grep drag "$work/replay2.txt")" ] || fail "the recording does not replay to the same result"
"$sketch" replay "$work/bad.csv" >"$work/replay3.txt" 2>&1
[ $? -eq 1 ] || fail "replay of a malformed trace: expected exit 1"
grep -q "bad.csv:3: y is not a number" "$work/replay3.txt" || fail "replay error message: $(cat "$work/replay3.txt")"

if [ "$failures" -ne 0 ]; then echo "$failures check(s) failed"; exit 1; fi
echo "gesture: all checks passed"
