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
grep -q "^o surface_[0-9]" "$work/car.obj" && grep -q "^f " "$work/car.obj" && grep -q "^l " "$work/car.obj" || fail "OBJ content"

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
# A script is one transaction: a good step before a failing one is not saved either.
echo '[{"command": "layer.create", "params": {"name": "roof"}}, {"command": "curve.create", "params": {"points": [[0,0,0]]}}]' >"$work/half.json"
"$sketch" edit "$doc" --commands "$work/half.json" >/dev/null 2>"$work/err.txt"
[ $? -eq 1 ] && grep -q "nothing of the script was saved" "$work/err.txt" || fail "half a script: $(cat "$work/err.txt")"
"$sketch" info "$doc" | grep -q "roof" && fail "half a script was saved"
"$sketch" edit "$work/new.ssk" --commands "$work/half.json" >/dev/null 2>&1
[ -e "$work/new.ssk" ] && fail "a failed script on a new document left a file"
echo '[]' >"$work/nothing.json"
"$sketch" export "$doc" --format stl --out "$work/x.stl" >/dev/null 2>&1
[ $? -eq 2 ] || fail "unknown format should be a usage error"

# The document is a database that every edit goes into whole; its readable form is export --format json.
[ "$(head -c 15 "$doc")" = "SQLite format 3" ] || fail "the document is not a database"
"$sketch" export "$doc" --format json --out "$work/car.json" >/dev/null || fail "export --format json"
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert len(d['history']['nodes']) == 6, d['history']" \
  "$work/car.json" || fail "the readable form"
# A document of version 1 (that JSON) opens with edit: migrated, the original kept.
cp "$work/car.json" "$work/old.ssk"
"$sketch" edit "$work/old.ssk" --commands "$work/nothing.json" >"$work/out.txt" 2>&1 || fail "edit on version 1: $(cat "$work/out.txt")"
grep -q "it is now a database (the original is kept as $work/old.ssk.v1.json)" "$work/out.txt" || fail "migration message: $(cat "$work/out.txt")"
cmp -s "$work/car.json" "$work/old.ssk.v1.json" || fail "the original was not kept as it was"
"$sketch" info "$work/old.ssk" | grep -q "history: 6 commands, at step 6, 2 branch tips" || fail "the migrated history: $("$sketch" info "$work/old.ssk")"

# 19.3: no output may replace the document or its companions.
cp "$doc" "$work/before.ssk"
for out in "$doc" "$doc.journal" "$doc.bak1" "$doc-wal" "$doc.v1.json"; do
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
# The commands and their parameters: listed from the schemas, and a typo refused by name.
"$sketch" commands >"$work/commands.txt" 2>&1 || fail "commands failed"
grep -q "^stroke.draw$" "$work/commands.txt" && grep -q "tolerance_mm .*a number in \[0.001, 100\]" "$work/commands.txt" ||
  fail "commands listing: $(head -20 "$work/commands.txt")"
"$sketch" commands curve.move_point --json >"$work/commands.json" 2>&1 || fail "commands --json failed"
python3 -c "import json,sys; c=json.load(open(sys.argv[1]))['commands'][0]; assert c['id']=='curve.move_point'; assert c['parameters']['required']==['curve','index','position'], c" "$work/commands.json" ||
  fail "commands --json: $(cat "$work/commands.json")"
"$sketch" commands curve.nope >/dev/null 2>"$work/err.txt"
[ $? -eq 1 ] && grep -q "there is no command 'curve.nope'" "$work/err.txt" || fail "unknown command: $(cat "$work/err.txt")"
echo '[{"command": "curve.create", "params": {"points": [[0,0,0],[10,0,0]], "colur": [1,0,0,1]}}]' >"$work/typo.json"
"$sketch" edit "$doc" --commands "$work/typo.json" >/dev/null 2>"$work/err.txt"
[ $? -eq 1 ] && grep -q "unknown parameter 'colur' (it takes: points, degree, colour, width_mm, layer)" "$work/err.txt" ||
  fail "a parameter typo: $(cat "$work/err.txt")"
cmp -s "$doc" "$work/before.ssk" || fail "a refused typo changed the document"

echo "document commands: all checks passed"
