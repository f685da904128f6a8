#!/usr/bin/env bash
# End-to-end: the desktop fallback driven by real X input (xdotool) under
# Xvfb: the mouse draws a line, picks the ribbon tool and mirror from the
# floating menu (placed in view at the desktop), sweeps a ribbon, the eraser
# (key 3) rubs the line in two, Tab goes to Clean Up, clicks and a double-click make a curve, Ctrl+Z / Ctrl+Y undo and
# redo it, a drag moves it (its mirror twin follows), the Right arrow (the keyboard's stand-in for the 3D mouse) moves the
# workspace, Esc quits and saves. Checks the saved document.
# Usage: desktop_test.sh SPATIAL_SKETCH WORK_DIR   (run inside xvfb-run)
set -u
sketch="$1"; work="$2"
rm -rf "$work"; mkdir -p "$work"; cd "$work"
W=800; H=450
"$sketch" run --open desk.ssk --size ${W}x${H} --autosave-s 0 >run.txt 2>&1 &
app=$!
win=$(xdotool search --sync --onlyvisible --name "Spatial Sketch" | head -1)
[ -n "$win" ] || { echo "FAIL: no window: $(cat run.txt)"; kill $app; exit 1; }
sleep 1.5  # the first frames

# Pen-plane millimetres (the desktop's fixed head at (700, 0, 0), the plane 150 mm in front of
# a 600 mm wide virtual screen) -> window pixels; the menu's icons as run places them.
px() { python3 - "$@" <<PY
import sys
W, H = $W, $H
sw, sh = 600.0, 600.0 * H / W
shrink = (700.0 - 150.0) / 700.0
def pixel(y, z):
    return round((y / shrink / sw + 0.5) * W), round((0.5 - z / shrink / sh) * H)
args = sys.argv[1:]
if args[0] == "path":  # y0 z0 y1 z1 steps: the drag's pixels, start included
    import math
    y0, z0, y1, z1, n = map(float, args[1:6])
    for i in range(int(n) + 1):
        print(*pixel(y0 + (y1 - y0) * i / n, z0 + (z1 - z0) * i / n + 8 * math.sin(3.0 * i / n)))
    sys.exit(0)
if args[0] == "icon":
    r, c = int(args[1]), int(args[2])
    half_w, half_h = 0.5 * sw * shrink, 0.5 * sh * shrink
    icon = min(30.0, max(8.0, half_w / 16.0)); sp = 1.2 * icon
    y, z = half_w - 5.5 * sp + c * sp, half_h - 0.5 * sp - r * sp
else:
    y, z = float(args[0]), float(args[1])
print(*pixel(y, z))
PY
}
move() { xdotool mousemove --window "$win" $1 $2; }
click_at() { move $1 $2; sleep 0.15; xdotool mousedown 1; sleep 0.12; xdotool mouseup 1; sleep 0.5; }
drag_mm() {  # y0 z0 y1 z1 steps (every step's pixel from one python, so the drag is not paced by start-ups)
  local points first=1
  points=$(px path "$@")
  while read -r x y; do
    move $x $y
    if [ "$first" -eq 1 ]; then sleep 0.3; xdotool mousedown 1; first=0; else sleep 0.03; fi
  done <<<"$points"
  sleep 0.1; xdotool mouseup 1; sleep 0.5
}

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
drag_mm -90 52 -90 12 20                          # the curve dragged 40 mm down: moved (its twin follows)
xdotool keydown --window "$win" Right; sleep 0.5; xdotool keyup --window "$win" Right; sleep 0.3  # the workspace moves
xdotool key --window "$win" Escape
wait $app; code=$?
[ "$code" -eq 0 ] || { echo "FAIL: run exited $code: $(cat run.txt)"; exit 1; }
"$sketch" info desk.ssk >info.txt 2>&1 || { echo "FAIL: desk.ssk does not load: $(cat info.txt)"; exit 1; }
cat info.txt
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
grep -q "stroke 2," info.txt || fail "one line (drawn before mirror was on), rubbed in two"
grep -q "ribbon 2," info.txt || fail "a ribbon and its twin"
grep -q "curve 2," info.txt || fail "a curve and its twin, back after undo and redo"
python3 - desk.ssk <<'PY' || fail "the arrow key did not move the workspace"
import json, sys
d = json.load(open(sys.argv[1]))
w = d["document"]["settings"]["workspace"]
assert w[13] > 20.0, w  # moved right along the screen's Y (column-major: [12..14] the translation)
assert any(n["command"] == "workspace.set" for n in d["history"]["nodes"])
curves = [o for o in d["document"]["objects"] if o["kind"] == "curve"]
near = [c for c in curves if c["passage"][0][0] > 0][0]
twin = [c for c in curves if c["passage"][0][0] < 0][0]
assert abs(near["passage"][0][2] - (40.0 - 38.9)) < 5.0, near["passage"]  # moved down by the drag
assert abs(near["passage"][0][2] - twin["passage"][0][2]) < 1e-6, (near["passage"], twin["passage"])
PY
if [ "$failures" -ne 0 ]; then echo "$failures failure(s)"; exit 1; fi
echo "desktop: all checks passed"
