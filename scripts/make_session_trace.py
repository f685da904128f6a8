#!/usr/bin/env python3
"""Writes a scripted design session as a screen-frame trace (120 Hz), for the
replay end-to-end test and as a starting point for demo recordings.

The designer, eyes at (700, +-32, 0) mm: draws a line (Rough Sketch), picks
the ribbon tool from the floating menu and sweeps a ribbon, clicks near the
right shoulder to switch to Clean Up, places two curves by three clicks and
a double-click each, makes a ruled surface from them (the menu's RULED, then
both curves), goes back to Rough Sketch and rubs out the middle of the line
with the eraser. Usage: make_session_trace.py OUT.csv
"""
import math
import sys

RATE = 120.0
rows = []
t = 0.0
pen = [100.0, -150.0, 0.0]


def emit(buttons):
    global t
    rows.append((t, "head", 700.0, 0.0, 0.0, 1, 0, 0, 0, 0))
    rows.append((t, "pen", pen[0], pen[1], pen[2], 1, 0, 0, 0, buttons))
    t += 1.0 / RATE


def hold(seconds, buttons=0):
    for _ in range(int(seconds * RATE)):
        emit(buttons)


def move_to(p, seconds=0.4):
    start = list(pen)
    n = int(seconds * RATE)
    for i in range(1, n + 1):
        u = i / n
        for k in range(3):
            pen[k] = start[k] + (p[k] - start[k]) * u
        emit(0)
    hold(0.3)  # let the pen settle (it is smoothed) before pressing


def click(p, press=0.05, after=0.35):
    move_to(p)
    hold(press, 1)
    hold(after)


def double_click(p):
    move_to(p)
    hold(0.05, 1)
    hold(0.08)
    hold(0.05, 1)
    hold(0.3)


def drag(path, seconds):
    n = int(seconds * RATE)
    move_to(path(0.0))
    for i in range(n + 1):
        pen[:] = path(i / n)
        emit(1)
    hold(0.2)


hold(0.5)
# 1. A line across the working space.
drag(lambda u: [100 + 20 * math.sin(3 * u), -150 + 300 * u, 30 * math.sin(6 * u)], 0.8)
# 2. The ribbon tool from the menu (row 0, column 1: anchor (150, 250, 200) + 36 mm along Y).
click([150.0, 286.0, 200.0])
# 3. A quick ribbon sweep: width from speed.
drag(lambda u: [80.0, -120 + 240 * u, -80 + 40 * u], 0.5)
# 4. Near the right shoulder (760, 190, -230): Clean Up.
click([760.0, 190.0, -230.0])
# 5. A curve: three clicks and a double-click on the last point.
for p in ([100.0, -100.0, 120.0], [120.0, -30.0, 150.0], [110.0, 40.0, 130.0]):
    click(p)
double_click([100.0, 100.0, 110.0])
# 6. A second curve below it.
for p in ([100.0, -100.0, 0.0], [120.0, -30.0, 30.0], [110.0, 40.0, 10.0]):
    click(p)
double_click([100.0, 100.0, -10.0])
# 7. RULED (menu row 5, column 0), then the two curves.
click([150.0, 250.0, 20.0])
click([120.0, -30.0, 150.0])
click([120.0, -30.0, 30.0])
# 8. Back to Rough Sketch, the eraser (menu row 0, column 2), a rub across the line's middle.
click([760.0, 190.0, -230.0])
click([150.0, 322.0, 200.0])
mid = [100 + 20 * math.sin(1.5), 0.0, 30 * math.sin(3.0)]
drag(lambda u: [mid[0], -6 + 12 * u, mid[2]], 0.25)
hold(0.5)

with open(sys.argv[1], "w") as f:
    f.write("# frame: screen\n")
    f.write("t,sensor,x,y,z,qw,qx,qy,qz,buttons\n")
    for r in rows:
        f.write("%.6f,%s,%.3f,%.3f,%.3f,%g,%g,%g,%g,%d\n" % r)
