#!/usr/bin/env bash
# End-to-end checks of `spatial-sketch history DOC [--list | --checkout NODE |
# --name NODE NAME | --compact WHAT]`: a document with two alternatives made
# by `edit` scripts (an undo, then a new command), listed, named, checked out
# by name and number (checked with `info`), and clear errors for bad input; a
# document of version 1 (JSON) is migrated to a database when it is changed;
# compacted before a named step (a refusal first, when it would drop the
# current step), backed up, and still undoable to the empty document.
# Usage: history_cli_test.sh SPATIAL_SKETCH WORK_DIR
set -u
sketch="$1"; work="$2"
rm -rf "$work"; mkdir -p "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
doc="$work/car.ssk"

# Two alternatives from one base layer: a "roof" layer, undone, then a "door" layer.
cat >"$work/make.json" <<'EOF'
[{"command": "layer.create", "params": {"name": "body"}},
 {"command": "layer.create", "params": {"name": "roof"}},
 {"undo": 1},
 {"command": "layer.create", "params": {"name": "door"}}]
EOF
"$sketch" edit "$doc" --commands "$work/make.json" >"$work/out.txt" 2>&1 || fail "edit: $(cat "$work/out.txt")"

"$sketch" history "$doc" >"$work/list.txt" 2>&1 || fail "list: $(cat "$work/list.txt")"
grep -q "3 steps in the history, 2 alternatives, at step 3 (alternative 2 of 2)" "$work/list.txt" || fail "list header: $(cat "$work/list.txt")"
grep -q "^  0 (the empty document)$" "$work/list.txt" || fail "list root: $(cat "$work/list.txt")"
grep -q "^    2 layer.create  \[tip of alternative 1\]$" "$work/list.txt" || fail "list branch 1: $(cat "$work/list.txt")"
grep -q "^    3 layer.create  \[current, tip of alternative 2\]$" "$work/list.txt" || fail "list branch 2: $(cat "$work/list.txt")"
"$sketch" history "$doc" --list | cmp -s - "$work/list.txt" || fail "--list differs from the default"

# Names, by number and by name.
"$sketch" history "$doc" --name 2 "version A" >"$work/out.txt" 2>&1 || fail "name: $(cat "$work/out.txt")"
grep -q 'step 2 is named "version A"; saved' "$work/out.txt" || fail "name message: $(cat "$work/out.txt")"
"$sketch" history "$doc" --name 3 "version B" >/dev/null 2>&1 || fail "name 3"
"$sketch" info "$doc" | grep -q 'branch tip 2 (layer.create) "version A"' || fail "info has no name: $("$sketch" info "$doc")"

# Check out by name: the document is version A (roof, no door), and says so.
"$sketch" history "$doc" --checkout "version A" >"$work/out.txt" 2>&1 || fail "checkout: $(cat "$work/out.txt")"
grep -q "at step 2 (alternative 1 of 2: version A); saved" "$work/out.txt" || fail "checkout message: $(cat "$work/out.txt")"
"$sketch" info "$doc" >"$work/info.txt"
grep -q "roof" "$work/info.txt" && ! grep -q "door" "$work/info.txt" && grep -q "at step 2" "$work/info.txt" ||
  fail "version A not checked out: $(cat "$work/info.txt")"
"$sketch" history "$doc" | grep -q '2 layer.create "version A"  \[current, tip of alternative 1: version A\]' ||
  fail "list after checkout: $("$sketch" history "$doc")"
# By number, back to version B.
"$sketch" history "$doc" --checkout 3 >/dev/null 2>&1 || fail "checkout 3"
"$sketch" info "$doc" >"$work/info.txt"
grep -q "door" "$work/info.txt" && ! grep -q "roof" "$work/info.txt" || fail "version B not checked out: $(cat "$work/info.txt")"
"$sketch" history "$doc" --checkout "version B" >"$work/out.txt" 2>&1 && grep -q "already at step 3" "$work/out.txt" ||
  fail "checkout of the current step: $(cat "$work/out.txt")"

# Bad input: a clear message, the right exit code, and the document unchanged.
cp "$doc" "$work/before.ssk"
expect() {  # expect CODE TEXT ARGS...
  local code="$1" text="$2"; shift 2
  "$sketch" history "$@" >/dev/null 2>"$work/err.txt"
  local rc=$?
  [ "$rc" -eq "$code" ] && grep -q -- "$text" "$work/err.txt" || fail "history $* gave $rc: $(cat "$work/err.txt")"
  cmp -s "$doc" "$work/before.ssk" || fail "history $* changed the document"
}
expect 1 "there is no step 9 in the history (it has steps 0 to 3)" "$doc" --checkout 9
expect 1 "no step is named 'version C'" "$doc" --checkout "version C"
expect 1 "no step is named 'version C'" "$doc" --name "version C" "x"
expect 1 "the name 'version A' is already used (by step 2)" "$doc" --name 3 "version A"
expect 1 "a name cannot be empty" "$doc" --name 3 ""
expect 1 "a name cannot be only digits" "$doc" --name 3 "12"
expect 1 "step 0 (the empty document) cannot be named" "$doc" --name 0 "start"
expect 2 "excludes" "$doc" --checkout 2 --name 3 "x"
expect 2 "excludes" "$doc" --list --checkout 2
expect 2 "At least 2 required" "$doc" --name 3
expect 2 "DOC is required"
expect 1 "cannot open" "$work/missing.ssk" --list

# An edit whose second step fails saves nothing (a script is one transaction): the tree is as it was.
"$sketch" history "$doc" >"$work/tree.before"
echo '[{"command": "layer.create", "params": {"name": "unsaved"}}, {"command": "curve.create", "params": {"points": [[0,0,0]]}}]' >"$work/half.json"
"$sketch" edit "$doc" --commands "$work/half.json" >/dev/null 2>&1 && fail "the half-bad script should fail"
"$sketch" history "$doc" | cmp -s - "$work/tree.before" || fail "a failed edit changed the tree: $("$sketch" history "$doc")"
# A step made on version B goes on from it: the name stays with the alternative.
echo '[{"command": "layer.create", "params": {"name": "later"}}]' >"$work/one.json"
"$sketch" edit "$doc" --commands "$work/one.json" >/dev/null 2>&1 || fail "a good edit"
"$sketch" history "$doc" --checkout "version A" >/dev/null 2>&1 || fail "checkout after the edit"
"$sketch" history "$doc" | grep -q "^    4 layer.create  \[tip of alternative 2: version B\]$" ||
  fail "the new step is not on version B: $("$sketch" history "$doc")"

# A document of version 1 (JSON): listed as it is, migrated when a step is named (the original kept).
"$sketch" export "$doc" --format json --out "$work/v1.ssk" >/dev/null || fail "export --format json"
"$sketch" history "$work/v1.ssk" --name 2 "first" >"$work/out.txt" 2>&1 || fail "naming on version 1: $(cat "$work/out.txt")"
grep -q "it is now a database" "$work/out.txt" && [ -s "$work/v1.ssk.v1.json" ] || fail "migration: $(cat "$work/out.txt"; ls "$work")"
"$sketch" history "$work/v1.ssk" | grep -q 'first' || fail "the name after migration: $("$sketch" history "$work/v1.ssk")"

# --compact. The tree now: 1 body, 2 roof "version A" (current), 3 door "version B", 4 later (on B).
# Compacting before version B would drop the current step: refused, nothing changed, no backup.
cp "$doc" "$work/before.ssk"
"$sketch" history "$doc" --compact "before:version B" >/dev/null 2>"$work/err.txt" &&
  fail "compacting away the current step should be refused"
grep -q "would drop the current step 2" "$work/err.txt" && grep -q -- "--checkout 3" "$work/err.txt" &&
  grep -q "nothing was changed" "$work/err.txt" || fail "compact refusal: $(cat "$work/err.txt")"
cmp -s "$doc" "$work/before.ssk" || fail "a refused compaction changed the document"
[ ! -e "$doc.bak1" ] || fail "a refused compaction made a backup"
expect 2 "before:NODE" "$doc" --compact everything
expect 1 "no step is named 'version C'" "$doc" --compact "before:version C"
expect 2 "excludes" "$doc" --compact all --checkout 2
# On version B's tip, compacted before version B: steps 1 and 3 become one, version A goes.
"$sketch" history "$doc" --checkout 4 >/dev/null 2>&1 || fail "checkout 4"
"$sketch" history "$doc" --compact "before:version B" >"$work/out.txt" 2>&1 || fail "compact: $(cat "$work/out.txt")"
grep -q "compacted before step 3 \"version B\"" "$work/out.txt" &&
  grep -q "the 2 steps from the empty document to step 3 are now step 1, history.compacted" "$work/out.txt" &&
  grep -q "dropped 1 step on 1 alternative that does not pass through step 3: version A (tip at step 2)" "$work/out.txt" &&
  grep -q 'names gone with their steps: "version A" (step 2)' "$work/out.txt" &&
  grep -q '^    3 -> 1 history.compacted "version B"$' "$work/out.txt" &&
  grep -q '^    4 -> 2 layer.create  \[current, tip of alternative 1: version B\]$' "$work/out.txt" &&
  grep -q "4 steps -> 2 (2 fewer), 2 alternatives -> 1; [0-9]* -> [0-9]* bytes; the previous file is kept as $doc.bak1; saved" \
    "$work/out.txt" || fail "compact message: $(cat "$work/out.txt")"
"$sketch" history "$doc.bak1" | grep -q "4 steps in the history, 2 alternatives" || fail "the backup: $("$sketch" history "$doc.bak1")"
"$sketch" history "$doc" | grep -q "2 steps in the history, 1 alternative, at step 2" || fail "after compact: $("$sketch" history "$doc")"
"$sketch" info "$doc" >"$work/info.txt"
grep -q "body" "$work/info.txt" && grep -q "door" "$work/info.txt" && grep -q "later" "$work/info.txt" &&
  ! grep -q "roof" "$work/info.txt" || fail "the document changed: $(cat "$work/info.txt")"
# Undo past the compacted step reaches the empty document; step 1 is version B as it was.
"$sketch" history "$doc" --checkout 1 >/dev/null 2>&1 || fail "checkout 1"
"$sketch" info "$doc" >"$work/info.txt"
grep -q "door" "$work/info.txt" && ! grep -q "later" "$work/info.txt" || fail "step 1: $(cat "$work/info.txt")"
"$sketch" history "$doc" --checkout 0 >/dev/null 2>&1 || fail "checkout 0"
"$sketch" info "$doc" | grep -q "door" && fail "step 0 is not empty: $("$sketch" info "$doc")"

if [ "$failures" -ne 0 ]; then echo "$failures failure(s)"; exit 1; fi
echo "history cli: all checks passed"
