#!/usr/bin/env python3
"""The demo session as the designer performs it, in the screen frame (what a
perfect tracker would report, 120 Hz): scripts/make_demo_recording.sh turns
it into the raw readings of a simulated magnetic tracker.

Head rows give the midpoint of the designer's eyes (she stands about 800 mm
from the wall, a little right of and above its centre, swaying gently) and
the head's turn from facing the screen; pen rows the pen tip and its
orientation; nav rows the 3D mouse (buttons from bit 8: undo, redo).

The session (document coordinates of the 1:5 car: length along Y with the
front at -Y, up Z, the near side at X = 150, the centre plane X = -30):
 1. the 3D mouse's 1:2 from the menu (the paper's scale for rough
    sketching), the car package guides, mirror on;
 2. Rough Sketch (where the application starts): the side silhouette, the
    roof line, both wheel arches, the sill and the belt line, each mirrored
    onto the far side;
 3. the RIBBON tool and BLUE: three surface-sketch ribbons (hood, roof, door) whose
    width follows the pen's speed, across the pen's +Y;
 4. the ERASE tool: rubs out the middle of the sill (split in two);
 5. Clean Up by the shoulder click, RED: feature points on the rough lines and a
    double-click make four NURBS curves (silhouette, belt line, roof line,
    hood section), each mirrored;
 6. the belt line copied by a loop at the start of a drag, the copy deleted
    by a shake; undo, undo, redo on the 3D mouse (the copy is back);
 7. LOFT between the belt and roof lines, SWEEP of the hood section along
    the silhouette;
 8. a control point of the loft dragged outward (the loft reshapes live);
 9. back to Rough Sketch by the shoulder click: the LINE tool, a door cut.

Usage: make_demo_story.py OUT.csv
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from story import Story, catmull_rom, icon, min_jerk  # noqa: E402


# Document -> screen at 1:2 about the menu's pivot (150, 0, 0).
def screen(doc):
    return [150.0 + 0.5 * (doc[0] - 150.0), 0.5 * doc[1], 0.5 * doc[2]]


def head(t):
    return (800.0 + 10.0 * math.sin(0.31 * t), 100.0 + 25.0 * math.sin(0.23 * t), 150.0 + 8.0 * math.sin(0.17 * t))


S = Story(head=head)
hold, click, double_click, drag = S.hold, S.click, S.double_click, S.drag


def through(points):
    """A smooth path through document points, as screen points."""
    return catmull_rom(points, screen)


def linear_drag(path, seconds):
    S.drag(path, seconds, ease=False)


LINE, RIBBON, ERASE = icon(0, 0), icon(0, 1), icon(0, 2)
BLACK, RED, BLUE = icon(1, 0), icon(1, 1), icon(1, 2)
MIRROR, GUIDES, HALF = icon(4, 0), icon(4, 3), icon(4, 4)
SWEEP, LOFT = icon(5, 2), icon(5, 3)


def shoulder_click():
    # Near the right shoulder: the eyes' midpoint + (60 back, 190 right, 230 down), within 170 mm.
    h = head(S.t)
    click([h[0] + 30.0, h[1] + 160.0, h[2] - 190.0])


def curve(points, x=150.0):
    """Clean Up: a click on each feature point, a double-click on the last."""
    for p in points[:-1]:
        click(screen([x, p[0], p[1]]) if len(p) == 2 else screen(p))
    last = points[-1]
    double_click(screen([x, last[0], last[1]]) if len(last) == 2 else screen(last))


def on_between(a, b):
    """Screen point halfway between two document points (on a curve through them, near enough)."""
    return screen([(a[k] + b[k]) / 2.0 for k in range(3)])


# --- the session -----------------------------------------------------------------------------
hold(1.0)
# 1. Scale, guides, mirror.
click(HALF)
click(GUIDES)
click(MIRROR)

# 2. Rough Sketch lines (doc coordinates: x, y, z).
silhouette = [(150, -440, -195), (150, -445, -150), (150, -420, -115), (150, -300, -100), (150, -160, -82),
              (150, -20, 24), (150, 90, 30), (150, 200, 20), (150, 340, -55), (150, 430, -70), (150, 440, -190)]
drag(through(silhouette), 2.2)
roof_line = [(110, -20, 28), (110, 90, 35), (110, 200, 22)]
drag(through(roof_line), 0.9)
for wheel_y in (-270.0, 270.0):
    arch = [(150, wheel_y - 84 * math.cos(math.pi * k / 8), -184 + 84 * math.sin(math.pi * k / 8)) for k in range(9)]
    drag(through(arch), 0.8)
sill = [(150, -185, -200), (150, 0, -204), (150, 185, -200)]
drag(through(sill), 0.8)
belt = [(150, -150, -76), (150, 60, -70), (150, 320, -60)]
drag(through(belt), 0.9)

# 3. Ribbons: the pen's +Y across the car (+X) for the hood and roof, up (+Z) for the door.
across = (math.cos(-math.pi / 4), 0.0, 0.0, math.sin(-math.pi / 4))
up = (math.cos(math.pi / 4), math.sin(math.pi / 4), 0.0, 0.0)
click(RIBBON)
click(BLUE)
drag(through([(120, -400, -104), (120, -300, -96), (120, -190, -86)]), 0.7, across)
drag(through([(95, -10, 32), (95, 90, 38), (95, 190, 28)]), 0.6, across)
drag(through([(154, -170, -140), (154, 0, -142), (154, 170, -138)]), 0.9, up)

# 4. The eraser across the middle of the sill.
click(ERASE)
mid = screen([150, 0, -204])
drag(lambda u: [mid[0], mid[1] - 6.0 + 12.0 * u, mid[2] + 12.0 * math.sin(2 * math.pi * 3 * u)], 0.6)

# 5. Clean Up: curves by feature points on the rough lines.
shoulder_click()
click(RED)
c_silhouette = [(-440, -150), (-300, -100), (-160, -82), (-20, 24), (200, 20), (340, -55), (430, -70)]
curve(c_silhouette)
c_belt = [(-100, -72), (95, -67), (290, -62)]
curve(c_belt)
c_roof = [(-20, 28), (90, 35), (200, 22)]
curve(c_roof, x=110)
# The hood's section at the front, from the centre plane out to the silhouette's start.
c_section = [(-30, -440, -128), (40, -440, -132), (100, -440, -140), (150, -440, -150)]
curve(c_section)

# 6. Copy the belt line by a loop at the start of the drag (down 70 mm), then delete the copy by a shake.
grab = on_between((150, -100, -72), (150, 95, -67))


def loop_then_move(u):
    # 0.45 s loop (radius 25 mm, 1.1 turns) then a 0.5 s move down 35 mm (70 at 1:2).
    if u < 0.47:
        th = 2 * math.pi * 1.1 * (u / 0.47)
        return [grab[0], grab[1] + 25.0 * (math.cos(th) - 1.0), grab[2] + 30.0 * math.sin(th)]
    v = min_jerk((u - 0.47) / 0.53)
    end = [grab[0], grab[1] + 25.0 * (math.cos(2 * math.pi * 1.1) - 1.0), grab[2] + 30.0 * math.sin(2 * math.pi * 1.1)]
    return [end[0], end[1] + (grab[1] - end[1]) * v, end[2] + (grab[2] - 35.0 - end[2]) * v]


linear_drag(loop_then_move, 0.95)
copy_at = [grab[0], grab[1], grab[2] - 35.0]
linear_drag(lambda u: [copy_at[0], copy_at[1] + 22.0 * math.sin(2 * math.pi * 4.0 * 0.8 * u),
                       copy_at[2] + 3.0 * math.sin(2 * math.pi * 2.0 * 0.8 * u)], 0.8)
hold(0.5)
for button in (1, 1, 2):  # undo (the copy is back), undo (no copy), redo (the copy again)
    S.nav_button(button)

# 7. Surfaces: LOFT belt -> roof line (a second click on the roof line finishes it), SWEEP section along silhouette.
click(LOFT)
click(on_between((150, 95, -67), (150, 290, -62)))
click(on_between((110, 90, 35), (110, 200, 22)))
click(on_between((110, 90, 35), (110, 200, 22)))
click(SWEEP)
click(on_between((40, -440, -132), (100, -440, -140)))
click(on_between((150, -20, 24), (150, 200, 20)))


# 8. Drag the loft's middle control point on the roof line outward (+X) and up.
def bezier_middle(q0, q1, q2):
    """The middle control point of the degree-2 curve through three points (centripetal parameters)."""
    d1, d2 = math.sqrt(math.dist(q0, q1)), math.sqrt(math.dist(q1, q2))
    t = d1 / (d1 + d2)
    return [(q1[k] - (1 - t) ** 2 * q0[k] - t * t * q2[k]) / (2 * t * (1 - t)) for k in range(3)]


roof_pts = [(110, y, z) for (y, z) in c_roof]
cp = screen(bezier_middle(*roof_pts))
linear_drag(lambda u: [cp[0] + 12.0 * min_jerk(u), cp[1], cp[2] + 6.0 * min_jerk(u)], 0.8)
hold(0.3)

# 9. Back to Rough Sketch, the line tool, a door cut line.
shoulder_click()
click(LINE)
click(BLACK)
drag(through([(152, -150, -80), (152, -140, -140), (152, -120, -190)]), 0.6)
hold(1.5)

S.write(sys.argv[1], "The demo session as performed (scripts/make_demo_story.py); head rows: the eyes' midpoint.")
