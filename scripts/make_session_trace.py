#!/usr/bin/env python3
"""Writes a scripted design session as a screen-frame trace (120 Hz), for the
replay end-to-end test and the interactive run's scripted input.

The designer, eyes at (700, +-31.5, 0) mm: draws a line (Rough Sketch), picks
the ribbon tool from the floating menu and sweeps a ribbon, clicks near the
right shoulder to switch to Clean Up, places two curves by three clicks and
a double-click each, makes a ruled surface from them (the menu's RULED, then
both curves), goes back to Rough Sketch and rubs out the middle of the line
with the eraser. Usage: make_session_trace.py OUT.csv
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from story import Story, icon  # noqa: E402

S = Story(head=lambda t: (700.0, 0.0, 0.0), pen=(100.0, -150.0, 0.0))


def click(p):
    S.click(p, press=0.05)


def drag(path, seconds):
    S.drag(path, seconds, ease=False)


S.hold(0.5)
# 1. A line across the working space.
drag(lambda u: [100 + 20 * math.sin(3 * u), -150 + 300 * u, 30 * math.sin(6 * u)], 0.8)
# 2. The ribbon tool from the menu.
click(icon(0, 1))
# 3. A quick ribbon sweep: width from speed.
drag(lambda u: [80.0, -120 + 240 * u, -80 + 40 * u], 0.5)
# 4. Near the right shoulder (760, 190, -230): Clean Up.
click([760.0, 190.0, -230.0])
# 5. A curve: three clicks and a double-click on the last point.
for p in ([100.0, -100.0, 120.0], [120.0, -30.0, 150.0], [110.0, 40.0, 130.0]):
    click(p)
S.double_click([100.0, 100.0, 110.0])
# 6. A second curve below it.
for p in ([100.0, -100.0, 0.0], [120.0, -30.0, 30.0], [110.0, 40.0, 10.0]):
    click(p)
S.double_click([100.0, 100.0, -10.0])
# 7. RULED, then the two curves.
click(icon(5, 0))
click([120.0, -30.0, 150.0])
click([120.0, -30.0, 30.0])
# 8. Back to Rough Sketch, the eraser, a rub across the line's middle.
click([760.0, 190.0, -230.0])
click(icon(0, 2))
mid = [100 + 20 * math.sin(1.5), 0.0, 30 * math.sin(3.0)]
drag(lambda u: [mid[0], -6 + 12 * u, mid[2]], 0.25)
S.hold(0.5)

S.write(sys.argv[1], "A scripted design session (scripts/make_session_trace.py).")
