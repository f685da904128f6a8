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
[ $? -eq 1 ] && grep -q "step 1: curve.create: interpolate: needs at least 2 points" "$work/err.txt" || fail "bad command: $(cat "$work/err.txt")"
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

# Issue 19.1: a crash's recovered work survives an edit that fails after the
# recovery, and the next edit gets both the crash's steps and the good ones.
echo '[{"command": "layer.create", "params": {"name": "crash-work"}}, {"command": "curve.create", "params": {"points": [[0,0,0]]}}]' >"$work/crash.json"
"$sketch" edit "$doc" --commands "$work/crash.json" >/dev/null 2>&1   # the "crash": step 2 fails, step 1 is journalled
echo '[{"command": "layer.create", "params": {"name": "after-crash"}}, {"comand": "typo"}]' >"$work/typo.json"
"$sketch" edit "$doc" --commands "$work/typo.json" >/dev/null 2>"$work/err.txt"
[ $? -eq 1 ] && grep -q "step 2: unknown field \"comand\"" "$work/err.txt" || fail "a typo in the script: $(cat "$work/err.txt")"
echo '[{"command": "layer.create", "params": {"name": "after-crash"}}, {"command": "curve.create", "params": {"points": [[0,0,0]]}}]' >"$work/fails.json"
"$sketch" edit "$doc" --commands "$work/fails.json" >"$work/out.txt" 2>"$work/err.txt"
[ $? -eq 1 ] && grep -q "recovered 1 unsaved step" "$work/out.txt" && grep -q "kept in" "$work/err.txt" || fail "failing edit after recovery: $(cat "$work/out.txt" "$work/err.txt")"
"$sketch" edit "$doc" --commands "$work/nothing.json" >"$work/recover.txt" 2>&1 || fail "second recovery failed: $(cat "$work/recover.txt")"
grep -q "recovered 2 unsaved step" "$work/recover.txt" || fail "second recovery: $(cat "$work/recover.txt")"
"$sketch" info "$doc" >"$work/info.txt"
grep -q "crash-work" "$work/info.txt" && grep -q "after-crash" "$work/info.txt" || fail "recovered work lost: $(cat "$work/info.txt")"

# 19.2 / 17: a journal damaged in the middle stops edit with its line number,
# and --discard-journal (which edit now has) sets it aside.
echo '[{"command": "layer.create", "params": {"name": "a"}}, {"command": "layer.create", "params": {"name": "b"}}, {"command": "curve.create", "params": {"points": [[0,0,0]]}}]' >"$work/crash2.json"
"$sketch" edit "$doc" --commands "$work/crash2.json" >/dev/null 2>&1   # two good records in the journal
sed -i '2s/"a"/"A"/' "$doc.journal"                                    # one byte changed in the first
"$sketch" edit "$doc" --commands "$work/nothing.json" >/dev/null 2>"$work/err.txt"
[ $? -eq 1 ] && grep -q "journal line 2 of" "$work/err.txt" && grep -q -- "--discard-journal" "$work/err.txt" || fail "damaged journal: $(cat "$work/err.txt")"
"$sketch" edit "$doc" --commands "$work/nothing.json" --discard-journal >"$work/out.txt" 2>&1 || fail "--discard-journal: $(cat "$work/out.txt")"
grep -q "set the unsaved work aside in $doc.journal.discarded" "$work/out.txt" && [ -f "$doc.journal.discarded" ] || fail "journal not set aside: $(cat "$work/out.txt")"

# 19.3: no output may replace the document or its companions.
cp "$doc" "$work/before.ssk"
for out in "$doc" "$doc.journal" "$doc.bak1"; do
  "$sketch" export "$doc" --format obj --out "$out" >/dev/null 2>"$work/err.txt"
  [ $? -eq 1 ] && grep -q "choose another output file" "$work/err.txt" || fail "export over $out: $(cat "$work/err.txt")"
done
ln -sf "$doc" "$work/alias.ssk"
"$sketch" export "$doc" --format iges --out "$work/alias.ssk" >/dev/null 2>&1 && fail "export over a link to the document"
cmp -s "$doc" "$work/before.ssk" || fail "an export replaced the document"

# 19.18: steps that are not steps.
for bad in '[{"undo": -5}]' '[{"undo": 1.5}]' '[{"undo": 1e20}]' '[{"redo": "2"}]' '[7]' '[{"command": 3}]' '[{"command": "layer.create", "params": []}]'; do
  echo "$bad" >"$work/bad_step.json"
  "$sketch" edit "$doc" --commands "$work/bad_step.json" >/dev/null 2>"$work/err.txt"
  [ $? -eq 1 ] && grep -q "step 1: .*(nothing was run)" "$work/err.txt" || fail "bad step $bad: $(cat "$work/err.txt")"
done
cmp -s "$doc" "$work/before.ssk" || fail "a refused script changed the document"
# 19.8: a 100,000-level script is refused, not a stack overflow.
python3 -c "print('[' * 100000 + ']' * 100000)" >"$work/deep.json"
"$sketch" edit "$doc" --commands "$work/deep.json" >/dev/null 2>"$work/err.txt"
[ $? -eq 1 ] && grep -q "deeper than 64 levels" "$work/err.txt" || fail "deep script: $(cat "$work/err.txt")"

if [ "$failures" -ne 0 ]; then echo "$failures check(s) failed"; exit 1; fi
echo "document commands: all checks passed"
