#!/usr/bin/env bash
# End-to-end: the desktop fallback driven by real X input (xdotool) under
# Xvfb: the mouse draws a line, picks the ribbon tool and mirror from the
# floating menu (placed in view at the desktop), sweeps a ribbon, the eraser
# (key 3) rubs the line in two, Tab goes to Clean Up, clicks and a double-click make a curve, Ctrl+Z / Ctrl+Y undo and
# redo it, a drag moves it (its mirror twin follows), the Right arrow (the keyboard's stand-in for the 3D mouse) moves the
# workspace, Ctrl+Q quits and saves. Checks the saved document.
# Usage: desktop_test.sh SPATIAL_SKETCH WORK_DIR   (run inside xvfb-run)
set -u
sketch="$(realpath "$1")"; work="$2"
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
rm -rf "$work"; mkdir -p "$work"; cd "$work"
W=800; H=450
. "$here/desktop_lib.sh"
start_app desk.ssk

drag_mm -150 -60 50 -40 30                       # a line (Rough Sketch, the line tool)
click_at $(px icon 4 0)                          # MIRROR
click_at $(px icon 0 1)                          # RIBBON
drag_mm -150 -100 60 -110 12                     # a quick ribbon, mirrored
xdotool key --window "$win" 3; sleep 0.3         # the eraser
drag_mm -50 -25 -50 -60 12                       # rubbed across the line's middle: two pieces
xdotool key --window "$win" Tab; sleep 0.4       # Clean Up
for p in "-120 40" "-60 60"; do click_at $(px $p); done
read -r x y <<<"$(px 0 45)"; move $x $y; sleep 0.3
xdotool mousedown 1; sleep 0.1; xdotool mouseup 1; sleep 0.12; xdotool mousedown 1; sleep 0.1; xdotool mouseup 1  # a double-click (0.4 s)
sleep 0.6
xdotool key --window "$win" ctrl+z; sleep 0.4     # undo the curve (and its twin)
xdotool key --window "$win" ctrl+y; sleep 0.4     # redo
drag_mm -90 54.5 -90 14.5 20                      # on the curve (z 54.4 at y -90), dragged 40 mm down: moved (its twin follows)
xdotool keydown --window "$win" Right; sleep 0.5; xdotool keyup --window "$win" Right; sleep 0.3  # the workspace moves
quit_app; code=$?
[ "$code" -eq 0 ] || { echo "FAIL: run exited $code: $(cat run.txt)"; exit 1; }
"$sketch" info desk.ssk >info.txt 2>&1 || { echo "FAIL: desk.ssk does not load: $(cat info.txt)"; exit 1; }
cat info.txt
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
grep -q "stroke 2," info.txt || fail "one line (drawn before mirror was on), rubbed in two"
grep -q "ribbon 2," info.txt || fail "a ribbon and its twin"
grep -q "curve 2," info.txt || fail "a curve and its twin, back after undo and redo"
read -r _ moved_z <<<"$(home_doc 0 0)"  # where the curve's first point went: clicked at Z 40, dragged 40 down
"$sketch" export desk.ssk --format json --out desk.json >/dev/null || fail "export --format json desk.ssk"
python3 - desk.json "$moved_z" $(home_matrix) <<'PY' || fail "the arrow key did not move the workspace"
import json, sys
d = json.load(open(sys.argv[1]))
w = d["document"]["settings"]["workspace"]
home = list(map(float, sys.argv[3:19]))
assert w[13] - home[13] > 20.0, (w, home)  # moved right along the screen's Y (column-major: [12..14] the translation)
assert any(n["command"] == "workspace.set" for n in d["history"]["nodes"])
curves = [o for o in d["document"]["objects"] if o["kind"] == "curve"]
near = [c for c in curves if c["passage"][0][0] > 0][0]
twin = [c for c in curves if c["passage"][0][0] < 0][0]
assert abs(near["passage"][0][2] - float(sys.argv[2])) < 10.0, near["passage"]  # moved down by the drag (1:2: doc mm x2)
assert abs(near["passage"][0][2] - twin["passage"][0][2]) < 1e-6, (near["passage"], twin["passage"])
PY
if [ "$failures" -ne 0 ]; then echo "$failures failure(s)"; exit 1; fi
echo "desktop: all checks passed"
