#!/usr/bin/env bash
# End-to-end checks of `spatial-sketch nurbs eval`: exact output on a known
# input, and a clear message with exit code 1 for each kind of bad input.
# Usage: nurbs_eval_test.sh SPATIAL_SKETCH DATA_DIR WORK_DIR
set -u
sketch="$1"; data="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# Good input: a rational quarter circle and a bilinear patch.
"$sketch" nurbs eval "$data/circle_and_bilinear.json" >"$work/out.json" 2>"$work/err.txt"
rc=$?
[ "$rc" -eq 0 ] || fail "good input: exit $rc: $(cat "$work/err.txt")"
# cos(45 deg) = 0.70710678118654746 in round-trip precision: the point at u = 0.5.
grep -q '"points":\[\[1,0,0\],\[0.70710678118654746,0.70710678118654746,0\],\[0,1,0\]\]' "$work/out.json" ||
  fail "curve points not printed in round-trip precision: $(head -c 300 "$work/out.json")"
grep -q '"d1":\[\[0,1.4142135623730951,0\]' "$work/out.json" || fail "curve d1 wrong: $(head -c 300 "$work/out.json")"
grep -q '"surfaces":\[{"points":\[\[0.5,0.5,0.25\],\[1,1,1\]\],"du":\[\[1,0,0.5\],\[1,0,1\]\],"dv":\[\[0,1,0.5\],\[0,1,1\]\]}\]' "$work/out.json" ||
  fail "surface output wrong: $(cat "$work/out.json")"

# Standard input works too.
"$sketch" nurbs eval - <"$data/circle_and_bilinear.json" >"$work/stdin.json" 2>/dev/null
cmp -s "$work/out.json" "$work/stdin.json" || fail "reading from '-' gives different output"

# Bad input: message naming the item, exit code 1.
bad() {  # bad DESCRIPTION EXPECTED_MESSAGE JSON
  printf '%s' "$3" >"$work/bad.json"
  "$sketch" nurbs eval "$work/bad.json" >"$work/bad_out.txt" 2>"$work/bad_err.txt"
  local rc=$?
  [ "$rc" -eq 1 ] || fail "$1: exit $rc, expected 1"
  grep -qF -- "$2" "$work/bad_err.txt" || fail "$1: message lacks '$2': $(cat "$work/bad_err.txt")"
  [ ! -s "$work/bad_out.txt" ] || fail "$1: printed output despite the error"
}
C='"degree":2,"points":[[1,0,0],[1,1,0],[0,1,0]]'
bad "wrong knot count" "curves[0]: knots: 5 knots given, 6 expected" "{\"curves\":[{$C,\"knots\":[0,0,0,1,1],\"params\":[0]}]}"
bad "decreasing knots" "curves[0]: knots decrease at index 3 (1 then 0.5)" "{\"curves\":[{$C,\"knots\":[0,0,1,0.5,1,1],\"params\":[0]}]}"
bad "zero weight" "curves[0].weights[1] = 0 is not positive" "{\"curves\":[{$C,\"knots\":[0,0,0,1,1,1],\"weights\":[1,0,1],\"params\":[0]}]}"
bad "negative weight" "curves[0].weights[2] = -1 is not positive" "{\"curves\":[{$C,\"knots\":[0,0,0,1,1,1],\"weights\":[1,1,-1],\"params\":[0]}]}"
bad "missing weight" "curves[0].weights has 2 entries for 3 points" "{\"curves\":[{$C,\"knots\":[0,0,0,1,1,1],\"weights\":[1,1],\"params\":[0]}]}"
bad "null weight" "curves[0].weights[1] must be a number, got null" "{\"curves\":[{$C,\"knots\":[0,0,0,1,1,1],\"weights\":[1,null,1],\"params\":[0]}]}"
bad "NaN literal" "not valid JSON" "{\"curves\":[{$C,\"knots\":[0,0,0,NaN,1,1],\"params\":[0]}]}"
bad "NaN string" "curves[0].points[1][1] is not a finite number" '{"curves":[{"degree":2,"points":[[1,0,0],[1,"NaN",0],[0,1,0]],"knots":[0,0,0,1,1,1],"params":[0]}]}'
bad "parameter above the domain" "curves[0].params[1] = 1.5 is outside the domain [0, 1]" "{\"curves\":[{$C,\"knots\":[0,0,0,1,1,1],\"params\":[0,1.5]}]}"
bad "parameter below the domain" "curves[0].params[0] = -0.001 is outside the domain [0, 1]" "{\"curves\":[{$C,\"knots\":[0,0,0,1,1,1],\"params\":[-0.001]}]}"
bad "missing knots" "curves[0].knots is missing" "{\"curves\":[{$C,\"params\":[0]}]}"
bad "surface param outside" "surfaces[0].params[0][1] = 2 is outside the domain [0, 1]" \
  '{"surfaces":[{"degree_u":1,"degree_v":1,"knots_u":[0,0,1,1],"knots_v":[0,0,1,1],"points":[[[0,0,0],[0,1,0]],[[1,0,0],[1,1,1]]],"params":[[0.5,2]]}]}'
bad "ragged surface" "surfaces[0].points[1] must have 2 entries, got 1" \
  '{"surfaces":[{"degree_u":1,"degree_v":1,"knots_u":[0,0,1,1],"knots_v":[0,0,1,1],"points":[[[0,0,0],[0,1,0]],[[1,0,0]]],"params":[[0.5,0.5]]}]}'
bad "surface weight" "surfaces[0].weights[1][0] = 0 is not positive" \
  '{"surfaces":[{"degree_u":1,"degree_v":1,"knots_u":[0,0,1,1],"knots_v":[0,0,1,1],"points":[[[0,0,0],[0,1,0]],[[1,0,0],[1,1,1]]],"weights":[[1,1],[0,1]],"params":[[0.5,0.5]]}]}'
bad "second curve named" "curves[1]: knots decrease" "{\"curves\":[{$C,\"knots\":[0,0,0,1,1,1],\"params\":[0]},{$C,\"knots\":[0,0,0.5,0.2,1,1],\"params\":[0]}]}"
bad "overflowing weights" "curves[0] evaluates to values beyond the double range" \
  '{"curves":[{"degree":2,"points":[[1e300,0,0],[1,1,0],[0,1,0]],"weights":[1e300,1,1],"knots":[0,0,0,1,1,1],"params":[0.5]}]}'
"$sketch" nurbs eval "$work/does_not_exist.json" >/dev/null 2>"$work/err.txt"; [ $? -eq 1 ] || fail "missing file: exit code"

"$sketch" nurbs eval >/dev/null 2>&1; [ $? -eq 2 ] || fail "nurbs eval without FILE: expected usage exit 2"

if [ "$failures" -ne 0 ]; then echo "$failures check(s) failed"; exit 1; fi
echo "nurbs eval: all checks passed"
