#!/usr/bin/env python3
"""Writes a trace of one held stroke of N pen samples (120 Hz) with the line
tool: the pen pressed once and drawn round and round a 100 mm circle in the
screen plane region (1.5 mm a sample, a slow wobble toward the viewer), then
released. For timing how a frame's cost depends on the stroke's length
(docs/PERFORMANCE.md, "Long strokes"):

    scripts/make_held_stroke_trace.py 20000 /tmp/held_20k.csv
    time build/bin/spatial-sketch replay /tmp/held_20k.csv --fast

Usage: make_held_stroke_trace.py N OUT.csv [--tool line|ribbon]
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from story import Story, icon  # noqa: E402


def main():
    args = sys.argv[1:]
    tool = "line"
    if "--tool" in args:
        k = args.index("--tool")
        tool = args[k + 1]
        del args[k:k + 2]
    if len(args) != 2 or tool not in ("line", "ribbon"):
        sys.exit(__doc__)
    n = int(args[0])
    s = Story(head=lambda t: (700.0, 0.0, 0.0), pen=(100.0, 100.0, 0.0))
    s.hold(0.5)
    if tool == "ribbon":
        s.click(icon(0, 1))  # the menu's ribbon tool

    def path(u):
        a = 0.015 * n * u
        return [100.0 + 10.0 * math.sin(7.0 * a), 100.0 * math.cos(a), 100.0 * math.sin(a)]

    s.drag(path, (n - 1) / Story.RATE, ease=False)
    s.hold(0.5)
    s.write(args[1], "One held stroke of %d samples (scripts/make_held_stroke_trace.py)." % n)


main()
