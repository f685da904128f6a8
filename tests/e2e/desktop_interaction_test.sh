#!/usr/bin/env bash
# End-to-end (issue 15): what a designer trips over at the desktop, driven by
# real X input (xdotool) under Xvfb:
#   - undo, then a new line: a branch; `[` steps back to the other alternative;
#   - clicks whose press and release fall inside one frame still count (a curve
#     from fast clicks and a fast double-click);
#   - Esc cancels the curve being clicked, then the selection, and does not quit;
#   - with the wheel's pen plane 120 mm deeper, the menu and the curve under the cursor
#     still answer (picking along the eye's ray): RED, then the curve dragged down;
#   - the model lost from view (the arrow held), F frames it, Home goes back to the
#     home view (1:2 at the desktop, the car package in view);
#   - Ctrl+Q quits and saves, with the tool and mode to reopen with;
#   - a recorded session (pen and menu) replays to the same document.
# Checks the saved document and the log (every HUD message is logged too).
# Usage: desktop_interaction_test.sh SPATIAL_SKETCH WORK_DIR   (run inside xvfb-run)
set -u
sketch="$(realpath "$1")"; work="$2"
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
rm -rf "$work"; mkdir -p "$work"; cd "$work"
W=800; H=450
. "$here/desktop_lib.sh"
start_app desk.ssk

drag_mm -150 -60 50 -60 20                 # line A
key ctrl+z                                 # undone
drag_mm -150 60 50 60 20                   # line B: a second alternative
key bracketleft                            # back to the other alternative: line A
key Tab                                    # Clean Up
fast_click_at $(px -120 40); fast_click_at $(px -60 60)
key Escape                                 # cancels those two points; does not quit
kill -0 $app 2>/dev/null || { echo "FAIL: Esc quit with a curve in progress: $(cat run.txt)"; exit 1; }
fast_click_at $(px -100 -20); fast_click_at $(px -40 0)
read -r x y <<<"$(px 20 -10)"; move $x $y; sleep 0.2
xdotool click --repeat 2 --delay 60 1; sleep 0.8  # a fast double-click: the curve
move $(px -70 -6); sleep 0.2
xdotool click --repeat 12 --delay 40 5; sleep 0.5  # the wheel: the pen plane 120 mm deeper
click_at $(px icon 1 1)                    # RED, clicked with the pen at another depth
drag_mm -70 -6 -70 -46 20                  # the curve under the cursor, at another depth: moved down
key Escape                                 # deselects the dragged curve; does not quit
kill -0 $app 2>/dev/null || { echo "FAIL: Esc quit with a selection: $(cat run.txt)"; exit 1; }
xdotool keydown --window "$win" Right; sleep 3; xdotool keyup --window "$win" Right; sleep 0.8  # the model goes out of view
key f                                      # frame all
key Home                                   # reset view: 1:1, upright
quit_app; code=$?
[ "$code" -eq 0 ] || { echo "FAIL: run exited $code: $(cat run.txt)"; exit 1; }
"$sketch" info desk.ssk >info.txt 2>&1 || { echo "FAIL: desk.ssk does not load: $(cat info.txt)"; exit 1; }
cat info.txt
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
grep -q "framed the model" desk.ssk.log || fail "F did not frame the model: $(tail -5 desk.ssk.log)"
grep -qi "view reset" desk.ssk.log || fail "Home did not reset the view"
grep -qi "alternative" desk.ssk.log || fail "[ did not say which alternative it went to"
read -r _ line_a_z <<<"$(home_doc 0 -60)"
read -r first_y first_z <<<"$(home_doc -100 -20)"
"$sketch" export desk.ssk --format json --out desk.json >/dev/null || fail "export --format json desk.ssk"
python3 - desk.json "$line_a_z" "$first_y" "$first_z" $(home_matrix) <<'PY' || fail "the saved document is not what the designer made"
import json, sys
d = json.load(open(sys.argv[1]))
objs = d["document"]["objects"]
strokes = [o for o in objs if o["kind"] == "stroke"]
assert len(strokes) == 1, "one line (the other alternative's line B is not in the document): %d" % len(strokes)
zs = [s[3] for s in strokes[0]["samples"]]  # [t, x, y, z, qw, qx, qy, qz]
line_a_z, first_y, first_z = map(float, sys.argv[2:5])
assert max(abs(z - line_a_z) for z in zs) < 40, "line A is the one shown: %s" % zs[:3]
curves = [o for o in objs if o["kind"] == "curve"]
assert len(curves) == 1, "one curve from the fast clicks: %d" % len(curves)
p = curves[0]["passage"]
assert len(p) >= 3, p
assert abs(p[0][1] - first_y) < 25, "the cancelled points are not in it: %s" % p
assert p[0][2] < first_z - 20, "picked under the cursor at another depth and moved down: %s (clicked at %s)" % (p, first_z)
c = d["workbench"]["colour"]
assert c[0] > 0.6 and c[1] < 0.3, "the menu answered at another pen depth (RED): %s" % c
w = d["document"]["settings"]["workspace"]
assert d["workbench"]["tool"] == "select" and d["workbench"]["mode"] == "clean_up", d.get("workbench")  # for reopening
home = list(map(float, sys.argv[5:21]))
assert all(abs(w[i] - home[i]) < 1e-6 for i in range(16)), "reset view: the home view %s, not %s" % (home, w)
PY

# A recorded desktop session (the pen and the menu only: keys are not recorded) replays to the
# same document: the replay opens at the desktop's home view and picks along the eye's ray too.
start_app rec.ssk --record rec.trace
drag_mm -150 -60 50 -60 20                 # a line
click_at $(px icon 0 3)                    # CLEAN (Clean Up, from the menu)
fast_click_at $(px -100 -20); fast_click_at $(px -40 0)
read -r x y <<<"$(px 20 -10)"; move $x $y; sleep 0.2
xdotool click --repeat 2 --delay 60 1; sleep 0.8  # the curve
move $(px -70 -6); sleep 0.2
xdotool click --repeat 12 --delay 40 5; sleep 0.5  # the pen plane 120 mm deeper
drag_mm -70 -6 -70 -46 20                  # the curve picked along the ray at another depth, moved down
quit_app || fail "the recorded run failed: $(cat run.txt)"
grep -q "^# desktop: " rec.trace || fail "the recording does not say it was made at the desktop: $(head -3 rec.trace)"
"$sketch" replay rec.trace --fast --out replayed >replay.txt 2>&1 || fail "replay: $(cat replay.txt)"
"$sketch" export rec.ssk --format json --out rec.json >/dev/null || fail "export --format json rec.ssk"
"$sketch" export replayed/document.ssk --format json --out replayed.json >/dev/null || fail "export --format json replayed"
python3 - rec.json replayed.json <<'PY' || fail "the replay did not make the recorded session's document"
import json, sys
live, again = (json.load(open(f))["document"] for f in sys.argv[1:3])
def curves(d): return [o["passage"] for o in d["objects"] if o["kind"] == "curve"]
def kinds(d): return sorted(o["kind"] for o in d["objects"])
assert kinds(live) == kinds(again), (kinds(live), kinds(again))
assert len(curves(live)) == 1, curves(live)
a, b = curves(live)[0], curves(again)[0]
assert len(a) == len(b) and max(abs(p - q) for u, v in zip(a, b) for p, q in zip(u, v)) < 2.0, (a, b)
assert all(abs(p - q) < 1e-6 for p, q in zip(live["settings"]["workspace"], again["settings"]["workspace"]))
PY
if [ "$failures" -ne 0 ]; then echo "$failures failure(s)"; exit 1; fi
echo "desktop interaction: all checks passed"
