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

# A crash (kill -9 mid-session) loses nothing: the next run offers the journal back; not at a
# terminal it recovers without asking. --discard-journal sets the work aside, never deletes it.
crash() {
  xrun "$sketch" run --tracker replay:session.csv --open crash.ssk --size 320x120 --autosave-s 0 >crash.txt 2>&1 &
  local waited=0
  while [ "$waited" -lt 40 ] && ! [ "$(wc -l <crash.ssk.journal 2>/dev/null || echo 0)" -ge 3 ]; do
    sleep 0.5; waited=$((waited + 1))
  done
  pkill -9 -f "^$sketch run --tracker replay:session.csv --open crash.ssk" || true
  wait
}
crash
[ "$(wc -l <crash.ssk.journal 2>/dev/null || echo 0)" -ge 3 ] || fail "no journal after the crash: $(cat crash.txt)"
# Issue 19.1: a run that recovers and then fails (here: no display for its window)
# leaves the recovered work in the journal, for the next run.
env -u DISPLAY -u WAYLAND_DISPLAY "$sketch" run --frames 5 --open crash.ssk --size 320x180 </dev/null >nowindow.txt 2>&1 \
  && fail "a run without a display should fail: $(cat nowindow.txt)"
grep -q "recovered [1-9][0-9]* unsaved step(s)" nowindow.txt || fail "no recovery before the failure: $(cat nowindow.txt)"
xrun "$sketch" run --frames 5 --open crash.ssk --size 320x180 </dev/null >recover.txt 2>&1 || fail "recovery run: $(cat recover.txt)"
grep -q "recovered [1-9][0-9]* unsaved step(s)" recover.txt || fail "no recovery: $(cat recover.txt)"
"$sketch" info crash.ssk | grep -q "stroke 1" || fail "the recovered work was not saved: $("$sketch" info crash.ssk)"
crash
xrun "$sketch" run --frames 5 --open crash.ssk --size 320x180 --discard-journal </dev/null >discard.txt 2>&1 \
  || fail "discarding run: $(cat discard.txt)"
[ -s crash.ssk.journal.discarded ] && grep -q "set the unsaved work aside" discard.txt \
  || fail "the discarded journal was not kept aside: $(cat discard.txt)"
# At a terminal the next run asks; "n" sets the work aside too, next to (not over) the first.
crash
printf 'n\n' | xrun script -qec "$sketch run --frames 5 --open crash.ssk --size 320x180" /dev/null >ask.txt 2>&1 \
  || fail "the asking run: $(cat ask.txt)"
grep -q "Recover it? \[Y/n\]" ask.txt && [ -s crash.ssk.journal.discarded.2 ] && [ -s crash.ssk.journal.discarded ] \
  || fail "the recovery offer at a terminal: $(cat ask.txt; ls crash.ssk*)"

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
