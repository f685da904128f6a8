#!/usr/bin/env python3
"""A tour of the designer's tools that the demo does not use, as a
screen-frame trace (120 Hz, a still head at (700, 0, 0)), for
tests/e2e/tools_tour_test.sh, which replays it headless and checks the
document. In order:

  layers   LAYER+ (a second layer, active), a line on it, LOCK, the eraser
           refused on it, LOCK again (unlocked), HIDE, LAYER> (back to layer 1)
  style    RED and 8 MM, then a line (red, 8 mm)
  guides   GUIDES (the car package), SNAP on, a line drawn 4-6 mm off the
           ground line lands on it; SNAP off
  2nd hand the non-dominant hand's click picks that line and 1 MM thins it;
           near its shoulder it switches to the eraser and back
  3D mouse the cap pushed right for 0.5 s (workspace.set), then its undo button
  surfaces Clean Up by the shoulder click; two curves and RULED; a profile
           and a rail crossing it and T-TYPE; with SNAP on, four curves
           closing a loop (each started a little off the last one's end) and
           COONS
  handles  a straight curve selected, its rotate knob turned 30 degrees, its
           scale knob pulled out to 1.5 times
  restyle  GREEN with the curve selected
  menu     back to Rough Sketch; the pen's secondary button calls the menu
           to the pen; its BLACK icon where it now floats, a black line; the
           moved menu's RIBBON, a ribbon across the pen's +Z

Usage: make_tools_tour_trace.py OUT.csv
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from story import Story, icon  # noqa: E402

S = Story(head=lambda t: (700.0, 0.0, 0.0))
click, double_click, drag, hold = S.click, S.double_click, S.drag, S.hold
SHOULDER = [740.0, 170.0, -200.0]  # eyes (700, +-31.5, 0): the right shoulder near (760, 190, -230)


def line(y0, y1, x, z, seconds=0.6):
    drag(lambda u: [x, y0 + (y1 - y0) * u, z + 6.0 * math.sin(math.pi * u)], seconds)


def curve(points):
    for p in points[:-1]:
        click(p)
    double_click(points[-1])


hold(0.5)
# Layers.
click(icon(3, 0))                      # LAYER+
line(-100, 100, 100, 120)              # on the new layer
click(icon(3, 3))                      # LOCK
click(icon(0, 2))                      # ERASE
drag(lambda u: [100, -5 + 10 * u, 120 + 6.0], 0.3)  # refused: the layer is locked
click(icon(3, 3))                      # unlock
click(icon(3, 2))                      # HIDE
click(icon(3, 1))                      # LAYER>: layer 1
click(icon(0, 0))                      # LINE
# Style.
click(icon(1, 1))                      # RED
click(icon(2, 3))                      # 8 MM
line(-100, 100, 100, 60)
# Guides and snapping.
click(icon(4, 3))                      # GUIDES: the ground line at X = 150, Z = -250
click(icon(4, 2))                      # SNAP on
drag(lambda u: [154.0, -100 + 200 * u, -246.0 + 2.0 * math.sin(math.pi * u)], 0.6)
click(icon(4, 2))                      # SNAP off
# The other hand: picks the snapped line for the menu (1 MM), then near its own shoulder
# switches to the eraser and back to the line.
S.aux_click([150.0, 0.0, -250.0])
click(icon(2, 0))                      # 1 MM: the picked line
S.aux_click([740.0, -170.0, -200.0])   # eraser
S.aux_click([740.0, -170.0, -200.0])   # line again
# The 3D mouse: the cap to the right for half a second, then its first button (undo).
S.nav(translation=(0.5, 0.0, 0.0))
hold(0.5)
S.nav()
hold(0.3)
S.nav_button(1)

# Clean Up: surfaces.
click(SHOULDER)
curve([[100, -100, 200], [110, 0, 210], [100, 100, 200]])
curve([[100, -100, 140], [110, 0, 150], [100, 100, 140]])
click(icon(5, 0))                      # RULED
click([107.0, -50.0, 206.5])
click([107.0, -50.0, 146.5])
curve([[60, -250, 0], [100, -250, 40], [140, -250, 0]])     # profile
curve([[100, -300, 40], [100, -250, 40], [100, -200, 40]])  # rail, crossing it
click(icon(5, 1))                      # T-TYPE
click([80.0, -250.0, 26.0])
click([100.0, -275.0, 40.0])
click(icon(4, 2))                      # SNAP on: curves join end to end
p00, p10, p11, p01 = [100, -100, -60], [100, 100, -60], [100, 100, -160], [100, -100, -160]
off = [0.0, 2.0, -2.0]
shift = lambda p: [p[k] + off[k] for k in range(3)]  # noqa: E731
curve([p00, [110, 0, -65], p10])
curve([shift(p10), [110, 105, -110], shift(p11)])
curve([shift(p11), [110, 0, -165], shift(p01)])
curve([shift(p01), [110, -105, -110], shift(p00)])
click(icon(4, 2))                      # SNAP off
click(icon(5, 4))                      # COONS: the four edges by their middles
for m in ([110, 0, -65], [110, 105, -110], [110, 0, -165], [110, -105, -110]):
    click(m)

# Handles: a straight curve, in view of the eyes (its ring: centre (100, 0, -250), radius 1.05 * 60
# plus two knob radii, a knob being 0.011 rad as seen from the eyes at (700, 0, 0)).
curve([[100, -60, -250], [100, 60, -250]])
click([100.0, 0.0, -250.0])            # select it
ring = 1.05 * 60.0 + 2 * 0.011 * math.dist([700, 0, 0], [100, 0, -250])
drag(lambda u: [100.0, ring * math.cos(math.radians(30 * u)), -250.0 + ring * math.sin(math.radians(30 * u))], 0.6)
drag(lambda u: [100.0, 0.0, -250.0 + ring * (1.0 + 0.5 * u)], 0.6)  # the scale knob, out to 1.5x
click(icon(1, 3))                      # GREEN: the selected curve

# Back to Rough Sketch (which drops the selection); the menu called to the pen (secondary
# button), then used where it floats.
click(SHOULDER)
S.click([120.0, -150.0, 100.0], buttons=2)
anchor = [120.0, -150.0 + 60.0, 100.0 + 40.0]
click([anchor[0], anchor[1], anchor[2] - 36.0])  # BLACK (row 1, column 0)
line(-50, 50, 100, -420)                         # black, 8 mm
click([anchor[0], anchor[1] + 36.0, anchor[2]])  # RIBBON (row 0, column 1)
up = (math.cos(math.pi / 4), math.sin(math.pi / 4), 0.0, 0.0)  # the pen's +Y turned to +Z
drag(lambda u: [90.0, -200.0 + 400.0 * u, -480.0], 0.5, up)
hold(1.0)

S.write(sys.argv[1], "A tour of the tools (scripts/make_tools_tour_trace.py).")
