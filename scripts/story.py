"""Writing scripted design sessions as screen-frame traces (120 Hz): the pen's
moves, clicks, double-clicks and drags, the head, the 3D mouse. Used by
make_demo_story.py and make_tools_tour_trace.py.

    s = Story(head=lambda t: (700.0, 0.0, 0.0))
    s.click([150, 250, 200])
    s.drag(lambda u: [100, -100 + 200 * u, 0], 0.8)
    s.write("out.csv")
"""
import math

MENU_ANCHOR = (150.0, 250.0, 200.0)  # menu.Layout's defaults: the top-left icon, 36 mm apart
MENU_SPACING = 36.0


def icon(row, column):
    """The centre of the floating menu's icon (row, column), screen frame."""
    return [MENU_ANCHOR[0], MENU_ANCHOR[1] + MENU_SPACING * column, MENU_ANCHOR[2] - MENU_SPACING * row]


def min_jerk(u):
    return u * u * u * (10.0 - 15.0 * u + 6.0 * u * u)


def catmull_rom(points, map_point=lambda p: list(p)):
    """A smooth path u in [0, 1] -> point through `points` (mapped by map_point)."""
    pts = [points[0]] + list(points) + [points[-1]]
    spans = len(points) - 1

    def at(u):
        s = min(spans - 1e-9, max(0.0, u * spans))
        i = int(s)
        f = s - i
        p0, p1, p2, p3 = pts[i], pts[i + 1], pts[i + 2], pts[i + 3]
        out = []
        for k in range(3):
            out.append(0.5 * ((2 * p1[k]) + (-p0[k] + p2[k]) * f + (2 * p0[k] - 5 * p1[k] + 4 * p2[k] - p3[k]) * f * f +
                              (-p0[k] + 3 * p1[k] - 3 * p2[k] + p3[k]) * f * f * f))
        return map_point(out)

    return at


class Story:
    RATE = 120.0

    def __init__(self, head=lambda t: (700.0, 0.0, 0.0), pen=(150.0, 0.0, 0.0)):
        self.head = head          # t -> the head row's position (what it means is the caller's)
        self.rows = []
        self.t = 0.0
        self.pen = list(pen)
        self.pen_q = [1.0, 0.0, 0.0, 0.0]
        self.aux = None           # the non-dominant hand's sensor, while it is used

    def emit(self, buttons):
        h = self.head(self.t)
        self.rows.append((self.t, "head", h[0], h[1], h[2], 1.0, 0.0, 0.0, 0.0, 0))
        self.rows.append((self.t, "pen", self.pen[0], self.pen[1], self.pen[2], self.pen_q[0], self.pen_q[1],
                          self.pen_q[2], self.pen_q[3], buttons))
        if self.aux is not None:  # the frame's buttons are the last row's: the aux row repeats them
            self.rows.append((self.t, "aux", self.aux[0], self.aux[1], self.aux[2], 1.0, 0.0, 0.0, 0.0, buttons))
        self.t += 1.0 / self.RATE

    def nav(self, translation=(0.0, 0.0, 0.0), rotation=(0.0, 0.0, 0.0), buttons=0):
        """The 3D mouse's state from now on (axes in [-1, 1]; buttons from bit 0)."""
        self.rows.append((self.t, "nav", translation[0], translation[1], translation[2], 1.0, rotation[0], rotation[1],
                          rotation[2], buttons << 8))

    def nav_button(self, button):
        self.nav(buttons=button)
        self.hold(0.1)
        self.nav()
        self.hold(0.5)

    def hold(self, seconds, buttons=0):
        for _ in range(int(round(seconds * self.RATE))):
            self.emit(buttons)

    def move_to(self, p, seconds=None, settle=0.3):
        start = list(self.pen)
        if seconds is None:
            seconds = max(0.25, math.dist(start, p) / 600.0)
        n = max(1, int(seconds * self.RATE))
        for i in range(1, n + 1):
            u = min_jerk(i / n)
            for k in range(3):
                self.pen[k] = start[k] + (p[k] - start[k]) * u
            self.emit(0)
        self.hold(settle)  # the pen settles (it is smoothed) before the press

    def click(self, p, press=0.06, after=0.35, buttons=1):
        self.move_to(p)
        self.hold(press, buttons)
        self.hold(after)

    def aux_click(self, p):
        """The non-dominant hand's click (bit 2) at p, the pen where it is."""
        self.aux = list(p)
        self.hold(0.2)
        self.hold(0.06, 4)
        self.hold(0.3)
        self.aux = None

    def double_click(self, p):
        self.move_to(p)
        self.hold(0.05, 1)
        self.hold(0.08)
        self.hold(0.05, 1)
        self.hold(0.35)

    def drag(self, path, seconds, orientation=(1.0, 0.0, 0.0, 0.0), ease=True):
        """Presses at path(0), follows path(u) (eased in and out unless ease=False), releases."""
        self.pen_q[:] = orientation
        self.move_to(path(0.0))
        n = int(seconds * self.RATE)
        for i in range(n + 1):
            self.pen[:] = path(min_jerk(i / n) if ease else i / n)
            self.emit(1)
        self.hold(0.3 if not ease else 0.25)
        self.pen_q[:] = (1.0, 0.0, 0.0, 0.0)

    def write(self, path, comment):
        with open(path, "w") as f:
            f.write("# frame: screen\n")
            f.write("# %s\n" % comment)
            f.write("t,sensor,x,y,z,qw,qx,qy,qz,buttons\n")
            for r in self.rows:
                f.write("%.5f,%s,%.3f,%.3f,%.3f,%.6f,%.6f,%.6f,%.6f,%d\n" % r)
