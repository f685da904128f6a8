# Shared by the desktop e2e tests (sourced): start `run` in a window under
# Xvfb and drive it with xdotool in pen-plane millimetres.
# Needs: sketch (the binary), W, H (the window size); sets app, win.

# start_app DOC [run options...]: the window, after its first frames.
start_app() {
  local doc="$1"; shift
  "$sketch" run --open "$doc" --size ${W}x${H} --autosave-s 0 "$@" >>run.txt 2>&1 &
  app=$!
  win=$(xdotool search --sync --onlyvisible --name "Spatial Sketch" | head -1)
  [ -n "$win" ] || { echo "FAIL: no window: $(cat run.txt)"; kill $app; exit 1; }
  sleep 1.5
}

# Pen-plane millimetres (the desktop's fixed head at (700, 0, 0), the plane 150 mm in front of
# a 600 mm wide virtual screen) -> window pixels; the menu's icons as run places them.
#   px Y Z | px icon ROW COL | px path Y0 Z0 Y1 Z1 STEPS (a drag's pixels, start included, one per line)
px() { python3 - "$@" <<PY
import sys
W, H = $W, $H
sw, sh = 600.0, 600.0 * H / W
shrink = (700.0 - 150.0) / 700.0
def pixel(y, z):
    return round((y / shrink / sw + 0.5) * W), round((0.5 - z / shrink / sh) * H)
args = sys.argv[1:]
if args[0] == "path":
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
# home_doc Y Z: the document point under pen-plane point (Y, Z) in a new document's home view
# (run's home_workspace at the desktop: 1:2, the car package's near side X = 150 on the pen plane,
# its ground line Z = -250 at 0.6 of the half height seen there below the middle, its middle
# Y = 0 at 0.2 of the half width seen there left of the centre).
home_doc() { python3 - "$@" <<PY
import sys
W, H = $W, $H
seen = (700.0 - 150.0) / 700.0
ground, middle = -0.6 * 0.5 * 600.0 * H / W * seen, -0.2 * 0.5 * 600.0 * seen
y, z = map(float, sys.argv[1:3])
print((y - middle) / 0.5, -250.0 + (z - ground) / 0.5)
PY
}
# home_matrix: that home view's 16 numbers, column-major (as settings.workspace holds it).
home_matrix() { python3 - <<PY
W, H = $W, $H
seen = (700.0 - 150.0) / 700.0
ground, middle = -0.6 * 0.5 * 600.0 * H / W * seen, -0.2 * 0.5 * 600.0 * seen
s = 0.5
print(*[s, 0, 0, 0, 0, s, 0, 0, 0, 0, s, 0, 150.0 - s * 150.0, middle, ground - s * -250.0, 1])
PY
}
move() { xdotool mousemove --window "$win" $1 $2; }
click_at() { move $1 $2; sleep 0.15; xdotool mousedown 1; sleep 0.12; xdotool mouseup 1; sleep 0.5; }
# A click whose press and release come within microseconds: inside one frame.
fast_click_at() { move $1 $2; sleep 0.15; xdotool click 1; sleep 0.4; }
drag_mm() {  # y0 z0 y1 z1 steps (every step's pixel from one python, so the drag is not paced by start-ups)
  local points first=1
  points=$(px path "$@")
  while read -r x y; do
    move $x $y
    if [ "$first" -eq 1 ]; then sleep 0.3; xdotool mousedown 1; first=0; else sleep 0.03; fi
  done <<<"$points"
  sleep 0.1; xdotool mouseup 1; sleep 0.5
}
key() { xdotool key --window "$win" "$@"; sleep 0.4; }
# quit_app: Ctrl+Q, then the exit status.
quit_app() {
  xdotool key --window "$win" ctrl+q
  wait $app
}
