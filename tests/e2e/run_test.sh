#!/usr/bin/env bash
# End-to-end checks of `spatial-sketch run` under Xvfb: the desktop mode
# starts, draws frames and quits cleanly with no validation message; scripted
# input (a replayed session trace) builds the document in the window; the
# document and its log are written; bad arguments are named.
# Usage: run_test.sh SPATIAL_SKETCH SOURCE_DIR WORK_DIR
set -u
sketch="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"; cd "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
xrun() { xvfb-run -a -s "-screen 0 1280x1024x24" "$@"; }

xrun "$sketch" run --frames 20 --validation --open desk.ssk --size 320x180 >desk.txt 2>&1 || fail "desktop run: $(cat desk.txt)"
grep -q "ran 20 frames; saved desk.ssk" desk.txt || fail "desktop summary: $(cat desk.txt)"
[ -s desk.ssk ] || fail "desk.ssk not saved"
grep -q "quit after 20 frames" desk.ssk.log || fail "log: $(cat desk.ssk.log 2>/dev/null)"
"$sketch" info desk.ssk >/dev/null 2>&1 || fail "the saved document does not load"

python3 "$src/scripts/make_session_trace.py" session.csv
xrun "$sketch" run --tracker replay-fast:session.csv --frames 4000 --validation --open wall.ssk --size 320x120 \
  --stereo side-by-side --record wall_input.csv >wall.txt 2>&1 || fail "scripted run: $(cat wall.txt)"
# What the run recorded replays headless to the same design.
"$sketch" replay wall_input.csv --fast --out wall_replay --size 64x32 >rec.txt 2>&1 || fail "replaying the record: $(cat rec.txt)"
[ "$("$sketch" info wall.ssk | grep objects)" = "$("$sketch" info wall_replay/document.ssk | grep objects)" ] \
  || fail "the recorded input gives another design: $("$sketch" info wall_replay/document.ssk | grep objects)"
"$sketch" info wall.ssk >info.txt 2>&1 || fail "wall.ssk does not load"
grep -q "curve 2" info.txt && grep -q "surface 1" info.txt && grep -q "ribbon 1" info.txt \
  || fail "the scripted session's document: $(cat info.txt)"
# Opening it again continues from the saved state.
xrun "$sketch" run --frames 5 --open wall.ssk --size 320x180 >again.txt 2>&1 || fail "reopen: $(cat again.txt)"
"$sketch" info wall.ssk | grep -q "surface 1" || fail "reopening lost work"

# A crash (kill -9 mid-session) loses nothing: every command is in the database when it is
# made, so the next run opens with every committed step, and asks nothing.
nodes() { { [ -s "$1" ] && sqlite3 -readonly "$1" "SELECT count(*) FROM nodes" 2>/dev/null; } || echo 0; }
xrun "$sketch" run --tracker replay:session.csv --open crash.ssk --size 320x120 --autosave-s 0 >crash.txt 2>&1 &
waited=0
while [ "$waited" -lt 60 ] && ! [ "$(nodes crash.ssk)" -ge 3 ]; do sleep 0.5; waited=$((waited + 1)); done
pkill -9 -f "^$sketch run --tracker replay:session.csv --open crash.ssk" || true
wait
committed=$(nodes crash.ssk)
[ "$committed" -ge 3 ] || fail "no steps in the database before the crash: $(cat crash.txt)"
xrun "$sketch" run --frames 5 --open crash.ssk --size 320x180 </dev/null >recover.txt 2>&1 || fail "the run after the crash: $(cat recover.txt)"
grep -qi "recover" recover.txt && fail "nothing to recover after a crash, yet: $(cat recover.txt)"
[ "$(nodes crash.ssk)" -ge "$committed" ] || fail "the crash lost committed steps: $(nodes crash.ssk) < $committed"
"$sketch" info crash.ssk | grep -q "stroke 1" || fail "the work before the crash: $("$sketch" info crash.ssk)"
[ -s crash.ssk.bak1 ] || fail "no backup at the end of the session: $(ls crash.ssk*)"

# A document of version 1 (JSON, with its whole history) opens: it becomes a database, the original is kept.
"$sketch" export wall.ssk --format json --out v1.ssk >/dev/null || fail "export --format json"
"$sketch" info v1.ssk >v1_before.txt 2>&1 || fail "info on a version 1 document: $(cat v1_before.txt)"
xrun "$sketch" run --frames 5 --open v1.ssk --size 320x180 >v1.txt 2>&1 || fail "run on a version 1 document: $(cat v1.txt)"
[ "$(head -c 15 v1.ssk)" = "SQLite format 3" ] || fail "v1.ssk was not migrated"
cmp -s <(grep -v "^v1\|^format" v1_before.txt) <("$sketch" info v1.ssk | grep -v "^v1\|^format") \
  || fail "the migrated document differs: $(cat v1_before.txt; "$sketch" info v1.ssk)"
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d['format']=='spatial-sketch-document'" v1.ssk.v1.json \
  || fail "the original was not kept as v1.ssk.v1.json: $(ls v1.ssk*)"
grep -q "is now a database; the original is kept as v1.ssk.v1.json" v1.ssk.log || fail "the migration was not logged"

# A known structure from --guide is imported once per document (reopening does not add it again).
for i in 1 2; do
  xrun "$sketch" run --frames 5 --open guides.ssk --size 320x180 --guide "$src/assets/guides/occupant_package.obj" \
    --guide-scale 0.2 >guide$i.txt 2>&1 || fail "run --guide: $(cat guide$i.txt)"
done
"$sketch" info guides.ssk | grep -q "guide 1," || fail "the --guide structure: $("$sketch" info guides.ssk)"

"$sketch" run --stereo 3d >bad.txt 2>&1; code=$?
[ "$code" -eq 2 ] && grep -q "unknown stereo output '3d'" bad.txt || fail "bad --stereo: $code $(cat bad.txt)"
"$sketch" run --tracker bogus >bad.txt 2>&1; code=$?
[ "$code" -eq 2 ] || fail "bad --tracker: $code $(cat bad.txt)"
"$sketch" run --size 10x10 >bad.txt 2>&1; code=$?
[ "$code" -eq 2 ] && grep -q "size '10x10'" bad.txt || fail "bad --size: $code $(cat bad.txt)"

if [ "$failures" -ne 0 ]; then echo "$failures failure(s)"; exit 1; fi
echo "run: all checks passed"
