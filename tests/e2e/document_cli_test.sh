#!/usr/bin/env bash
# End-to-end checks of the document commands: edit (apply commands and save),
# info, export to IGES and OBJ, and clear errors for bad input.
# Usage: document_cli_test.sh SPATIAL_SKETCH DATA_DIR WORK_DIR
set -u
sketch="$1"; data="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
doc="$work/car.ssk"

"$sketch" edit "$doc" --commands "$data/session.json" >"$work/edit.txt" 2>&1 || fail "edit failed: $(cat "$work/edit.txt")"
grep -q "5 objects, 6 commands" "$work/edit.txt" || fail "edit summary: $(cat "$work/edit.txt")"
"$sketch" info "$doc" >"$work/info.txt" 2>&1 || fail "info failed"
grep -q "body" "$work/info.txt" && grep -q "glass.*active" "$work/info.txt" || fail "info layers: $(cat "$work/info.txt")"
grep -q "history: 6 commands, at step 6, 2 branch tips" "$work/info.txt" || fail "info history: $(cat "$work/info.txt")"
grep -q "curve 2, layer 2, surface 1" "$work/info.txt" || fail "info counts: $(cat "$work/info.txt")"

"$sketch" export "$doc" --format iges --out "$work/car.igs" >/dev/null 2>&1 || fail "IGES export failed"
awk 'length($0) != 80 { bad = 1 } END { exit bad }' "$work/car.igs" || fail "IGES lines are not all 80 columns"
grep -q "T      1$" "$work/car.igs" || fail "IGES has no terminate section"
[ "$(grep -c '^     126' "$work/car.igs")" -eq 4 ] || fail "expected 2 curve entities (2 DE lines each)"
[ "$(grep -c '^     128' "$work/car.igs")" -eq 2 ] || fail "expected 1 surface entity"
"$sketch" export "$doc" --format obj --out "$work/car.obj" >/dev/null 2>&1 || fail "OBJ export failed"
grep -q "^o surface_4" "$work/car.obj" && grep -q "^f " "$work/car.obj" && grep -q "^l " "$work/car.obj" || fail "OBJ content"

"$sketch" export "$doc" --format gltf --out "$work/car.gltf" >/dev/null 2>&1 || fail "glTF export failed"
grep -q '"asset"' "$work/car.gltf" && grep -q '"version": "2.0"' "$work/car.gltf" || fail "glTF asset header"

# Bad input.
"$sketch" export "$work/missing.ssk" --format iges --out "$work/x.igs" >/dev/null 2>"$work/err.txt"
[ $? -eq 1 ] && grep -q "cannot open" "$work/err.txt" || fail "missing document: $(cat "$work/err.txt")"
echo '{"format": "something else"}' >"$work/other.json"
"$sketch" info "$work/other.json" >/dev/null 2>"$work/err.txt"
[ $? -eq 1 ] && grep -q "not a Spatial Sketch document" "$work/err.txt" || fail "foreign file: $(cat "$work/err.txt")"
echo '[{"command": "curve.create", "params": {"points": [[0,0,0]]}}]' >"$work/bad.json"
cp "$doc" "$work/before.ssk"
"$sketch" edit "$doc" --commands "$work/bad.json" >/dev/null 2>"$work/err.txt"
[ $? -eq 1 ] && grep -q "step 0: curve.create: interpolate: needs at least 2 points" "$work/err.txt" || fail "bad command: $(cat "$work/err.txt")"
cmp -s "$doc" "$work/before.ssk" || fail "a failed edit changed the document"
# The failed run's good steps wait in the journal; the next edit recovers them.
echo '[{"command": "layer.create", "params": {"name": "roof"}}, {"command": "curve.create", "params": {"points": [[0,0,0]]}}]' >"$work/half.json"
"$sketch" edit "$doc" --commands "$work/half.json" >/dev/null 2>&1
"$sketch" info "$doc" | grep -q "unsaved work from a crash" || fail "info does not mention the journal"
echo '[]' >"$work/nothing.json"
"$sketch" edit "$doc" --commands "$work/nothing.json" >"$work/recover.txt" 2>&1 || fail "recovery run failed: $(cat "$work/recover.txt")"
grep -q "recovered 1 unsaved step" "$work/recover.txt" || fail "recovery message: $(cat "$work/recover.txt")"
"$sketch" info "$doc" | grep -q "roof" || fail "the recovered layer is missing"
"$sketch" export "$doc" --format stl --out "$work/x.stl" >/dev/null 2>&1
[ $? -eq 2 ] || fail "unknown format should be a usage error"

if [ "$failures" -ne 0 ]; then echo "$failures check(s) failed"; exit 1; fi
echo "document commands: all checks passed"
